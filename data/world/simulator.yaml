# Settings of the kinematic simulator (llmbt world module, src/world/README.md).
# Lengths in metres, world frame. Keys left out keep their built-in defaults (these values).

# Ticks each skill takes, counting the tick it starts on. MoveTo's come from base_speed.
skill_ticks:
  Pick: 3
  Place: 3
  PlaceIn: 3
  PutDown: 3
  MoveAway: 5  # compound: pick the obstacle, carry it, set it down
  Unblock: 5
  OpenDoor: 2

base_speed: 0.5        # m the mobile base drives per tick (MoveTo: ceil(distance / speed) ticks)
arm_reach: 0.9         # Near: horizontal distance from the base to the target's footprint
standoff: 0.5          # MoveTo stops this far from the target's footprint; less than arm_reach
base_clearance: 0.25   # and at least this far outside any furniture's footprint (the base's half width)
lift_height: 0.05      # Pick lifts the object this much above where it stood
height_tolerance: 0.01 # On: how far an object's bottom may be from the support height
front_gap: 0.12        # Reachable: something standing this close in front of an object blocks it
placement_margin: 0.02 # free space kept around an object set down where a place has no slot
placement_grid: 0.02   # pitch of the candidate poses over such a place (docs/semantic-map.md)

# What obstacle_on, cover and block disturbances put into the world (ids obstacle_1, ...).
obstacle:
  name: obstacle
  color: grey
  shape: cuboid
  category: obstacle
  size: [0.06, 0.06, 0.06]
  gap: 0.02            # block: how far in front of the object it appears
