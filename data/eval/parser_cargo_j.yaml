scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_j_01_terse
    steps: |
      1. Pick up the red ball.
      2. Place the red ball on position 2 of layer 1.
    goals: ["On(object_9, position_12)"]

  - id: cargo_j_02_chatty
    steps: |
      Sure! Here's the plan to move the blue block down to layer 2:

      1. Move to the shelf. (The arm just reaches over, no driving needed.)
      2. Pick up the blue block. [It's currently on position 5 of layer 3.]
      3. Place the blue block on position 3 of layer 2.

      Let me know if you'd like anything else moved!
    goals: ["On(object_10, position_23)"]

  - id: cargo_j_03_markdown
    steps: |
      ## Plan: move the red items to layer 3

      1. **Pick up** the red block.
      2. **Place** the red block on **position 1 of layer 3**.
      3. **Pick up** the red cylinder.
      4. **Place** the red cylinder on **position 3 of layer 3**.
    goals: ["On(object_5, position_31)", "On(object_2, position_33)"]

  - id: cargo_j_04_drifting
    steps: |
      1. Pick up object_5 (red block) -> place on position_22
      2. Pick up object_1 (green block) -> place on position_23
    goals: ["On(object_5, position_22)", "On(object_1, position_23)"]

  - id: cargo_j_05_reasoning
    steps: |
      <think>
      The user wants the red ball on the table. The table has three positions and all of them are taken: position 1 has the green block, position 2 the red cylinder, position 3 the blue ball. So I have to free one first. I'll move the blue ball up to position 3 of layer 3, which is empty, and then put the red ball on position 3.
      </think>

      1. Pick up the blue ball.
      2. Place the blue ball on position 3 of layer 3.
      3. Pick up the red ball.
      4. Place the red ball on position 3.
    goals: ["On(object_3, position_33)", "On(object_9, position_3)"]

  - id: cargo_j_06_terse_error
    errors: true
    steps: |
      1. Pick up the green cylinder.
      2. Place the green cylinder on position 4 of layer 1.
      3. Pick up the yellow block.
      4. Place the yellow block on position 5 of layer 1.
    goals: ["On(object_4, position_15)"]

  - id: cargo_j_07_chatty_error
    errors: true
    steps: |
      Great idea to tidy up the cylinders! Here are the steps:

      1. Pick up the yellow cylinder.
      2. Place the yellow cylinder on position 4 of layer 3.
      3. Stack the blue cylinder on top of the yellow cylinder. (They have the same diameter, so it should balance.)
      4. Pick up the red block.
      5. Place the red block on position 4 of layer 1.

      Hope this helps! Tell me if the stacking doesn't work out.
    goals: ["On(object_8, position_34)", "On(object_5, position_14)"]

  - id: cargo_j_08_drifting
    steps: |
      Ok here is plan:
      1. Take the green block and the yellow block, put them both on layer 2.
      2. Move the yellow cylinder from position 5 of layer 2 to the top layer.
      3. Then grab the blue ball and drop it on the bottom layer
    goals: ["On(object_1, layer_2)", "On(object_4, layer_2)", "On(object_8, layer_3)", "On(object_3, layer_1)"]

  - id: cargo_j_09_markdown
    steps: |
      | Step | Action | Object | Destination |
      |------|---------|---------------|-----------------------|
      | 1 | Pick up | green ball | — |
      | 2 | Place | green ball | position 4 of layer 3 |
      | 3 | Pick up | blue cylinder | — |
      | 4 | Place | blue cylinder | position 5 of layer 1 |
    goals: ["On(object_7, position_34)", "On(object_6, position_15)"]

  - id: cargo_j_10_terse
    steps: |
      1. Pick up object 8.
      2. Place object 8 on position 22.
      3. Pick up object 2.
      4. Place object 2 on position 23.
    goals: ["On(object_8, position_22)", "On(object_2, position_23)"]

  - id: cargo_j_11_reasoning
    steps: |
      Analysis: All cylinders should end up on layer 1. The red cylinder is on the table (position 2), the blue cylinder is on position 1 of layer 2 and the yellow cylinder is on position 5 of layer 2. On layer 1, positions 2, 4 and 5 are free (the yellow block is on position 1 and the red block on position 3).

      Answer:
      1. Pick up the red cylinder.
      2. Place the red cylinder on position 2 of layer 1.
      3. Pick up the blue cylinder.
      4. Place the blue cylinder on position 4 of layer 1.
      5. Pick up the yellow cylinder.
      6. Place the yellow cylinder on position 5 of layer 1.
    goals: ["On(object_2, position_12)", "On(object_6, position_14)", "On(object_8, position_15)"]

  - id: cargo_j_12_drifting_error
    errors: true
    steps: |
      1. Stack the blue block on top of the red block.
      2. fetch the yellow block; deposit it on position 4 of layer 1
      3. yellow cylinder -> position 2 of layer 1
    goals: ["On(object_4, position_14)", "On(object_8, position_12)"]

  - id: cargo_j_13_chatty
    steps: |
      Happy to help! To swap the green block and the yellow block we need a free spot to park one of them first:

      1. Pick up the green block. (from position 1 on the table)
      2. Place the green block on position 2 of layer 1. (temporary spot)
      3. Pick up the yellow block.
      4. Place the yellow block on position 1.
      5. Pick up the green block.
      6. Place the green block on position 1 of layer 1.

      That's it — the two blocks have traded places. 😊
    goals: ["On(object_4, position_1)", "On(object_1, position_11)"]

  - id: cargo_j_14_markdown_error
    errors: true
    steps: |
      ### Steps

      - **Step 1:** Pick up the blue ball
        - it is currently on position 3 (table)
      - **Step 2:** Scan the blue ball's barcode
      - **Step 3:** Place the blue ball on position 3 of layer 3
      - **Step 4:** Pick up the yellow cylinder
        - from position 5 of layer 2
      - **Step 5:** Place the yellow cylinder on position 4 of layer 1
    goals: ["On(object_3, position_33)", "On(object_8, position_14)"]

  - id: cargo_j_15_terse
    steps: |
      QUESTION: Which ball should I put away: the blue ball, the green ball or the red ball?
    goals: []

  - id: cargo_j_16_reasoning_error
    errors: true
    steps: |
      Reasoning: The yellow block on position 1 of layer 1 sits right at the edge, so it should be nudged back before the blue block goes next to it. Position 2 of layer 1 is free.

      Final answer:
      1. Push the yellow block to the back of layer 1.
      2. Pick up the blue block.
      3. Place the blue block on position 2 of layer 1.
    goals: ["On(object_10, position_12)"]

  - id: cargo_j_17_drifting
    steps: |
      1. Grab the green ball (object 7).
      2. Set the ball down on position 1 of layer 3 — wait, no, position 3 of layer 3 is better.
      3. Take the red cylinder and put it on position 4 of layer 3.
    goals: ["On(object_7, position_33)", "On(object_2, position_34)"]

  - id: cargo_j_18_chatty_error
    errors: true
    steps: |
      Sure thing! Here's how I'd clear the table:

      1. Pick up the green block.
      2. Place the green block on position 2 of layer 1.
      3. Put the red cylinder into the reject bin. (I'm assuming the bin sits next to the table.)
      4. Pick up the blue ball.
      5. Place the blue ball on position 3 of layer 3.

      All three items are now off the table!
    goals: ["On(object_1, position_12)", "On(object_3, position_33)"]

  - id: cargo_j_19_terse_error
    errors: true
    steps: |
      1. Pick up the block.
      2. Place it on position 4 of layer 3.
      3. Pick up the red cylinder.
      4. Place the red cylinder on position 2 of layer 2.
    goals: ["On(object_2, position_22)"]

  - id: cargo_j_20_markdown
    steps: |
      ```json
      ["Pick up object 10", "Place object 10 on position 14", "Pick up object 9", "Place object 9 on position 12"]
      ```
    goals: ["On(object_10, position_14)", "On(object_9, position_12)"]

  - id: cargo_j_21_drifting_error
    errors: true
    steps: |
      1. Pick up the red ball.
      2. Place it on position 1 of layer 1.
      Hmm, position 1 of layer 1 is taken. Let me start over:
      1. Take the ball.
      2. Put it on position 5 of layer 1.
      3. Then carry the blue cylinder over to position 4 of layer 1.
    goals: ["On(object_6, position_14)"]

  - id: cargo_j_22_reasoning_error
    errors: true
    steps: |
      <think>
      The user asks for the purple block and the red ball on layer 1. I don't remember exactly where the purple block is, probably on layer 2. The red ball is on position 2 of layer 3. Layer 1 has free slots at positions 2, 4 and 5.
      </think>

      1. Pick up the purple block.
      2. Place it on position 4 of layer 1.
      3. Pick up the red ball.
      4. Place the red ball on position 5 of layer 1.
    goals: ["On(object_9, position_15)"]

  - id: cargo_j_23_chatty
    steps: |
      Of course! I'll get the red cylinder ready for you:

      1. Pick up the red cylinder. (It's on position 2 of the table.)

      That's all — the arm will keep holding it until you take it from the gripper.
    goals: ["Holding(object_2)"]

  - id: cargo_j_24_markdown_error
    errors: true
    steps: |
      Here are the steps:

      ```
      1. Pick up the cylinder.
      2. Place the cylinder on position 4 of layer 3.
      3. Pick up the green block.
      4. Place the green block on position 5 of layer 1.
      ```
    goals: ["On(object_1, position_15)"]

  - id: cargo_j_25_terse
    steps: |
      1. Pick up the yellow block.
      2. Place the yellow block on position 3 of layer 3.
      3. Pick up the green ball.
      4. Place the green ball on position 1 of layer 3.
      5. Pick up object 6.
      6. Place object 6 on position 2 of layer 2.
    goals: ["On(object_4, position_33)", "On(object_7, position_31)", "On(object_6, position_22)"]

  - id: cargo_j_26_drifting_error
    errors: true
    steps: |
      1. bring object 11 to position 23
      2. object_9 -> position_31
    goals: ["On(object_9, position_31)"]

  - id: cargo_j_27_chatty
    steps: |
      Here you go!

      1. Pick up the yellow block.
      2. Place the yellow block on position 1 of layer 2.

      Oops — position 1 of layer 2 already has the blue cylinder on it. Correction: step 2 should be "Place the yellow block on position 2 of layer 2."

      Hope that works for you!
    goals: ["On(object_4, position_22)"]

  - id: cargo_j_28_reasoning
    steps: |
      Plan: The arm has to reach the shelf, take the green ball from position 4 of layer 2 and hold it out for the user.

      1. Move to the shelf.
      2. Pick up the green ball.
    goals: ["Holding(object_7)"]
