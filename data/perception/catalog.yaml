# How things look to llmbt's perception module (src/perception/README.md).
#
# colors: the RGB the simulated camera paints each color name in, and the HSV ranges that name
#   a measured mean color (hue in degrees, saturation and value 0..1). The first entry whose
#   ranges all hold wins, so the achromatic ones come first and brown before orange.
colors:
  - {name: white, rgb: [235, 235, 230], saturation: [0, 0.18], value: [0.62, 1]}
  - {name: grey, rgb: [130, 130, 135], saturation: [0, 0.18], value: [0.2, 0.62]}
  - {name: black, rgb: [30, 30, 30], value: [0, 0.2]}
  - {name: brown, rgb: [125, 80, 45], hue: [[10, 45]], value: [0, 0.6]}
  - {name: red, rgb: [200, 35, 35], hue: [[340, 360], [0, 12]]}
  - {name: orange, rgb: [240, 135, 30], hue: [[12, 40]]}
  - {name: yellow, rgb: [230, 205, 40], hue: [[40, 70]]}
  - {name: green, rgb: [45, 165, 65], hue: [[70, 165]]}
  - {name: blue, rgb: [40, 85, 200], hue: [[165, 255]]}
  - {name: purple, rgb: [130, 60, 170], hue: [[255, 300]]}
  - {name: pink, rgb: [235, 120, 180], hue: [[300, 340]]}

# shapes: the shape words scenes use, by the class the recognizer fits (box, cylinder, sphere).
# The camera draws a word it does not find here as a box.
shapes:
  box: [cube, cuboid, box, block]
  cylinder: [cylinder, can, bottle]
  sphere: [sphere, ball]

# objects: what a cluster is called. The first entry whose class, color and sizes fit names it;
# a cluster no entry fits is written as name "unknown" with its class as shape. height is the
# size along z, width the larger side of the footprint (a diameter for round things), metres.
objects:
  # anything grey and boxy is what the simulator puts in the way (data/world/simulator.yaml)
  - {name: obstacle, shape: cuboid, class: box, colors: [grey], category: obstacle}
  # cargo sorting
  - {name: block, shape: cube, class: box, colors: [red, green, blue, yellow],
     height: [0.02, 0.08], width: [0.02, 0.08], category: cargo}
  - {name: cylinder, shape: cylinder, class: cylinder, colors: [red, green, blue, yellow],
     height: [0.02, 0.09], width: [0.02, 0.08], category: cargo}
  - {name: ball, shape: sphere, class: sphere, colors: [red, green, blue, yellow],
     width: [0.02, 0.09], category: cargo}
  # household service
  - {name: milk, shape: cuboid, class: box, colors: [white], height: [0.15, 0.25], category: drink}
  - {name: coke, shape: cylinder, class: cylinder, colors: [red], height: [0.09, 0.15],
     width: [0.05, 0.09], category: drink}
  - {name: water, shape: cylinder, class: cylinder, colors: [blue], height: [0.2, 0.3],
     width: [0.05, 0.09], category: drink}
  - {name: tea, shape: cylinder, class: cylinder, colors: [green], height: [0.17, 0.27],
     width: [0.05, 0.09], category: drink}
  - {name: juice, shape: cylinder, class: cylinder, colors: [orange], height: [0.2, 0.3],
     width: [0.05, 0.1], category: drink}
  - {name: cookie, shape: cylinder, class: cylinder, colors: [orange], height: [0.02, 0.06],
     width: [0.06, 0.1], category: snack}
  - {name: nut, shape: cylinder, class: cylinder, colors: [brown], height: [0.07, 0.13],
     width: [0.06, 0.1], category: snack}
  - {name: chocolate, shape: cuboid, class: box, colors: [brown], height: [0.01, 0.04],
     width: [0.1, 0.2], category: snack}
  - {name: bread, shape: cuboid, class: box, colors: [yellow], height: [0.07, 0.13],
     width: [0.14, 0.22], category: food}
  - {name: potato chips, shape: cuboid, class: box, colors: [yellow], height: [0.15, 0.25],
     width: [0.1, 0.2], category: snack}
  - {name: candy, shape: cuboid, class: box, colors: [red], height: [0.02, 0.06],
     width: [0.07, 0.13], category: snack}
  - {name: box of cookies, shape: cuboid, class: box, colors: [blue], height: [0.04, 0.08],
     width: [0.09, 0.15], category: snack}
  - {name: box, shape: cuboid, class: box, colors: [brown], height: [0.2, 0.4],
     width: [0.15, 0.25], category: obstacle}
