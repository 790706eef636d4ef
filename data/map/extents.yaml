# Extents of the locations and objects a semantic map gives no size (docs/semantic-map.md,
# "Extents when absent"). Metres. Keys left out keep their built-in defaults (these values).

# [size_x, size_y, size_z] by location kind, used when neither child locations nor a recognized
# support plane give the footprint; for furniture and containers size_z is the height of the
# top, for the others the free height above them.
by_kind:
  room: [4.0, 4.0, 2.6]
  furniture: [0.8, 0.5, 0.75]
  surface: [0.6, 0.4, 0.4]
  layer: [0.8, 0.3, 0.3]
  slot: [0.15, 0.15, 0.3]
  container: [0.6, 0.6, 0.9]

object_size: [0.06, 0.06, 0.06]  # an object without size_*
margin: 0.03          # kept around the objects (and children) a location is grown to cover
plane_distance: 0.5   # a recognized support plane this close (xy) to a location can be its top
plane_height: 0.05    # ... for a surface or layer, when its height is this close to the z
