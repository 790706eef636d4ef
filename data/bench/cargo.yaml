# Benchmark requests for the cargo sorting scene (paper Table II): 5 cases x 20 user requests, each with its acceptable goal sets.
#
# Scene state these goals were written against (data/scenes/cargo_sorting.xml):
#   table    position_1 object_1 green block, position_2 object_2 red cylinder, position_3 object_3 blue ball
#   layer_1  position_11 object_4 yellow block, position_13 object_5 red block        (12, 14, 15 free)
#   layer_2  position_21 object_6 blue cylinder, position_24 object_7 green ball,
#            position_25 object_8 yellow cylinder                                     (22, 23 free)
#   layer_3  position_32 object_9 red ball, position_35 object_10 blue block          (31, 33, 34 free)
# "top layer" / "up top" is layer_3, "bottom" / "lowest" / "first" layer is layer_1.
# `goals`: each string is one acceptable goal set (atoms joined by "; "); any one of them is right.
# Where a request names a group that already has a member at the destination (the red things
# onto layer 3 or layer 1), both the full set and the set without that member are accepted.
scene: cargo_sorting
cases:
  - id: sort_by_color
    title: Sort by color
    disturbances: [drop, obstacle_on, cover, move]
    requests:
      - text: "Put all the blue things on layer 1."
        goals: ["On(object_3, layer_1); On(object_6, layer_1); On(object_10, layer_1)"]
      - text: "Could you please move every green object onto layer 3?"
        goals: ["On(object_1, layer_3); On(object_7, layer_3)"]
      - text: "I'd like the yellow stuff up on layer 3, please."
        goals: ["On(object_4, layer_3); On(object_8, layer_3)"]
      - text: "I'd like the red things up top."
        goals: ["On(object_2, layer_3); On(object_5, layer_3); On(object_9, layer_3)",
                "On(object_2, layer_3); On(object_5, layer_3)"]
      - text: "plase put evrything that is blue on layer 1"
        goals: ["On(object_3, layer_1); On(object_6, layer_1); On(object_10, layer_1)"]
      - text: "Sort the green ones onto layer 1, thanks!"
        goals: ["On(object_1, layer_1); On(object_7, layer_1)"]
      - text: "Can you gather the yelow items on the top layer of the shelf?"
        goals: ["On(object_4, layer_3); On(object_8, layer_3)"]
      - text: "My boss wants all the blue objects together on the first layer. Can you do that?"
        goals: ["On(object_3, layer_1); On(object_6, layer_1); On(object_10, layer_1)"]
      - text: "green stuff to layer 3 pls"
        goals: ["On(object_1, layer_3); On(object_7, layer_3)"]
      - text: "Would you kindly sort by color: blue on layer 1 and yellow on layer 3."
        goals: ["On(object_3, layer_1); On(object_6, layer_1); On(object_10, layer_1); On(object_4, layer_3); On(object_8, layer_3)"]
      - text: "all red on layer 1"
        goals: ["On(object_2, layer_1); On(object_5, layer_1); On(object_9, layer_1)",
                "On(object_2, layer_1); On(object_9, layer_1)"]
      - text: "Hey robot, everything green belongs on layer 1."
        goals: ["On(object_1, layer_1); On(object_7, layer_1)"]
      - text: "Put the blue things on layer 1 and the green things on layer 3, please."
        goals: ["On(object_3, layer_1); On(object_6, layer_1); On(object_10, layer_1); On(object_1, layer_3); On(object_7, layer_3)"]
      - text: "Could you collect all the yellow objects on layer three?"
        goals: ["On(object_4, layer_3); On(object_8, layer_3)"]
      - text: "i want all the blu stuff on the first layer"
        goals: ["On(object_3, layer_1); On(object_6, layer_1); On(object_10, layer_1)"]
      - text: "Please group the red objects on layer 3."
        goals: ["On(object_2, layer_3); On(object_5, layer_3); On(object_9, layer_3)",
                "On(object_2, layer_3); On(object_5, layer_3)"]
      - text: "Can the green things all go on the lowest layer of the shelf?"
        goals: ["On(object_1, layer_1); On(object_7, layer_1)"]
      - text: "Let's tidy up by colour: red things on layer 3, blue things on layer 1."
        goals: ["On(object_2, layer_3); On(object_5, layer_3); On(object_9, layer_3); On(object_3, layer_1); On(object_6, layer_1); On(object_10, layer_1)",
                "On(object_2, layer_3); On(object_5, layer_3); On(object_3, layer_1); On(object_6, layer_1); On(object_10, layer_1)"]
      - text: "Yellow things on the top layer, green things on the bottom layer, please."
        goals: ["On(object_4, layer_3); On(object_8, layer_3); On(object_1, layer_1); On(object_7, layer_1)"]
      - text: "I need every blue piece moved to layer 1 of the shelf."
        goals: ["On(object_3, layer_1); On(object_6, layer_1); On(object_10, layer_1)"]

  - id: fill_a_layer
    title: Fill a layer
    disturbances: [drop, obstacle_on, cover, move]
    requests:
      - text: "Fill up layer 3 with the three things on the table."
        goals: ["On(object_1, layer_3); On(object_2, layer_3); On(object_3, layer_3)"]
      - text: "Please fill the empty spots of layer 1 with everything that's on the table."
        goals: ["On(object_1, layer_1); On(object_2, layer_1); On(object_3, layer_1)"]
      - text: "Can you fill layer 2 with the yellow block and the red block?"
        goals: ["On(object_4, layer_2); On(object_5, layer_2)"]
      - text: "fill layer 1 with all the cylinders plz"
        goals: ["On(object_2, layer_1); On(object_6, layer_1); On(object_8, layer_1)"]
      - text: "I want layer 3 filled up with the cylinders."
        goals: ["On(object_2, layer_3); On(object_6, layer_3); On(object_8, layer_3)"]
      - text: "Could you fill the free places on layer 1 with the balls?"
        goals: ["On(object_3, layer_1); On(object_7, layer_1); On(object_9, layer_1)"]
      - text: "Fill position 1 of layer 3 with the green block, position 3 of layer 3 with the red cylinder and position 4 of layer 3 with the blue ball."
        goals: ["On(object_1, position_31); On(object_2, position_33); On(object_3, position_34)"]
      - text: "Fill the gaps on layer 1: the green ball goes in position 2 and the yellow cylinder in position 4."
        goals: ["On(object_7, position_12); On(object_8, position_14)"]
      - text: "Layer 2 has two holes, position 2 and position 3. Put the blue ball in position 2 and the green block in position 3, please."
        goals: ["On(object_3, position_22); On(object_1, position_23)"]
      - text: "Fill layer 3 with the stuff from layer 2, thank you!"
        goals: ["On(object_6, layer_3); On(object_7, layer_3); On(object_8, layer_3)"]
      - text: "Take whatever is on layer 2 and use it to fill layer 1."
        goals: ["On(object_6, layer_1); On(object_7, layer_1); On(object_8, layer_1)"]
      - text: "Fill layer 2 with the two things on layer 3."
        goals: ["On(object_9, layer_2); On(object_10, layer_2)"]
      - text: "could you fil layer 2 with the red cube and the yelow cube"
        goals: ["On(object_5, layer_2); On(object_4, layer_2)"]
      - text: "Please fill up the top layer with the objects on the table."
        goals: ["On(object_1, layer_3); On(object_2, layer_3); On(object_3, layer_3)"]
      - text: "Fill every empty slot on layer 1: red cylinder on position 2, blue ball on position 4, green block on position 5."
        goals: ["On(object_2, position_12); On(object_3, position_14); On(object_1, position_15)"]
      - text: "Fill position 2 of layer 2 with the red block and position 3 of layer 2 with the yellow block."
        goals: ["On(object_5, position_22); On(object_4, position_23)"]
      - text: "I'd like layer 1 completely full. Use the green ball, the yellow cylinder and the blue cylinder."
        goals: ["On(object_7, layer_1); On(object_8, layer_1); On(object_6, layer_1)"]
      - text: "Fill layer 3 with the blue ball, the green ball and the yellow cylinder please"
        goals: ["On(object_3, layer_3); On(object_7, layer_3); On(object_8, layer_3)"]
      - text: "Can the three empty spots on layer 3 get the green block, the green ball and the yellow block?"
        goals: ["On(object_1, layer_3); On(object_7, layer_3); On(object_4, layer_3)"]
      - text: "Fill the first layer with the red cylinder, the blue ball and the green ball. Thanks a lot!"
        goals: ["On(object_2, layer_1); On(object_3, layer_1); On(object_7, layer_1)"]

  - id: move_named_items
    title: Move named items
    disturbances: [drop, obstacle_on, cover, block]
    requests:
      - text: "Put the green block on position 2 of layer 1."
        goals: ["On(object_1, position_12)"]
      - text: "Could you please move the red cylinder to position 3 of layer 3?"
        goals: ["On(object_2, position_33)"]
      - text: "Move the blue ball to position 2 of layer 2."
        goals: ["On(object_3, position_22)"]
      - text: "plase put the yelow cylindr on position 4 of layer 1"
        goals: ["On(object_8, position_14)"]
      - text: "The green ball should go to position 1 of layer 3, thanks!"
        goals: ["On(object_7, position_31)"]
      - text: "I need the blue cylinder on position 3 of layer 2."
        goals: ["On(object_6, position_23)"]
      - text: "Take the thing on position 2 and put it on position 5 of layer 1."
        goals: ["On(object_2, position_15)"]
      - text: "Move the red ball from layer 3 down to position 2 of layer 2."
        goals: ["On(object_9, position_22)"]
      - text: "Could you put the blue block on position 4 of layer 3?"
        goals: ["On(object_10, position_34)"]
      - text: "Put the yellow block on position 3 of layer 3 and the blue ball on position 1 of layer 3."
        goals: ["On(object_4, position_33); On(object_3, position_31)"]
      - text: "Hey, the red block on the first layer, move it to position 4 of layer 3 please."
        goals: ["On(object_5, position_34)"]
      - text: "Move the item on position 1 to position 3 of layer 2."
        goals: ["On(object_1, position_23)"]
      - text: "put green cube at position 4 layer 3"
        goals: ["On(object_1, position_34)"]
      - text: "Would you mind moving the blue cylinder to position 1 of layer 3 and the green ball to position 3 of layer 3?"
        goals: ["On(object_6, position_31); On(object_7, position_33)"]
      - text: "The ball on the table needs to go to position 5 of layer 1."
        goals: ["On(object_3, position_15)"]
      - text: "I'd like the cylinder that's on the table put on position 2 of layer 2."
        goals: ["On(object_2, position_22)"]
      - text: "Move the yellow thing on layer 1 over to position 5 of layer 1."
        goals: ["On(object_4, position_15)"]
      - text: "Please put the red ball on position 4 of layer 1 and the blue block on position 2 of layer 1."
        goals: ["On(object_9, position_14); On(object_10, position_12)"]
      - text: "can u put the blu ball on positon 1 of layer 3, thx"
        goals: ["On(object_3, position_31)"]
      - text: "Move the red block to position 2 of layer 1, then put the green ball where the red block was."
        goals: ["On(object_5, position_12); On(object_7, position_13)"]

  - id: clear_a_slot
    title: Clear a slot
    disturbances: [drop, obstacle_on, cover, block]
    requests:
      - text: "Please clear position 2 by putting the red cylinder on layer 1."
        goals: ["On(object_2, layer_1)"]
      - text: "I need position 1 of layer 1 free. Move what's there to layer 3."
        goals: ["On(object_4, layer_3)"]
      - text: "Could you empty position 3? Put the ball somewhere on the shelf."
        goals: ["On(object_3, shelf)"]
      - text: "Free up position 3 of layer 1 - the red block can go on position 2 of layer 2."
        goals: ["On(object_5, position_22)"]
      - text: "make position 1 empty, put the green block on layer 2 plz"
        goals: ["On(object_1, layer_2)"]
      - text: "Position 5 of layer 2 has to be empty for a new box. Move the yellow cylinder onto layer 1, thanks."
        goals: ["On(object_8, layer_1)"]
      - text: "Get the blue cylinder off position 1 of layer 2 and onto position 3 of layer 3 so that spot is clear."
        goals: ["On(object_6, position_33)"]
      - text: "Can you clear position 4 of layer 2? Just move that ball to layer 3."
        goals: ["On(object_7, layer_3)"]
      - text: "I want position 2 of layer 3 empty. Put whatever is on it on position 4 of layer 1."
        goals: ["On(object_9, position_14)"]
      - text: "Clear position 5 of layer 3 by moving the blue block down to layer 2."
        goals: ["On(object_10, layer_2)"]
      - text: "empty positon 2 plase, the cylindr goes to layer 3"
        goals: ["On(object_2, layer_3)"]
      - text: "Would you make room on position 1 of layer 1? The yellow block can go to position 5 of layer 1."
        goals: ["On(object_4, position_15)"]
      - text: "Position 1 needs to be free. Put the thing on it on position 2 of layer 1."
        goals: ["On(object_1, position_12)"]
      - text: "Free position 3 of layer 1 by moving its block to layer 3."
        goals: ["On(object_5, layer_3)"]
      - text: "I need an empty spot at position 3 on the table. Move the blue ball to position 2 of layer 2."
        goals: ["On(object_3, position_22)"]
      - text: "Clear out position 4 of layer 2 for me: the green ball goes to position 5 of layer 1."
        goals: ["On(object_7, position_15)"]
      - text: "Hi! Could position 5 of layer 2 be emptied? Move the yellow cylinder to position 1 of layer 3, please."
        goals: ["On(object_8, position_31)"]
      - text: "Take the red ball off position 2 of layer 3 and put it on layer 1, I need that spot free."
        goals: ["On(object_9, layer_1)"]
      - text: "Free up position 1 of layer 2 - put the cylinder that's there on the shelf's first layer."
        goals: ["On(object_6, layer_1)"]
      - text: "Please clear position 2 and position 3: put the red cylinder on layer 1 and the blue ball on layer 3."
        goals: ["On(object_2, layer_1); On(object_3, layer_3)"]

  - id: mixed
    title: Mixed instructions
    disturbances: [drop, obstacle_on, cover, move]
    requests:
      - text: "Put the green block on position 2 of layer 1 and all the yellow things on layer 3."
        goals: ["On(object_1, position_12); On(object_4, layer_3); On(object_8, layer_3)"]
      - text: "Please move the blue ball to position 3 of layer 2, then put the red block on position 1 of layer 3."
        goals: ["On(object_3, position_23); On(object_5, position_31)"]
      - text: "Clear position 2 by putting the red cylinder on layer 3, and move the green ball to position 4 of layer 1."
        goals: ["On(object_2, layer_3); On(object_7, position_14)"]
      - text: "First the yellow cylinder to position 2 of layer 2, then the blue block to position 5 of layer 1, and finally the green block onto layer 3."
        goals: ["On(object_8, position_22); On(object_10, position_15); On(object_1, layer_3)"]
      - text: "put the blue stuff on layer 1 and the green ball on position 3 of layer 3"
        goals: ["On(object_3, layer_1); On(object_6, layer_1); On(object_10, layer_1); On(object_7, position_33)"]
      - text: "Could you put the red ball on position 2 of layer 2 and the blue cylinder on position 1 of layer 3? Thanks!"
        goals: ["On(object_9, position_22); On(object_6, position_31)"]
      - text: "I'd like the two green things on layer 3, and the yellow block moved to position 3 of layer 2."
        goals: ["On(object_1, layer_3); On(object_7, layer_3); On(object_4, position_23)"]
      - text: "Move the ball from the table to position 2 of layer 1, then put the red cylinder where the ball was."
        goals: ["On(object_3, position_12); On(object_2, position_3)"]
      - text: "Empty position 1 of layer 1 by moving the yellow block to layer 2, and put the green block on position 4 of layer 1."
        goals: ["On(object_4, layer_2); On(object_1, position_14)"]
      - text: "plase move the yelow cylindr to layer 1 and the red ball to position 3 of layer 2"
        goals: ["On(object_8, layer_1); On(object_9, position_23)"]
      - text: "Three things: blue ball to position 1 of layer 3, green ball to position 4 of layer 3, red block to position 2 of layer 2."
        goals: ["On(object_3, position_31); On(object_7, position_34); On(object_5, position_22)"]
      - text: "Put the cylinders on layer 1 and the blue block on position 2 of layer 2."
        goals: ["On(object_2, layer_1); On(object_6, layer_1); On(object_8, layer_1); On(object_10, position_22)"]
      - text: "Hey robot, grab the green block and put it on layer 2, then put the red cylinder on position 5 of layer 1."
        goals: ["On(object_1, layer_2); On(object_2, position_15)"]
      - text: "Could you first free position 3 of layer 1 by moving the red block to layer 3, and then put the blue ball on position 3 of layer 1?"
        goals: ["On(object_5, layer_3); On(object_3, position_13)"]
      - text: "I want the yellow things on layer 3 and the green ball on position 2 of layer 1."
        goals: ["On(object_4, layer_3); On(object_8, layer_3); On(object_7, position_12)"]
      - text: "move red block to position 4 layer 3, blue cylinder to position 2 layer 1, thx"
        goals: ["On(object_5, position_34); On(object_6, position_12)"]
      - text: "Sort the green things onto layer 1 and clear position 2 of layer 3 by moving the red ball to layer 2."
        goals: ["On(object_1, layer_1); On(object_7, layer_1); On(object_9, layer_2)"]
      - text: "Put the blue ball on position 2 of layer 2, the green block on position 3 of layer 2, and then everything from layer 3 onto layer 1."
        goals: ["On(object_3, position_22); On(object_1, position_23); On(object_9, layer_1); On(object_10, layer_1)"]
      - text: "Please put the thing on position 1 onto layer 3 and the thing on position 3 onto layer 1."
        goals: ["On(object_1, layer_3); On(object_3, layer_1)"]
      - text: "My shelf is a mess! Put the red block on position 1 of layer 3 and the yellow block on position 3 of layer 3, then the blue ball on layer 2 please."
        goals: ["On(object_5, position_31); On(object_4, position_33); On(object_3, layer_2)"]
