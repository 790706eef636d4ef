scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_ac_01_terse
    steps: |
      1. Pick up the red block.
      2. Place the red block on position 2 of layer 2.
    goals: ["On(object_5, position_22)"]

  - id: cargo_ac_02_terse
    steps: |
      1. Pick up object 4.
      2. Place object 4 on position 12.
      3. Pick up object 9.
      4. Place object 9 on position 33.
    goals: ["On(object_4, position_12)", "On(object_9, position_33)"]

  - id: cargo_ac_03_terse_error
    errors: true
    steps: |
      1. Pick up the blue ball.
      2. Place the blue ball on position 4 of layer 4.
      3. Pick up the green ball.
      4. Place the green ball on position 3 of layer 3.
    goals: ["On(object_7, position_33)"]

  - id: cargo_ac_04_terse
    steps: |
      1. Pick up the green block.
      2. Place the green block on position 5 of layer 1.
      3. Pick up the yellow cylinder.
      4. Place the yellow cylinder on position 1.
      5. Pick up the blue block.
    goals: ["On(object_1, position_15)", "On(object_8, position_1)", "Holding(object_10)"]

  - id: cargo_ac_05_terse
    steps: |
      1. Pick up the red cylinder.
      2. Place the red cylinder on position 14.
      3. Pick up the blue cylinder.
      4. Place the blue cylinder on position 23.
      5. Pick up the red cylinder.
      6. Place the red cylinder on position 31.
    goals: ["On(object_6, position_23)", "On(object_2, position_31)"]

  - id: cargo_ac_06_terse_error
    errors: true
    steps: |
      1. Pick up the blue ball.
      2. Place the blue ball on position 34.
      3. Push the yellow block to position 15.
    goals: ["On(object_3, position_34)"]

  - id: cargo_ac_07_chatty
    steps: |
      Sure! Here's the plan to move the green ball up to the top layer:

      1. Pick up the green ball. (It is currently on position 4 of layer 2.)
      2. Place the green ball on position 4 of layer 3. (This spot is free.)

      Let me know if you'd like anything else moved!
    goals: ["On(object_7, position_34)"]

  - id: cargo_ac_08_chatty
    steps: |
      Of course! Here are the steps to line up all the cylinders on layer 1:

      1. Pick up the red cylinder. (from the table)
      2. Place the red cylinder on position 2 of layer 1.
      3. Pick up the blue cylinder. (it sits on layer 2)
      4. Place the blue cylinder on position 4 of layer 1.
      5. Pick up the yellow cylinder.
      6. Place the yellow cylinder on position 4 of layer 1.

      Correction: step 6 should be "Place the yellow cylinder on position 5 of layer 1", since position 4 of layer 1 is already taken by the blue cylinder.

      Hope this helps!
    goals: ["On(object_2, position_12)", "On(object_6, position_14)", "On(object_8, position_15)"]

  - id: cargo_ac_09_chatty_error
    errors: true
    steps: |
      Happy to help! Based on the map, here's what I would do:

      1. Pick up the red ball. (position 2 of layer 3)
      2. Place the red ball on position 1 of layer 3. (keeps it on the same layer)
      3. Pick up the white ball. (so it can be handed over)

      That should do it. Let me know if the white ball is somewhere else!
    goals: ["On(object_9, position_31)"]

  - id: cargo_ac_10_chatty
    steps: |
      Alright, let's clear the table completely:

      1. Pick up the green block. [it's on position 1]
      2. Place the green block on position 2 of layer 1.
      3. Pick up the red cylinder. [position 2]
      4. Place the red cylinder on position 3 of layer 2.
      5. Pick up the blue ball. [position 3]
      6. Place the blue ball on position 1 of layer 3.

      Correction: step 4 should be "Place the red cylinder on position 3 of layer 3", so that layer 2 keeps a free spot.

      After this all three objects are on the shelf and the table is empty. Anything else?
    goals: ["On(object_1, position_12)", "On(object_2, position_33)", "On(object_3, position_31)"]

  - id: cargo_ac_11_chatty_error
    errors: true
    steps: |
      Great, this is a quick one. Here you go:

      1. Pick up the yellow block. (position 1 of layer 1)
      2. Place the yellow block on the free position of layer 2.
      3. Pick up the blue cylinder. (position 1 of layer 2)
      4. Place the blue cylinder on position 5 of layer 1.

      Both objects will then be in their new spots. Have a nice day!
    goals: ["On(object_6, position_15)"]

  - id: cargo_ac_12_chatty
    steps: |
      I'd love to help, but the request is a little unclear: there are four blocks in the scene (green, yellow, red and blue), and I can't tell which one you want moved.

      QUESTION: Which block should I move to layer 3, the green, the yellow, the red or the blue one?
    goals: []

  - id: cargo_ac_13_markdown
    steps: |
      ## Steps

      1. **Pick up** the **blue block**
         - it is on position 5 of layer 3
      2. **Place** the blue block on **position 4 of layer 1**
      3. **Pick up** the **red ball**
         - it is on position 2 of layer 3
      4. **Place** the red ball on **position 3 of layer 2**
    goals: ["On(object_10, position_14)", "On(object_9, position_23)"]

  - id: cargo_ac_14_markdown
    steps: |
      ### Plan

      | Step | Action  | Object          | Place                 |
      |------|---------|-----------------|-----------------------|
      | 1    | Pick up | yellow cylinder |                       |
      | 2    | Place   | yellow cylinder | position 2 of layer 2 |
      | 3    | Pick up | green block     |                       |
      | 4    | Place   | green block     | position 5 of layer 2 |
    goals: ["On(object_8, position_22)", "On(object_1, position_25)"]

  - id: cargo_ac_15_markdown_error
    errors: true
    steps: |
      ### Steps (JSON)

      ```json
      ["1. Pick up the red cylinder.", "2. Place the red cylinder on position 1 of layer 3.", "3. Rotate the blue ball by 90 degrees.", "4. Pick up the green ball.", "5. Place the green ball on position 3 of layer 3."]
      ```
    goals: ["On(object_2, position_31)", "On(object_7, position_33)"]

  - id: cargo_ac_16_markdown
    steps: |
      # Plan

      Here are the steps:

      ```
      1. Pick up object 6.
      2. Place object 6 on position 22.
      3. Pick up object 3.
      4. Place object 3 on position 21.
      ```
    goals: ["On(object_6, position_22)", "On(object_3, position_21)"]

  - id: cargo_ac_17_markdown_error
    errors: true
    steps: |
      # Sorting plan

      ## Phase 1: balls
      1. **Pick up** the green ball.
      2. **Place** the green ball on position 1 of layer 3.

      ## Phase 2: blocks
      3. **Pick up** the yellow block.
      4. **Place** the yellow block on position 6 of layer 3.
    goals: ["On(object_7, position_31)"]

  - id: cargo_ac_18_drifting
    steps: |
      1. pick(object_5)
      2. place(object_5, position_22)
      3. pick(object_1)
      4. place(object_1, position_13)
    goals: ["On(object_5, position_22)", "On(object_1, position_13)"]

  - id: cargo_ac_19_drifting_error
    errors: true
    steps: |
      1. grab the red ball and drop it on position 1 of layer 3
      2. take the block and set it down on position 2 of layer 1
      3. move the blue cylinder from position 21 to position 23
    goals: ["On(object_9, position_31)", "On(object_6, position_23)"]

  - id: cargo_ac_20_drifting
    steps: |
      1. Pick up the yelow block [object_4].
      2. Put it on positon 14 [position_14].
      3. Pick the gren ball (object_7)
      4. set it down at position 5 of layer 1
    goals: ["On(object_4, position_14)", "On(object_7, position_15)"]

  - id: cargo_ac_21_drifting_error
    errors: true
    steps: |
      1. fetch the blue ball from the table
      2. place it on position 3 of layer 2, sorry, position 4 of layer 3
      3. bring the black cylinder to position 15
    goals: ["On(object_3, position_34)"]

  - id: cargo_ac_22_drifting
    steps: |
      1. Pick up the red block.
      2. Place it on position 2 of layer 1.

      Wait, I misread the request, it asked for the red cylinder. Starting over:

      1. Pick up the red cylinder.
      2. Place it on the empty position between the yellow block and the red block.
      3. Pick up the blue block.
      4. Put it where the red cylinder was.
    goals: ["On(object_2, position_12)", "On(object_10, position_2)"]

  - id: cargo_ac_23_drifting_error
    errors: true
    steps: |
      ok so:
      1) take the green block and the blue ball off the table and put them both on layer 3
      2) wipe the table
      3) then grab the yellow cylinder and just hold it
    goals: ["On(object_1, layer_3)", "On(object_3, layer_3)", "Holding(object_8)"]

  - id: cargo_ac_24_reasoning
    steps: |
      <think>
      The user wants all the balls on layer 1. The balls are the blue ball (position 3), the green ball (position 4 of layer 2) and the red ball (position 2 of layer 3). Layer 1 has the yellow block on position 1 and the red block on position 3, so positions 2, 4 and 5 of layer 1 are free. Blue goes to 2, green to 4, red to 5.
      </think>
      1. Pick up the blue ball.
      2. Place the blue ball on position 2 of layer 1.
      3. Pick up the green ball.
      4. Place the green ball on position 4 of layer 1.
      5. Pick up the red ball.
      6. Place the red ball on position 5 of layer 1.
    goals: ["On(object_3, position_12)", "On(object_7, position_14)", "On(object_9, position_15)"]

  - id: cargo_ac_25_reasoning_error
    errors: true
    steps: |
      Analysis: The yellow cylinder has to leave position 5 of layer 2; position 3 of layer 2 is free, so it can go there. After that the user wants the robot to hold a cylinder ready for the next order.

      Answer:
      1. Pick up the yellow cylinder.
      2. Place the yellow cylinder on position 3 of layer 2.
      3. Pick up the cylinder.
    goals: ["On(object_8, position_23)"]

  - id: cargo_ac_26_reasoning
    steps: |
      Plan: The user wants the red block on position 3 of the table, but the blue ball is standing there. So the blue ball must go somewhere free first, for example position 5 of layer 1. Then the red block can be moved from layer 1 to position 3.

      Final answer:
      1. Pick up the blue ball.
      2. Place the blue ball on position 5 of layer 1.
      3. Pick up the red block.
      4. Place the red block on position 3.
    goals: ["On(object_3, position_15)", "On(object_5, position_3)"]

  - id: cargo_ac_27_reasoning_error
    errors: true
    steps: |
      <think>
      The user asked to put the green block on the top layer and the red ball in the basket. Position 3 of layer 3 is free for the block. I don't see a basket in the list, but the user mentioned one, so I'll use it.
      </think>
      Answer:
      1. Pick up the green block.
      2. Place the green block on position 3 of layer 3.
      3. Pick up the red ball.
      4. Place the red ball in the basket.
    goals: ["On(object_1, position_33)"]

  - id: cargo_ac_28_reasoning
    steps: |
      Reasoning: The user says "put the ball on the shelf". There are three balls: the blue ball on the table, the green ball on layer 2 and the red ball on layer 3. The green and red balls are already on the shelf, but the user may also want one of them moved to another layer. I should not guess.

      Final answer:
      QUESTION: Which ball do you mean, the blue, the green or the red one?
    goals: []
