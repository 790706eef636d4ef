scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_g_01_terse
    steps: |
      1. Pick up the green block.
      2. Place it on position 2 of layer 1.
    goals: ["On(object_1, position_12)"]

  - id: cargo_g_02_chatty
    steps: |
      Sure! Here's how the robot can gather the two balls on the top layer:

      1. Pick up the blue ball. (It is sitting on position 3 of the table.)
      2. Place the blue ball on position 1 of layer 3.
      3. Pick up the green ball from position 4 of layer 2.
      4. Place it on position 3 of layer 3.

      That's it - both balls will be on the top layer next to the red ball.
    goals: ["On(object_3, position_31)", "On(object_7, position_33)"]

  - id: cargo_g_03_markdown
    steps: |
      **Plan**

      | Step | Action |
      |------|--------|
      | 1 | Pick up the yellow cylinder |
      | 2 | Place it on position 4 of layer 1 |
      | 3 | Pick up the red cylinder |
      | 4 | Place it on position 5 of layer 1 |
    goals: ["On(object_8, position_14)", "On(object_2, position_15)"]

  - id: cargo_g_04_drifting
    steps: |
      <think>The user wants the blue cube moved down one layer. object_10 is the blue block on position 5 of layer 3. Free slots on layer 2: 22 and 23. I'll use 22.</think>
      1. Grab the blue cube (object_10) from position 5 of layer 3.
      2. Put it down on position 22.
    goals: ["On(object_10, position_22)"]

  - id: cargo_g_05_terse_error
    steps: |
      1. Pick up the red block.
      2. Place it on position 3 of layer 3.
      3. Stack the blue block on the red block.
    goals: ["On(object_5, position_33)"]
    errors: true

  - id: cargo_g_06_chatty
    steps: |
      Okay, here is the plan for moving the red ball down to the middle layer.

      1. Go to the shelf.
      2. Pick up the red ball from position 2 of layer 3, please.
      3. Place it on position 3 of layer 2. (This slot is currently free.)

      The red ball will then be in the middle of layer 2.
    goals: ["On(object_9, position_23)"]

  - id: cargo_g_07_markdown
    steps: |
      ### Steps

      ```json
      ["Pick up the blue cylinder", "Place the blue cylinder on position 2 of layer 2", "Pick up the yellow block", "Place the yellow block on position 1 of layer 2"]
      ```
    goals: ["On(object_6, position_22)", "On(object_4, position_21)"]

  - id: cargo_g_08_drifting
    steps: |
      1. Pick up the green ball and place it on position 21.

      Wait - position 21 is taken by the blue cylinder. Instead:

      1. Pick up the green ball.
      2. Place it on position 22.
    goals: ["On(object_7, position_22)"]

  - id: cargo_g_09_terse_error
    steps: |
      1. Pick up the yellow cylinder.
      2. Place it on position 1 of layer 3.
      3. Pick up the ball.
    goals: ["On(object_8, position_31)"]
    errors: true

  - id: cargo_g_10_chatty_error
    steps: |
      Here's what I'd do:

      1. Pick up the red block from position 3 of layer 1.
      2. Place it on layer 2.
      3. Pick up the purple block. (I'm assuming it's somewhere on the shelf.)
      4. Place it on position 4 of layer 3.

      Let me know if you need anything else!
    goals: ["On(object_5, layer_2)"]
    errors: true

  - id: cargo_g_11_markdown
    steps: |
      ## Plan

      - **Pick up** the red cylinder on position 2.
      - **Place** it on the fourth position of layer 3.
      - **Pick up** the blue ball.
      - **Place** it on position 2.
    goals: ["On(object_2, position_34)", "On(object_3, position_2)"]

  - id: cargo_g_12_drifting
    steps: |
      Plan: clear the table onto layer 1, which has three free slots (12, 14, 15).
      1. Move the green block from position 1 to position 12.
      2. Take the blue ball (object_3) and drop it off at position 14; then grab the red cylinder and set it down on position 15.
    goals: ["On(object_1, position_12)", "On(object_3, position_14)", "On(object_2, position_15)"]

  - id: cargo_g_13_terse
    steps: |
      1. Pick up the yellow block, please.
      2. Place it on the top layer for me.
    goals: ["On(object_4, layer_3)"]

  - id: cargo_g_14_chatty_error
    steps: |
      Sure thing! Here is how to do it:

      1. Pick up the green ball.
      2. Shake the green ball gently. (This isn't strictly needed, but you asked for it.)
      3. Place it on position 3 of layer 2.

      Done!
    goals: ["On(object_7, position_23)"]
    errors: true

  - id: cargo_g_15_markdown_error
    steps: |
      ## Plan

      1. **Push** the red block to the back of layer 1.
      2. **Pick up** the blue block.
      3. **Place** it on position 4 of layer 3.
    goals: ["On(object_10, position_34)"]
    errors: true

  - id: cargo_g_16_drifting
    steps: |
      1. Fetch the yellow cylinder (object_8).
      2. Deposit the cylinder on position 2 of layer 1.
      3. Get the green block from the table.
      4. Set the block down on position 3 of layer 2.
    goals: ["On(object_8, position_12)", "On(object_1, position_23)"]

  - id: cargo_g_17_terse
    steps: |
      1. Approach the table.
      2. Pick up the red cylinder.
      3. Place it on the second position of layer 2.
    goals: ["On(object_2, position_22)"]

  - id: cargo_g_18_chatty
    steps: |
      Happy to help! The two yellow items are the yellow block on layer 1 and the yellow cylinder on layer 2. The robot can only carry one at a time, so:

      1. Pick up the yellow block.
      2. Place it on position 1 of layer 3.
      3. Pick up the yellow cylinder.
      4. Place it on position 3 of layer 3.

      Both will then sit together on the top layer. (Positions 1 and 3 of layer 3 are free.)
    goals: ["On(object_4, position_31)", "On(object_8, position_33)"]

  - id: cargo_g_19_markdown
    steps: |
      **Step 1:** Pick up object 9.
      **Step 2:** Place object 9 on position 4 of layer 1.
      **Step 3:** Pick up object 5.
      **Step 4:** Place object 5 on position 5 of layer 1.
    goals: ["On(object_9, position_14)", "On(object_5, position_15)"]

  - id: cargo_g_20_drifting_error
    steps: |
      Reasoning: the user wants the blue cylinder in the bin and the green block on the shelf.
      1. Relocate the blue cylinder (object_6) from position 21 to the bin.
      2. Grab the green block and put it on position 5 of layer 1.
    goals: ["On(object_1, position_15)"]
    errors: true

  - id: cargo_g_21_terse_error
    steps: |
      1. Pick up the blue block.
      2. Place it on position 3 of layer 2.
      3. Move the cylinder to position 5 of layer 3.
    goals: ["On(object_10, position_23)"]
    errors: true

  - id: cargo_g_22_chatty
    steps: |
      Here is a plan to put the green objects together on layer 1:

      1. Pick up the green ball. [it's on position 4 of layer 2]
      2. Place it on position 2 of layer 1. [free slot]
      3. Pick up the green block. [on position 1 of the table]
      4. Place it on position 4 of layer 1.

      Now both green objects are on layer 1.
    goals: ["On(object_7, position_12)", "On(object_1, position_14)"]

  - id: cargo_g_23_markdown_error
    steps: |
      ## Task plan

      | # | Step |
      |---|------|
      | 1 | Pick up the red ball |
      | 2 | Place the red ball on position 2 of layer 1 |
      | 3 | Wipe position 2 of layer 3 |
      | 4 | Pick up the blue ball |
      | 5 | Place the blue ball on position 2 of layer 3 |
    goals: ["On(object_9, position_12)", "On(object_3, position_32)"]
    errors: true

  - id: cargo_g_24_drifting
    steps: |
      Plan: the three objects on the table go to layer 1 of the shelf.
      1. Grab the green block, the red cylinder and the blue ball from the table.
      2. Put all of them on layer 1.
    goals: ["On(object_1, layer_1)", "On(object_2, layer_1)", "On(object_3, layer_1)"]

  - id: cargo_g_25_terse_error
    steps: |
      1. Pick up the screwdriver.
      2. Place it on position 3 of layer 2.
      3. Pick up the red block.
      4. Place it on position 2 of layer 2.
    goals: ["On(object_5, position_22)"]
    errors: true

  - id: cargo_g_26_chatty
    steps: |
      Alright, let's tidy up the top layer.

      1. Pick up the red ball from the second position of layer 3.
      2. Place it on the first position of layer 3. (Moving it one slot over.)
      3. Pick up the blue block from the last position of the top layer.
      4. Place it on the fourth position of the top layer.

      The top layer is now arranged.
    goals: ["On(object_9, position_31)", "On(object_10, position_34)"]

  - id: cargo_g_27_markdown
    steps: |
      **Plan:**

      ```
      1. Pick up the yellow block
      2. Place it on position 3 of layer 3
      3. Pick up the red block
      4. Place it on position 1 of layer 1
      ```
    goals: ["On(object_4, position_33)", "On(object_5, position_11)"]

  - id: cargo_g_28_drifting_error
    steps: |
      1. Get the green ball (object_7) and carry it to position 21.
      Actually, position 21 holds the blue cylinder. Correction: step 1 should be: carry the green ball to position 31.
      2. Then take the yellow cylinder and bring it to position 34.
      3. Finally grab the white block (object_11) and put it on position 5 of layer 1.
    goals: ["On(object_7, position_31)", "On(object_8, position_34)"]
    errors: true
