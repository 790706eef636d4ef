# Action Template Library: a mobile manipulator serving a home (household service).
# Same format as fixed_manipulator.yaml; adds driving (Near) and container doors (Open).
domain: mobile_manipulator

types:
  object: {objects: true}
  spot: {locations: [slot, surface]}  # where one object can be set down
  area: {locations: [layer, furniture, container, room]}  # holds spots
  place: {locations: [slot, surface, layer, furniture, container, room]}
  container: {locations: [container]}
  entity: {objects: true, locations: [room, furniture, surface, layer, slot, container]}

predicates:
  On: {params: [{object: object}, {place: place}], type: placement, stepping_stone: true}
  Clear: {params: [{place: spot}], type: placement}
  Holding: {params: [{object: object}], type: hand, robot: true}
  HandEmpty: {params: [], type: hand, robot: true}
  Reachable: {params: [{object: object}], type: access}
  Near: {params: [{target: entity}], type: base, robot: true}
  Open: {params: [{target: entity}], type: door}
  # Relations the world reports but no action makes true: used in `where` only.
  Blocks: {params: [{obstacle: object}, {object: object}], type: access}
  # Set down on a spot, the object would stand out of the way: nothing in front of it, and it
  # in front of nothing. A `prefer` term: free spots that meet it are chosen first.
  Aside: {params: [{object: object}, {place: spot}], type: access}
  # Set down on a spot of `to`, taken or not, the obstacle would no longer block the object.
  OutOfWay: {params: [{obstacle: object}, {object: object}, {to: spot}], type: access}
  Within: {params: [{target: entity}, {location: place}], type: placement}
  # The robot knows where the object is: false for one the camera saw gone from its place.
  Located: {params: [{object: object}], type: knowledge}

actions:
  Pick:
    params: [{object: object}]
    pre:
      - HandEmpty()
      - Located(object)
      - Near(object)
      - Open(object)
      - Reachable(object)
    post:
      - Holding(object)
    del:
      - HandEmpty()
    cost: 1
  Place:
    params: [{object: object}, {place: spot}]
    pre:
      - Holding(object)
      - Near(place)
      - Open(place)
      - Clear(place)
    post:
      - On(object, place)
      - HandEmpty()
    del:
      - Holding(object)
      - Clear(place)
    cost: 1
  PlaceIn:  # place on a free spot of a piece of furniture, a layer, a container or a room
    params: [{object: object}, {area: area}, {place: spot}]
    where:
      - Within(place, area)
      - Clear(place)
    prefer:
      - Aside(object, place)
    pre:
      - Holding(object)
      - Near(place)
      - Open(place)
      - Clear(place)
    post:
      - On(object, area)
    del:
      - Holding(object)
      - Clear(place)
    cost: 1
  MakeRoomIn:  # every spot of the area is taken: Clear(place) makes room on one first
    skill: PlaceIn
    params: [{object: object}, {area: area}, {place: spot}]
    where:
      - Within(place, area)
    pre:
      - Holding(object)
      - Near(place)
      - Open(place)
      - Clear(place)
    post:
      - On(object, area)
    del:
      - Holding(object)
      - Clear(place)
    cost: 4
  PutDown:  # set the held object down on a free spot within reach
    params: [{object: object}, {place: spot}]
    where:
      - Holding(object)
      - Clear(place)
      - Near(place)
      - Open(place)
    prefer:
      - Aside(object, place)
    pre:
      - Holding(object)
      - Near(place)
      - Clear(place)
    post:
      - HandEmpty()
    del:
      - Holding(object)
      - Clear(place)
    cost: 2
  MoveAway:  # take the object standing on a spot and set it on a free one
    params: [{obstacle: object}, {place: spot}, {to: spot}]
    where:
      - On(obstacle, place)
      - Clear(to)
      - Open(to)
    prefer:
      - Aside(obstacle, to)
    pre:
      - HandEmpty()
      - Near(obstacle)
      - Open(obstacle)  # it may stand in a container whose door closed
      - Reachable(obstacle)
    post:
      - Clear(place)
    del:
      - Clear(to)
    cost: 3
  Unblock:  # take away what covers or stands in front of an object
    params: [{obstacle: object}, {object: object}, {to: spot}]
    where:
      - Blocks(obstacle, object)
      - Clear(to)
      - OutOfWay(obstacle, object, to)
      - Open(to)
    prefer:
      - Aside(obstacle, to)
    pre:
      - HandEmpty()
      - Near(obstacle)
      - Open(obstacle)  # it may stand in a container whose door closed
      - Reachable(obstacle)
    post:
      - Reachable(object)
    del:
      - Clear(to)
    cost: 3
  MakeRoomToUnblock:  # every spot out of the object's way is taken: Clear(to) makes room first
    skill: Unblock
    params: [{obstacle: object}, {object: object}, {to: spot}]
    where:
      - Blocks(obstacle, object)
      - OutOfWay(obstacle, object, to)
      - Open(to)
    pre:
      - HandEmpty()
      - Clear(to)
      - Near(obstacle)
      - Open(obstacle)  # it may stand in a container whose door closed
      - Reachable(obstacle)
    post:
      - Reachable(object)
    del:
      - Clear(to)
    cost: 5
  MoveTo:  # drive the base next to a target
    params: [{target: entity}]
    post:
      - Near(target)
    cost: 2
  Search:  # look for an object where it was last seen first, then further away
    params: [{object: object}]
    post:
      - Located(object)
    cost: 2
  OpenDoor:  # open the container a target is in (or the container itself)
    params: [{target: entity}, {container: container}]
    where:
      - Within(target, container)
    pre:
      - HandEmpty()
      - Near(container)
    post:
      - Open(target)
    cost: 2
