# Action Template Library: a fixed arm that sorts cargo between a table and a shelf, and opens
# the drawers and cabinets within its reach.
#
# types       which entities of the semantic map a parameter of that type ranges over
# predicates  typed parameters and a conflict `type`: Insert puts an expanded subtree before
#             a higher-priority condition that holds and shares a type with the new
#             preconditions (Holding and HandEmpty share `hand`); `robot: true` marks a
#             condition about the robot itself, which as a goal comes after the others;
#             `stepping_stone: true` one BTs Update may make true for a while before the goals
#             when they would end the run unachieved (it looks ahead in a model of the world
#             for one from which every goal can be reached, src/update/README.md)
# actions     params, `where` (conditions that choose, from the current world, the parameters
#             a failed condition does not bind), `prefer` (conditions a free choice should
#             meet when one can), `pre`, `post` (what Expand matches), `del`,
#             `cost` (Expand lists the cheapest first)
# Conditions are written Name(arg, ...); in YAML lists they go one per line (`- On(a, b)`),
# since a flow list [On(a, b)] would split at the comma.
domain: fixed_manipulator

types:
  object: {objects: true}
  spot: {locations: [slot, surface]}  # where one object can be set down
  area: {locations: [layer, furniture, container]}  # holds spots: On(o, layer_2) is on one of them
  place: {locations: [slot, surface, layer, furniture, container]}
  container: {locations: [container]}
  entity: {objects: true, locations: [slot, surface, layer, furniture, container]}

predicates:
  On: {params: [{object: object}, {place: place}], type: placement, stepping_stone: true}
  Clear: {params: [{place: spot}], type: placement}
  Holding: {params: [{object: object}], type: hand, robot: true}
  HandEmpty: {params: [], type: hand, robot: true}
  Reachable: {params: [{object: object}], type: access}
  # Relations the world reports but no action makes true: used in `where` only.
  Blocks: {params: [{obstacle: object}, {object: object}], type: access}
  # Set down on a spot, the object would stand out of the way: nothing in front of it, and it
  # in front of nothing. A `prefer` term: free spots that meet it are chosen first.
  Aside: {params: [{object: object}, {place: spot}], type: access}
  # Set down on a spot of `to`, taken or not, the obstacle would no longer block the object.
  OutOfWay: {params: [{obstacle: object}, {object: object}, {to: spot}], type: access}
  Within: {params: [{target: entity}, {location: place}], type: placement}
  # The arm cannot drive: what is out of its reach stays out of it (a `where` term, so that an
  # out-of-reach place is rejected with its reason and a free spot is chosen within reach).
  Near: {params: [{target: entity}], type: access, robot: true}
  # A container's door or drawer within reach the arm opens (OpenDoor); what stands in it is
  # out of the arm's use until then.
  Open: {params: [{target: entity}], type: door}

actions:
  Pick:
    params: [{object: object}]
    where:
      - Near(object)
    pre:
      - HandEmpty()
      - Open(object)
      - Reachable(object)
    post:
      - Holding(object)
    del:
      - HandEmpty()
    cost: 1
  Place:
    params: [{object: object}, {place: spot}]
    where:
      - Near(place)
    pre:
      - Holding(object)
      - Open(place)
      - Clear(place)
    post:
      - On(object, place)
      - HandEmpty()
    del:
      - Holding(object)
      - Clear(place)
    cost: 1
  PlaceIn:  # place on a free spot of a layer, a piece of furniture or a container
    params: [{object: object}, {area: area}, {place: spot}]
    where:
      - Within(place, area)
      - Clear(place)
      - Near(place)
    prefer:
      - Aside(object, place)
    pre:
      - Holding(object)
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
      - Near(place)
    pre:
      - Holding(object)
      - Open(place)
      - Clear(place)
    post:
      - On(object, area)
    del:
      - Holding(object)
      - Clear(place)
    cost: 4
  PutDown:  # set the held object down on a free spot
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
      - Near(obstacle)  # out of the arm's reach, it cannot be taken away
      - Clear(to)
      - Near(to)
      - Open(to)
    prefer:
      - Aside(obstacle, to)
    pre:
      - HandEmpty()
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
      - Near(obstacle)
      - Clear(to)
      - OutOfWay(obstacle, object, to)
      - Near(to)
      - Open(to)
    prefer:
      - Aside(obstacle, to)
    pre:
      - HandEmpty()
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
      - Near(obstacle)
      - OutOfWay(obstacle, object, to)
      - Near(to)
      - Open(to)
    pre:
      - HandEmpty()
      - Clear(to)
      - Open(obstacle)  # it may stand in a container whose door closed
      - Reachable(obstacle)
    post:
      - Reachable(object)
    del:
      - Clear(to)
    cost: 5
  OpenDoor:  # open the container a target is in (or the container itself), within reach
    params: [{target: entity}, {container: container}]
    where:
      - Within(target, container)
      - Near(container)
    pre:
      - HandEmpty()
    post:
      - Open(target)
    cost: 2
