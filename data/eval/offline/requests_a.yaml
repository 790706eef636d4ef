# Sealed evaluation set: 40 plain-language requests, 20 per scene, 10 per kind.
# Goals use exact map ids, in the order the request asks for them.

# ---------------- household_service ----------------
- id: household_01_polite
  scene: household_service
  request: "could you please put the coke on the top of the counter, thanks!"
  goals: ["On(coke, counter_top)"]
- id: household_02_polite
  scene: household_service
  request: "Put the tea on the desk for me, please."
  goals: ["On(tea, desk_top)"]
- id: household_03_polite
  scene: household_service
  request: "Take the bread, if you can, to position 9 of the table."
  goals: ["On(bread, table_position_9)"]
- id: household_04_polite
  scene: household_service
  request: "Could you open the fridge, please?"
  goals: ["Open(fridge)"]
- id: household_05_polite
  scene: household_service
  request: "Please go to the kitchen, thank you."
  goals: ["Near(kitchen)"]

- id: household_06_whereami
  scene: household_service
  request: "I'm at the desk, bring me the water."
  goals: ["On(water, desk_top)"]
- id: household_07_whereami
  scene: household_service
  request: "I'm sitting at the table. Bring me the coke."
  goals: ["On(coke, table)"]
- id: household_08_whereami
  scene: household_service
  request: "I'm standing by the counter in the kitchen, bring me the chocolate."
  goals: ["On(chocolate, counter_top)"]
- id: household_09_whereami
  scene: household_service
  request: "I'm at my desk, bring me the milk and the cookie."
  goals: ["On(milk, desk_top)", "On(cookie, desk_top)"]
- id: household_10_whereami
  scene: household_service
  request: "I'm over at the counter, bring me the juice from the fridge."
  goals: ["On(juice, counter_top)"]

- id: household_11_common
  scene: household_service
  request: "take the water to the table"
  goals: ["On(water, table)"]
- id: household_12_common
  scene: household_service
  request: "put the box on the top of the counter"
  goals: ["On(box, counter_top)"]
- id: household_13_common
  scene: household_service
  request: "put the cookie on layer 2 of the shelf"
  goals: ["On(cookie, layer_2)"]
- id: household_14_common
  scene: household_service
  request: "put the nut on position 3 of layer 1"
  goals: ["On(nut, position_13)"]
- id: household_15_common
  scene: household_service
  request: "pick up the box of cookies"
  goals: ["Holding(cookie_box)"]

- id: household_16_several
  scene: household_service
  request: "bring me the milk and the juice"
  goals: ["On(milk, desk_top)", "On(juice, desk_top)"]
- id: household_17_several
  scene: household_service
  request: "put the coke and the tea on the table"
  goals: ["On(coke, table)", "On(tea, table)"]
- id: household_18_several
  scene: household_service
  request: "put the chocolate, the candy and the cookie on the top of the counter"
  goals: ["On(chocolate, counter_top)", "On(candy, counter_top)", "On(cookie, counter_top)"]
- id: household_19_several
  scene: household_service
  request: "move the green block to layer 3 and the yellow block to layer 1"
  goals: ["On(object_2, layer_3)", "On(object_4, layer_1)"]
- id: household_20_several
  scene: household_service
  request: "put the bread on the top of the desk and the potato chips on the top of the counter"
  goals: ["On(bread, desk_top)", "On(potato_chips, counter_top)"]

# ---------------- cargo_sorting ----------------
- id: cargo_01_polite
  scene: cargo_sorting
  request: "please put the yellow block on position 2 of layer 2"
  goals: ["On(object_4, position_22)"]
- id: cargo_02_polite
  scene: cargo_sorting
  request: "could you move the red cylinder to layer 3, thanks"
  goals: ["On(object_2, layer_3)"]
- id: cargo_03_polite
  scene: cargo_sorting
  request: "put the green ball, if you can, on position 4 of layer 3"
  goals: ["On(object_7, position_34)"]
- id: cargo_04_polite
  scene: cargo_sorting
  request: "would you kindly pick up the blue ball for me"
  goals: ["Holding(object_3)"]
- id: cargo_05_polite
  scene: cargo_sorting
  request: "place the blue block on position 5 of layer 1 please, thank you!"
  goals: ["On(object_10, position_15)"]

- id: cargo_06_whereami
  scene: cargo_sorting
  request: "bring me the red ball"
  goals: ["QUESTION"]
- id: cargo_07_whereami
  scene: cargo_sorting
  request: "hand me the blue cylinder"
  goals: ["QUESTION"]
- id: cargo_08_whereami
  scene: cargo_sorting
  request: "bring the green block over to me"
  goals: ["QUESTION"]
- id: cargo_09_whereami
  scene: cargo_sorting
  request: "bring me the yellow cylinder and the red block"
  goals: ["QUESTION"]
- id: cargo_10_whereami
  scene: cargo_sorting
  request: "give me the blue ball"
  goals: ["QUESTION"]

- id: cargo_11_common
  scene: cargo_sorting
  request: "put the green block on position 3 of layer 3"
  goals: ["On(object_1, position_33)"]
- id: cargo_12_common
  scene: cargo_sorting
  request: "move the yellow cylinder onto position 1 of layer 3"
  goals: ["On(object_8, position_31)"]
- id: cargo_13_common
  scene: cargo_sorting
  request: "put the red block on position 4 of layer 1"
  goals: ["On(object_5, position_14)"]
- id: cargo_14_common
  scene: cargo_sorting
  request: "take the red ball off the shelf and put it on layer 2"
  goals: ["On(object_9, layer_2)"]
- id: cargo_15_common
  scene: cargo_sorting
  request: "put the ball on layer 3"
  goals: ["QUESTION"]

- id: cargo_16_several
  scene: cargo_sorting
  request: "put the red block and the blue block on layer 2"
  goals: ["On(object_5, layer_2)", "On(object_10, layer_2)"]
- id: cargo_17_several
  scene: cargo_sorting
  request: "move the blue ball to position 2 of layer 1 and the red cylinder to position 3 of layer 2"
  goals: ["On(object_3, position_12)", "On(object_2, position_23)"]
- id: cargo_18_several
  scene: cargo_sorting
  request: "put the green block, the blue ball and the red cylinder on layer 1"
  goals: ["On(object_1, layer_1)", "On(object_3, layer_1)", "On(object_2, layer_1)"]
- id: cargo_19_several
  scene: cargo_sorting
  request: "put the yellow block on layer 3 and the blue cylinder on layer 3 too"
  goals: ["On(object_4, layer_3)", "On(object_6, layer_3)"]
- id: cargo_20_several
  scene: cargo_sorting
  request: "put the green ball on position 3 of layer 3, then the yellow cylinder on position 4 of layer 3"
  goals: ["On(object_7, position_33)", "On(object_8, position_34)"]
