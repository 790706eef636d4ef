# Settings of the physics world (llmbt physics module, src/physics/README.md): MuJoCo 2.2.
# Seconds, metres, radians. Keys left out keep their built-in defaults (these values).

timestep: 0.002        # s of one physics step
tick_seconds: 0.05     # simulated s between two ticks of the tree (25 steps)
joint_speed: 1.2       # rad/s: the fastest any arm joint turns
tool_speed: 0.3        # m/s: the fastest the gripper moves along a straight line
ramp_seconds: 0.25     # s to speed up and to slow down (acceleration = speed / ramp)
finger_speed: 0.1      # m/s of each finger
base_speed: 0.5        # m/s of the mobile base
door_speed: 1.5        # rad/s of a door's hinge
door_open_angle: 1.75  # rad an opened door turns
approach: 0.12         # m the gripper comes from, in front of where it grasps or sets down
release_height: 0.004  # m over its support a set-down object is let go
density: 400           # kg/m3 of the objects: their mass comes from their size
friction: 1.0          # sliding friction of every surface
settled_speed: 0.03    # m/s: an object slower than this is settled (On needs it)
max_skill_seconds: 60  # s: a skill that has not finished by then fails

arm_file: robots/ur_arm.xml         # relative to the data folder
base_file: robots/mobile_base.xml   # the mobile manipulator's base, the arm on top
obstacles: 4           # bodies kept aside for what obstacle_on, cover and block bring in
