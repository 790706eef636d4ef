# The simulated RGB-D camera (llmbt perception module, src/perception/README.md).
# Lengths in metres, world frame. Keys left out keep their built-in defaults (these values).

resolution: [320, 240]   # pixels; a pinhole with square pixels
fov_y_deg: 55            # vertical field of view
range: [0.15, 3.5]       # nearer or farther returns are dropped
depth_noise: 0.001       # sigma of the range at 1 m; grows with the range squared (as a Kinect)
color_noise: 3           # sigma per channel, 0..255
shading: 0.25            # a face seen edge-on is this much darker than one seen head-on
board_thickness: 0.02    # shelf boards and panels
furniture_rgb: [170, 140, 100]
floor_rgb: [90, 90, 95]

# Where the camera stands. A fixed manipulator's: at base + position, looking at base + look_at
# (over the cargo table and the shelf). A mobile manipulator's: on a mast over its base, one
# frame for each level things rest on (a table's top, every layer of a shelf) of the furniture
# of its room within look_range: view_above that level (at most mobile_height up) and
# view_distance out from it on the robot's side, as an arm-held camera would look.
fixed_mount:
  position: [-0.45, 0, 1.0]
  look_at: [0.45, 0, 0.42]
mobile_height: 1.3
look_range: 2.5
view_above: 0.25
view_distance: 0.9
max_views: 8
