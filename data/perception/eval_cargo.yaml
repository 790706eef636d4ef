# Random cargo scenes for `llmbt eval-recognition` (src/perception/README.md): objects of these
# kinds, colors and sizes set down on random free slots of the places.
objects: [6, 12]           # how many per scene, inclusive
kinds:                     # shape word -> the name a person gives it
  cube: block
  cylinder: cylinder
  sphere: ball
colors: [red, green, blue, yellow]
size: [0.04, 0.06]         # width (diameter) and height, metres, drawn uniformly
category: cargo
