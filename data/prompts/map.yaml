# How the semantic map is shown to the model (src/reasoning/README.md). Placeholders in braces
# are filled from the map; every place and object gets one line.
text: |
  Semantic map of the scene "{scene}". The robot is a {robot}{robot_at}.{user_at}
  Places:
  {locations}
  Objects:
  {objects}
robot_at: " in {at}"
user_at: " The user is at {at}."
location: "- {name} (id {id}, {kind}{parent}{open})"
location_parent: ", part of {parent}"
location_open: {"true": ", open", "false": ", closed"}
object: "- {color} {shape} {name} (id {id}{category}) {where}"
object_category: ", {category}"
object_on: "on {on}"
object_held: "held by the robot"
robot_kinds: {fixed_manipulator: "fixed robot arm", mobile_manipulator: "mobile robot with an arm"}
