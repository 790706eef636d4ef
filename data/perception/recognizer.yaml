# The recognizer: point cloud + static map of the place -> objects (src/perception/README.md).
# Lengths in metres. Keys left out keep their built-in defaults (these values).

voxel_leaf: 0.005          # VoxelGrid leaf
support_band: 0.025        # points this far under a support height are its board or table edge
wall_margin: 0.025         # shelves and open containers: their walls are this far inside the sides
max_object_height: 0.4     # free height over a furniture top or a layer without a size
plane_distance: 0.005      # support planes: RANSAC inlier distance
plane_angle_deg: 5         # their normal may lean this far from vertical
plane_min_points: 50
cluster_tolerance: 0.015   # neighbours closer than this join a cluster ...
cluster_min_points: 12
fragment_gap: 0.03         # clusters of one tint this close are one object seen edge-on in parts
min_object_height: 0.008   # a flatter cluster is a top face whose sides are hidden
chromaticity_distance: 0.07  # ... unless their (r, g, b) / (r + g + b) differ more
brightness_ratio: 0.55       # ... or one is less than this share as bright as the other
max_object_size: 0.4       # a larger cluster is structure, not an object
support_tolerance: 0.03    # a cluster's lowest point may be this far above its support
stack_tolerance: 0.012     # its lowest point this close to another's top: it stands on it
stack_gap: 0.02            # ... or this far above it: the top of the one below is hidden
fit_distance: 0.003        # sphere and circle fits: RANSAC inlier distance
min_inlier_share: 0.75     # the share of points a shape model must explain
min_radius: 0.008
max_radius: 0.15

# The survey, when a location of the places has no extent (or nothing was found): horizontal
# planes in the whole cloud give the missing footprints, and new surfaces.
survey_leaf: 0.01          # the whole cloud on this coarser grid
plane_gap: 0.05            # parts of one plane this close are one (far rows of a top lie apart)
min_plane_side: 0.1        # a narrower part is a row of a wall, not a plane
