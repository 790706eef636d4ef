# Sealed parser evaluation set H, cargo sorting scene (fixed arm).
# Written from the outside: only the scene map, the system prompt and the map docs were read.
scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_h_01_terse
    steps: |
      1. Pick up the green block.
      2. Place the green block on position 2 of layer 1.
    goals: ["On(object_1, position_12)"]

  - id: cargo_h_02_chatty
    steps: |
      Sure! Here's how the robot can do that:

      1. Pick up the blue ball (it's sitting on position 3 of the table).
      2. Place the blue ball on position 3 of layer 3 [this slot is free].
      3. Pick up the red cylinder.
      4. Place the red cylinder on position 3. (Now that the ball is gone, position 3 is empty.)

      Let me know if you'd like anything else rearranged!
    goals: ["On(object_3, position_33)", "On(object_2, position_3)"]

  - id: cargo_h_03_markdown
    steps: |
      ### Plan

      **1.** Pick up the **yellow cylinder**.
      **2.** Place it on **position 4 of layer 1**.
      **3.** Pick up the **green ball**.
      **4.** Place it on **position 5 of layer 1**.
    goals: ["On(object_8, position_14)", "On(object_7, position_15)"]

  - id: cargo_h_04_drifting
    steps: |
      1. Grab the green block (object 1) and set it down on position 2 of layer 2.
      2. Then the red cylinder (object 2) -> pick it up, put it on position 3 of layer 2.
      3. Finally grab the blue ball (object 3); drop it off at position 1 of layer 3.
    goals: ["On(object_1, position_22)", "On(object_2, position_23)", "On(object_3, position_31)"]

  - id: cargo_h_05_reasoning
    steps: |
      <think>
      The user wants the red ball next to the red block. The red ball is object 9, on position 2
      of layer 3. The red block is object 5, on position 3 of layer 1. The slots beside it are
      position 2 and position 4 of layer 1. Position 1 of layer 1 holds the yellow block, but
      positions 2 and 4 of layer 1 are both free. I'll use position 4 of layer 1.
      </think>

      1. Pick up the red ball.
      2. Place the red ball on position 4 of layer 1.
    goals: ["On(object_9, position_14)"]

  - id: cargo_h_06_terse_error
    steps: |
      1. Pick up the blue ball.
      2. Place the blue ball on position 1 of layer 3.
      3. Pick up the green ball.
      4. Place the green ball on position 3 of layer 3.
      5. Pick up the yellow ball.
      6. Place the yellow ball on position 4 of layer 3.
    goals: ["On(object_3, position_31)", "On(object_7, position_33)"]
    errors: true

  - id: cargo_h_07_chatty_error
    steps: |
      Sure thing, happy to help tidy the shelf!

      1. Pick up the blue cylinder (from position 1 of layer 2).
      2. Place the blue cylinder on position 3 of layer 2.
      3. Pick up the block [the one on layer 1].
      4. Place it on position 1 of layer 2 (the slot the cylinder just left).

      That should do it. Just ask if you need more changes!
    goals: ["On(object_6, position_23)"]
    errors: true

  - id: cargo_h_08_markdown
    steps: |
      | Step | Action |
      |------|--------|
      | 1 | Pick up the green block |
      | 2 | Place the green block on position 2 of layer 1 |
      | 3 | Pick up the blue block |
      | 4 | Place the blue block on position 1 |
    goals: ["On(object_1, position_12)", "On(object_10, position_1)"]

  - id: cargo_h_09_drifting_error
    steps: |
      1. Grab the blue block (object 10) from position 5 of layer 3 and put it on position 4 of layer 3.
      2. Pick up the red ball; drop it off at position 3 of layer 3.
      3. Stack the yellow block (object 4) on the blue block.
    goals: ["On(object_10, position_34)", "On(object_9, position_33)"]
    errors: true

  - id: cargo_h_10_reasoning
    steps: |
      Reasoning: Layer 1 holds two objects: the yellow block on position 1 of layer 1 and the
      red block on position 3 of layer 1. On layer 2 the blue cylinder is on position 1, the
      green ball on position 4 and the yellow cylinder on position 5, so positions 2 and 3 of
      layer 2 are free. The arm carries one object at a time.

      Plan:
      1. Pick up the yellow block.
      2. Place the yellow block on position 2 of layer 2.
      3. Pick up the red block.
      4. Place the red block on position 3 of layer 2.
    goals: ["On(object_4, position_22)", "On(object_5, position_23)"]

  - id: cargo_h_11_terse
    steps: |
      1. Pick up object 7.
      2. Place object 7 on position 31.
    goals: ["On(object_7, position_31)"]

  - id: cargo_h_12_chatty
    steps: |
      Happy to help! The table is full right now, so the robot first has to make room.

      1. Pick up the red cylinder. (It's on position 2.)
      2. Place the red cylinder on position 4 of layer 1. [This frees position 2.]
      3. Pick up the red ball.
      4. Place the red ball on position 2.

      All done, the red ball is now on the table. Let me know if you want the cylinder somewhere else!
    goals: ["On(object_2, position_14)", "On(object_9, position_2)"]

  - id: cargo_h_13_markdown_error
    steps: |
      ```json
      [
        "Pick up the yellow cylinder",
        "Place the yellow cylinder on position 3 of layer 3",
        "Pick up the green ball",
        "Place the green ball in the bin"
      ]
      ```
    goals: ["On(object_8, position_33)"]  # no Holding: a pick whose place fails asks for nothing (data/eval/README.md)
    errors: true

  - id: cargo_h_14_drifting
    steps: |
      1. Pick up the blue ball (object 3).
      2. Place it on position 1 of layer 2.
      Wait - position 1 of layer 2 already has the blue cylinder on it. Correction: step 2 should be: place the blue ball on position 2 of layer 2.
    goals: ["On(object_3, position_22)"]

  - id: cargo_h_15_reasoning
    steps: |
      <think>
      Cylinders in the map: the red cylinder (object_2) on position 2 of the table, the blue
      cylinder (object_6) on position 1 of layer 2 and the yellow cylinder (object_8) on
      position 5 of layer 2. Layer 3: position 2 has the red ball, position 5 the blue block.
      Free there: positions 1, 3 and 4. They are not all adjacent, but "line up on layer 3"
      only needs all three on that layer. I could move the red ball to make a contiguous row,
      but that is extra work nobody asked for.
      </think>

      Answer:
      1. Pick up the red cylinder.
      2. Place the red cylinder on position 1 of layer 3.
      3. Pick up the blue cylinder.
      4. Place the blue cylinder on position 3 of layer 3.
      5. Pick up the yellow cylinder.
      6. Place the yellow cylinder on position 4 of layer 3.
    goals: ["On(object_2, position_31)", "On(object_6, position_33)", "On(object_8, position_34)"]

  - id: cargo_h_16_terse
    steps: |
      1. Pick up the blue ball.
      2. Place the blue ball on position 5 of layer 1.
      3. Go to the shelf.
      4. Pick up the red block.
      5. Go to the table.
      6. Place the red block on position 3.
    goals: ["On(object_3, position_15)", "On(object_5, position_3)"]

  - id: cargo_h_17_chatty
    steps: |
      Sure! I'll put both green objects side by side on the top layer.

      1. Pick up the green block (it's on position 1).
      2. Place the green block on position 3 of layer 3.
      3. Pick up the green ball (from position 4 of layer 2).
      4. Place the green ball on position 4 of layer 3, right next to the green block.

      Both green items will then sit together on layer 3. Have a great day!
    goals: ["On(object_1, position_33)", "On(object_7, position_34)"]

  - id: cargo_h_18_markdown
    steps: |
      **Steps:**

      ```
      1. Pick up the yellow block
      2. Place the yellow block on position 1 of layer 3
      3. Pick up the blue block
      4. Place the blue block on position 4 of layer 1
      ```
    goals: ["On(object_4, position_31)", "On(object_10, position_14)"]

  - id: cargo_h_19_drifting_error
    steps: |
      1. Fetch the red ball (object 9) and put it on position 2 of layer 1.
      2. Grab the blue cylinder (object 6), then drop it off at position 6 of layer 1.
    goals: ["On(object_9, position_12)"]  # no Holding: a pick whose place fails asks for nothing (data/eval/README.md)
    errors: true

  - id: cargo_h_20_reasoning_error
    steps: |
      Analysis: The red cylinder (object 2) stands on position 2 of the table. Layer 2 has free
      slots at position 2 and position 3. The user also wants it upside down, so after picking
      it up the gripper turns it over before setting it down.

      Final plan:
      1. Pick up the red cylinder.
      2. Flip the red cylinder upside down.
      3. Place the red cylinder on position 2 of layer 2.
    goals: ["On(object_2, position_22)"]
    errors: true

  - id: cargo_h_21_terse_error
    steps: |
      1. Pick up the yellow cylinder.
      2. Place the yellow cylinder on position 2 of layer 2.
      3. Pick up the green ball.
      4. Place the green ball on position 4.
    goals: ["On(object_8, position_22)"]  # no Holding: a pick whose place fails asks for nothing (data/eval/README.md)
    errors: true

  - id: cargo_h_22_chatty_error
    steps: |
      Sure! Here's the plan:

      1. Pick up the green block (to clear position 1).
      2. Place the green block on position 5 of layer 1.
      3. Wipe position 1 with the gripper. (Just a quick clean.)
      4. Pick up the blue ball.
      5. Place the blue ball on position 1.

      Let me know if there's anything else!
    goals: ["On(object_1, position_15)", "On(object_3, position_1)"]
    errors: true

  - id: cargo_h_23_markdown
    steps: |
      ## Task: swap the red objects between layers

      - **Step 1:** Pick up the red block.
      - **Step 2:** Place the red block on position 4 of layer 3.
      - **Step 3:** Pick up the red ball.
      - **Step 4:** Place the red ball on position 3 of layer 1.
    goals: ["On(object_5, position_34)", "On(object_9, position_13)"]

  - id: cargo_h_24_drifting
    steps: |
      1. Move the yellow block from position 1 of layer 1 to position 2 of layer 2.
      2. Move the yellow cyl from position 5 of layer 2 to position 4 of layer 2.
      Hmm, position 4 of layer 2 is taken by the green ball. Let me redo this:
      1. Move the yellow block (object 4) from layer 1 to position 2 of layer 2.
      2. Transfer the yellow cylinder (object 8) to position 3 of layer 2.
    goals: ["On(object_4, position_22)", "On(object_8, position_23)"]

  - id: cargo_h_25_reasoning
    steps: |
      <think>
      Position 2 of layer 3 (position 32) is occupied by the red ball, so the red ball has to
      move first. Position 1 of layer 3 is free. Then the blue ball, which is on position 3 of
      the table, can go to position 32.
      </think>
      1. Pick up the red ball.
      2. Place the red ball on position 1 of layer 3.
      3. Pick up the blue ball.
      4. Place the blue ball on position 32.
    goals: ["On(object_9, position_31)", "On(object_3, position_32)"]

  - id: cargo_h_26_terse
    steps: |
      1. Pick up the blue cylinder.
      2. Go to the table.
    goals: ["Holding(object_6)"]

  - id: cargo_h_27_chatty
    steps: |
      Sure! The gap between those two on layer 1 is free, so this is a quick one:

      1. Pick up the green ball.
      2. Place it in the empty slot between the yellow block and the red block.

      Enjoy your neatly arranged shelf!
    goals: ["On(object_7, position_12)"]

  - id: cargo_h_28_markdown_error
    steps: |
      ```json
      {"steps": ["1. Pick up the yellow block", "2. Place the yellow block on position 3 of layer 3", "3. Pick up the cylinder", "4. Place the cylinder on position 4 of layer 3"]}
      ```
    goals: ["On(object_4, position_33)"]
    errors: true
