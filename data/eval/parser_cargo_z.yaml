scene: scenes/cargo_sorting.xml
lists:
  # ---------------- terse ----------------
  - id: cargo_z_01_terse
    steps: |
      1. Pick up the red block.
      2. Place it on position 2 of layer 2.
    goals: ["On(object_5, position_22)"]
  - id: cargo_z_02_terse
    steps: |
      1. Pick up object 4.
      2. Place object 4 on position 23.
      3. Pick up object 9.
      4. Place object 9 on position 15.
    goals: ["On(object_4, position_23)", "On(object_9, position_15)"]
  - id: cargo_z_03_terse_error
    errors: true
    steps: |
      1. Pick up the green ball.
      2. Place it on position 3 of layer 3.
      3. Pick up the purple block.
      4. Place it on position 4 of layer 3.
    goals: ["On(object_7, position_33)"]
  - id: cargo_z_04_terse
    steps: |
      1. Pick up the blue cylinder.
      2. Place the blue cylinder on position 4 of layer 1.
      3. Pick up the green block.
      4. Place the green block on position 1 of layer 3.
      5. Pick up the yellow cylinder.
    goals: ["On(object_6, position_14)", "On(object_1, position_31)", "Holding(object_8)"]
  - id: cargo_z_05_terse_error
    errors: true
    steps: |
      1. Pick up the blue ball.
      2. Place it on position 6 of layer 2.
      3. Pick up the yellow block.
      4. Place it on position 2 of layer 2.
    goals: ["On(object_4, position_22)"]
  - id: cargo_z_06_terse
    steps: |
      1. Pick up object 1.
      2. Place it on position 12.
      3. Pick up object 2.
      4. Place it on position 1.
      5. Pick up object 3.
      6. Place it on position 2.
    goals: ["On(object_1, position_12)", "On(object_2, position_1)", "On(object_3, position_2)"]

  # ---------------- chatty ----------------
  - id: cargo_z_07_chatty
    steps: |
      Sure! Here are the steps for the robot to gather the red cargo on layer 3:

      1. Pick up the red block. (It is on position 3 of layer 1.)
      2. Place it on position 1 of layer 3.
      3. Pick up the red cylinder. (This one is on the table.)
      4. Place it on position 3 of layer 3.

      This puts all the red cargo on the top layer, next to the red ball. Let me know if you need anything else!
    goals: ["On(object_5, position_31)", "On(object_2, position_33)"]
  - id: cargo_z_08_chatty
    steps: |
      Here's the plan:

      1. Pick up the yellow block.
      2. Place it on position 2 of layer 1.
      3. Pick up the green ball.
      4. Place it on position 5 of layer 1.

      Correction: step 4 should be "Place it on position 4 of layer 1", so that the two objects stand next to each other.
    goals: ["On(object_4, position_12)", "On(object_7, position_14)"]
  - id: cargo_z_09_chatty_error
    errors: true
    steps: |
      Happy to help! Here is what the robot should do:

      1. Pick up the block. (It's the cargo you asked about.)
      2. Place it on position 3 of layer 2.
      3. Pick up the blue ball.
      4. Place it on position 4 of layer 3.

      Hope this helps!
    goals: ["On(object_3, position_34)"]
  - id: cargo_z_10_chatty_error
    errors: true
    steps: |
      Sure thing. The steps are:

      1. Pick up the green block. (from position 1)
      2. Place it on position 5 of layer 1.
      3. Push the yellow cylinder to position 3 of layer 2. (A push is quicker than a pick here.)
      4. Pick up the blue block.
      5. Place it on position 1. (The green block has left it free.)

      That's all - the shelf should look tidy now.
    goals: ["On(object_1, position_15)", "On(object_10, position_1)"]
  - id: cargo_z_11_chatty
    steps: |
      I'd be glad to help, but the request is a little unclear: there are four blocks on the table and the shelf, and you didn't say which one should go to layer 2.

      QUESTION: Which block should I move to layer 2: the green, the yellow, the red or the blue one?
    goals: []
  - id: cargo_z_12_chatty
    steps: |
      Alright! Let's gather the cylinders on layer 2:

      1. Pick up the red cylinder. (position 2 of the table)
      2. Place it on position 2 of layer 2. (right next to the blue cylinder)
      3. Pick up the yellow cylinder.
      4. Place it on position 3 of layer 2.

      Now all three cylinders are together on one layer. Have a great day!
    goals: ["On(object_2, position_22)", "On(object_8, position_23)"]

  # ---------------- markdown ----------------
  - id: cargo_z_13_markdown
    steps: |
      ### Steps

      1. **Pick up** the blue block.
      2. **Place** it on *position 3 of layer 3*.
      3. **Pick up** the red ball.
      4. **Place** it on *position 4 of layer 3*.
    goals: ["On(object_10, position_33)", "On(object_9, position_34)"]
  - id: cargo_z_14_markdown
    steps: |
      ## Plan

      | Step | Action | Object | Target |
      |------|--------|--------|--------|
      | 1 | Pick up | green ball | - |
      | 2 | Place | green ball | position 2 of layer 1 |
      | 3 | Pick up | yellow cylinder | - |
      | 4 | Place | yellow cylinder | position 4 of layer 2 |
    goals: ["On(object_7, position_12)", "On(object_8, position_24)"]
  - id: cargo_z_15_markdown_error
    errors: true
    steps: |
      **Steps as JSON:**

      ```json
      [
        "1. Pick up the red cylinder.",
        "2. Place it on layer 4.",
        "3. Pick up the blue ball.",
        "4. Place it on position 1 of layer 3."
      ]
      ```
    goals: ["On(object_3, position_31)"]
  - id: cargo_z_16_markdown_error
    errors: true
    steps: |
      # Sorting plan

      1. **Pick up** the yellow block
         - it stands on position 1 of layer 1
      2. **Place** it on position 3 of layer 2
         - this position is free
      3. **Pick up** the green cylinder
         - it should be on the table
      4. **Place** it on position 5 of layer 1
    goals: ["On(object_4, position_23)"]
  - id: cargo_z_17_markdown
    steps: |
      # Robot plan

      ```
      1. Pick up object 6.
      2. Place it on position 3 of layer 2.
      3. Pick up object 8.
      4. Place it on position 2 of layer 2.
      ```
    goals: ["On(object_6, position_23)", "On(object_8, position_22)"]

  # ---------------- drifting ----------------
  - id: cargo_z_18_drifting
    steps: |
      1. pick up object_5
      2. place object_5 on position_22
      3. pick [object_9]
      4. place on [position_12]
    goals: ["On(object_5, position_22)", "On(object_9, position_12)"]
  - id: cargo_z_19_drifting
    steps: |
      1) grab the green block and drop it on position 4 of layer 1
      2) take the blue cylinder, set it down on position 2 of layer 1
      3) fetch the red ball
    goals: ["On(object_1, position_14)", "On(object_6, position_12)", "Holding(object_9)"]
  - id: cargo_z_20_drifting_error
    errors: true
    steps: |
      1. pikc up the yelow cylinder
      2. put it on postion 3 of layer 2
      3. pick up the orange block
      4. put it on position 4 of layer 3
    goals: ["On(object_8, position_23)"]
  - id: cargo_z_21_drifting_error
    errors: true
    steps: |
      1. Move the blue ball from position 3 to position 5 of layer 1.
      2. Rotate the red cylinder so it faces the shelf.
      3. Carry the yellow block up to the top layer.
    goals: ["On(object_3, position_15)", "On(object_4, layer_3)"]
  - id: cargo_z_22_drifting
    steps: |
      1. Pick up the red block
      2. Place it on positio

      Sorry, let me start over.

      1. Pick up the red block.
      2. Place it on position 5 of layer 1, no wait, position 4 of layer 1.
      3. Then the green ball: put it on position 5 of layer 1.
    goals: ["On(object_5, position_14)", "On(object_7, position_15)"]
  - id: cargo_z_23_drifting_error
    errors: true
    steps: |
      Step 1: grab the cylinder from layer 2 and put it on position 1 of layer 3
      Step 2: take the green block to position 2 of layer 1
      Step 3: blue block -> position 4 of layer 3
    goals: ["On(object_1, position_12)", "On(object_10, position_34)"]

  # ---------------- reasoning ----------------
  - id: cargo_z_24_reasoning
    steps: |
      <think>
      The user wants all the balls on layer 1. The blue ball is on position 3 of the table, the green ball on position 4 of layer 2, the red ball on position 2 of layer 3. On layer 1, positions 2, 4 and 5 are free; position 1 holds the yellow block and position 3 the red block.
      </think>
      1. Pick up the blue ball.
      2. Place it on position 2 of layer 1.
      3. Pick up the green ball.
      4. Place it on position 4 of layer 1.
      5. Pick up the red ball.
      6. Place it on position 5 of layer 1.
    goals: ["On(object_3, position_12)", "On(object_7, position_14)", "On(object_9, position_15)"]
  - id: cargo_z_25_reasoning
    steps: |
      Analysis: The user wants the yellow block on the table. All three table positions are taken (green block, red cylinder, blue ball), so one of them has to be moved first.
      Plan: move the green block from position 1 to layer 3, then put the yellow block on position 1.

      Final answer:
      1. Pick up the green block.
      2. Place it on position 1 of layer 3.
      3. Pick up the yellow block.
      4. Place it on position 1.
    goals: ["On(object_1, position_31)", "On(object_4, position_1)"]
  - id: cargo_z_26_reasoning_error
    errors: true
    steps: |
      Reasoning: The user asked for the red cylinder and the white ball to be put on layer 2. Position 3 of layer 2 and position 2 of layer 2 are free, so each object gets one of them.

      Answer:
      1. Pick up the red cylinder.
      2. Place it on position 3 of layer 2.
      3. Pick up the white ball.
      4. Place it on position 2 of layer 2.
    goals: ["On(object_2, position_23)"]
  - id: cargo_z_27_reasoning_error
    errors: true
    steps: |
      <think>
      The blue cylinder should go to the third column of the shelf, and the green block to layer 2. Position 2 of layer 2 is free.
      </think>
      Answer:
      1. Pick up the blue cylinder.
      2. Place it on position 3 of the shelf.
      3. Pick up the green block.
      4. Place it on position 2 of layer 2.
    goals: ["On(object_1, position_22)"]
  - id: cargo_z_28_reasoning
    steps: |
      <think>
      The user said "put the ball back where it belongs". There are three balls: the blue one on the table, the green one on layer 2 and the red one on layer 3. I cannot tell which ball is meant, and the map does not say where any ball belongs. The first thing to know is which ball.
      </think>
      Final answer:
      QUESTION: Which ball should I move: the blue, the green or the red one?
    goals: []
