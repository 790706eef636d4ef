scene: scenes/cargo_sorting.xml
lists:
  # ---------------------------------------------------------------- terse
  - id: cargo_x_01_terse
    steps: |
      1. Pick up the red block.
      2. Place it on position 4 of layer 1.
      3. Pick up the blue ball.
      4. Place it on position 2 of layer 2.
    goals: ["On(object_5, position_14)", "On(object_3, position_22)"]

  - id: cargo_x_02_terse
    steps: |
      1. Pick up object 4.
      2. Place object 4 on position 33.
      3. Pick up object 9.
      4. Place object 9 on position 31.
      5. Pick up object 2.
      6. Place object 2 on position 23.
    goals: ["On(object_4, position_33)", "On(object_9, position_31)", "On(object_2, position_23)"]

  - id: cargo_x_03_terse_error
    errors: true
    steps: |
      1. Pick up the green ball.
      2. Place it on position 2 of layer 1.
      3. Pick up the white block.
      4. Place the white block on position 5 of layer 1.
      5. Pick up the yellow cylinder.
      6. Place it on position 4 of layer 3.
    goals: ["On(object_7, position_12)", "On(object_8, position_34)"]

  - id: cargo_x_04_terse
    steps: |
      1. Pick up the blue block.
      2. Place it on layer 1.
      3. Pick up the green block.
    goals: ["On(object_10, layer_1)", "Holding(object_1)"]

  - id: cargo_x_05_terse_error
    errors: true
    steps: |
      1. Pick up object 6.
      2. Place object 6 on position 2 of layer 4.
      3. Pick up object 1.
      4. Place object 1 on position 15.
    goals: ["On(object_1, position_15)"]

  - id: cargo_x_06_terse
    steps: |
      1. Pick up the yellow block.
      2. Place it on position 3 of layer 3.
      3. Pick up the red cylinder.
      4. Place it on position 1 of layer 1.
      5. Pick up the yellow block.
      6. Place it on position 2.
    goals: ["On(object_2, position_11)", "On(object_4, position_2)"]

  # ---------------------------------------------------------------- chatty
  - id: cargo_x_07_chatty
    steps: |
      Sure! Here's how the robot can gather the balls on the top layer:

      1. Pick up the blue ball. (It is currently on position 3 of the table.)
      2. Place the blue ball on position 3 of layer 3.
      3. Pick up the green ball. (from layer 2)
      4. Place the green ball on position 4 of layer 3.

      That's it: both balls will then sit on layer 3 next to the red ball. Let me know if you need anything else!
    goals: ["On(object_3, position_33)", "On(object_7, position_34)"]

  - id: cargo_x_08_chatty
    steps: |
      Here is the plan to move the cylinders up the shelf:

      1. Pick up the yellow cylinder.
      2. Place it on position 1 of layer 3. [layer 3 has the most free room]
      3. Pick up the blue cylinder.
      4. Place it on position 4 of layer 2.

      Correction: step 4 should be "Place it on position 3 of layer 2", because position 4 of layer 2 is taken by the green ball.
    goals: ["On(object_8, position_31)", "On(object_6, position_23)"]

  - id: cargo_x_09_chatty
    steps: |
      Happy to help! Before I write the steps I need to check one thing, because the map has three red objects (a cylinder, a block and a ball).

      QUESTION: Which red object should I move to layer 1: the red cylinder, the red block or the red ball?
    goals: []

  - id: cargo_x_10_chatty_error
    errors: true
    steps: |
      Okay! Here are the steps:

      1. Pick up the green block. [note: it is on position 1 of the table]
      2. Place it on position 5 of layer 1.
      3. Wipe position 1 clean. (Just to keep the table tidy.)
      4. Pick up the red ball.
      5. Place it on position 1.

      Hope this helps!
    goals: ["On(object_1, position_15)", "On(object_9, position_1)"]

  - id: cargo_x_11_chatty_error
    errors: true
    steps: |
      Great, let's tidy up! Steps:

      1. Pick up the red cylinder. (It's on position 2.)
      2. Place it on position 2 of layer 1.
      3. Pick up the ball from the shelf. (The robot can reach it easily.)
      4. Place the ball on position 4 of layer 1.

      Thanks, and have fun sorting!
    goals: ["On(object_2, position_12)"]

  - id: cargo_x_12_chatty
    steps: |
      Of course! Here you go:

      1. Pick up the green block.
      2. Place the green block on position 2 of layer 1 (next to the yellow block).
      3. Pick up the blue block from layer 3.
      4. Place the blue block on position 4 of layer 1 (next to the red block).

      Now all four blocks are together on layer 1. Note: I left the red block and the yellow block where they already are.
    goals: ["On(object_1, position_12)", "On(object_10, position_14)"]

  # ---------------------------------------------------------------- markdown
  - id: cargo_x_13_markdown
    steps: |
      ## Plan

      ### Steps
      1. **Pick up** the red ball.
         - It is on position 2 of layer 3.
      2. **Place** it on **position 5 of layer 1**.
      3. **Pick up** the blue cylinder.
         - It is on layer 2.
      4. **Place** it on **position 2 of layer 2**.
    goals: ["On(object_9, position_15)", "On(object_6, position_22)"]

  - id: cargo_x_14_markdown
    steps: |
      | Step | Action  | Object          | Target                 |
      |------|---------|-----------------|------------------------|
      | 1    | Pick up | yellow cylinder | -                      |
      | 2    | Place   | yellow cylinder | position 3 of layer 2  |
      | 3    | Pick up | green block     | -                      |
      | 4    | Place   | green block     | position 4 of layer 3  |
    goals: ["On(object_8, position_23)", "On(object_1, position_34)"]

  - id: cargo_x_15_markdown_error
    errors: true
    steps: |
      **Steps:**

      ```json
      [
        "1. Pick up the blue block.",
        "2. Place it on position 3 of layer 3.",
        "3. Pick up the yellow block.",
        "4. Place it on the conveyor belt."
      ]
      ```
    goals: ["On(object_10, position_33)"]

  - id: cargo_x_16_markdown
    steps: |
      Here are the steps:

      ```
      1. Pick up object 5.
      2. Place object 5 on position 31.
      3. Pick up object 3.
      4. Place object 3 on position 13.
      ```
    goals: ["On(object_5, position_31)", "On(object_3, position_13)"]

  - id: cargo_x_17_markdown_error
    errors: true
    steps: |
      # Sorting plan

      - **1.** Pick up the green ball.
      - **2.** Place it on position 4 of layer 1.
      - **3.** Rotate the red cylinder so that it stands upright.
      - **4.** Pick up the yellow block.
      - **5.** Place it on position 2 of layer 2.
    goals: ["On(object_7, position_14)", "On(object_4, position_22)"]

  # ---------------------------------------------------------------- drifting
  - id: cargo_x_18_drifting
    steps: |
      1. grab object_4 and put it on position_12
      2. take object_10, drop it on position_23
      done.
    goals: ["On(object_4, position_12)", "On(object_10, position_23)"]

  - id: cargo_x_19_drifting_error
    errors: true
    steps: |
      ok so:
      1. pick up the red one and move it to position 14
      2. grab the yelow cylnder [object_8], set it down on positon 33
      3. fetch the green ball → position 15
    goals: ["On(object_8, position_33)", "On(object_7, position_15)"]

  - id: cargo_x_20_drifting
    steps: |
      1. Pick up the blue ball from the table
      2. put it on layer 2, position 2 - no wait, position 3 of layer 2
      3. then the red block: move it from layer 1 to the spot where the blue ball was
    goals: ["On(object_3, position_23)", "On(object_5, position_3)"]

  - id: cargo_x_21_drifting_error
    errors: true
    steps: |
      1. pick up the white ball, place it on position 12
      2. carry the blue cylinder over to the top layer, position 4
      3. bring the red ball down to layer 1 (position 5)
    goals: ["On(object_6, position_34)", "On(object_9, position_15)"]

  - id: cargo_x_22_drifting
    steps: |
      1. Pick up the yellow block
      2. Place it on
      Sorry, let me start over.
      1. Pick up the yellow block (object 4).
      2. Place it on position 2 of layer 1.
      3. Pick up the yellow cylinder (object 8).
      4. Place it on position 4 of layer 1.
      Both yellow objects are now on layer 1.
    goals: ["On(object_4, position_12)", "On(object_8, position_14)"]

  - id: cargo_x_23_drifting_error
    errors: true
    steps: |
      Steps:
      1) Take the green block and the green ball and put them both on layer 3.
      2) shake the red cylinder to check nothing is inside
      3) blue block [object 10] -> `position_12`
    goals: ["On(object_1, layer_3)", "On(object_7, layer_3)", "On(object_10, position_12)"]

  # ---------------------------------------------------------------- reasoning
  - id: cargo_x_24_reasoning
    steps: |
      <think>
      The user wants the red objects on layer 2. Red objects: the red cylinder (position 2), the red block (position 3 of layer 1) and the red ball (position 2 of layer 3). The red block should stay where it is, the user only mentioned the round ones. Layer 2 has free positions 2 and 3, so I will use position 2 of layer 2 and position 3 of layer 2.
      </think>
      Answer:
      1. Pick up the red cylinder.
      2. Place it on position 2 of layer 2.
      3. Pick up the red ball.
      4. Place it on position 3 of layer 2.
    goals: ["On(object_2, position_22)", "On(object_9, position_23)"]

  - id: cargo_x_25_reasoning
    steps: |
      <think>
      The user says "put the block back on the table". There are four blocks: green on position 1, yellow on position 1 of layer 1, red on position 3 of layer 1 and blue on position 5 of layer 3. The green one is already on the table, but any of the other three could be meant. I should not guess.
      </think>
      QUESTION: Which block should I put on the table: the yellow block, the red block or the blue block?
    goals: []

  - id: cargo_x_26_reasoning_error
    errors: true
    steps: |
      Analysis: The blue objects are the blue ball (position 3), the blue cylinder (position 1 of layer 2) and the blue block (position 5 of layer 3). The user wants them all on layer 1.
      Plan: move each blue object to a free position of layer 1.

      Final answer:
      1. Pick up the blue ball.
      2. Place it on position 2 of layer 1.
      3. Pick up the blue one on layer 3.
      4. Place it on position 4 of layer 1.
      5. Pick up the blue cylinder.
      6. Place it on position 4.
    goals: ["On(object_3, position_12)", "On(object_10, position_14)"]

  - id: cargo_x_27_reasoning
    steps: |
      Reasoning: The user wants the green block and the yellow block to swap their levels. The green block is on position 1 of the table and the yellow block is on position 1 of layer 1. Moving the green block first frees position 1, then the yellow block can go there. Position 31 is free for the green block.

      Answer:
      1. Pick up object 1.
      2. Place object 1 on position 31.
      3. Pick up object 4.
      4. Place object 4 on position 1.
    goals: ["On(object_1, position_31)", "On(object_4, position_1)"]

  - id: cargo_x_28_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants the table cleared. On the table: green block (position 1), red cylinder (position 2), blue ball (position 3). Free spots on layer 2 are position 2 and position 3; the third object goes to position 3 of layer 3. Then the table should be cleaned.
      </think>
      Final answer:
      1. Pick up the green block.
      2. Place it on position 2 of layer 2.
      3. Pick up the red cylinder.
      4. Place it on position 3 of layer 2.
      5. Pick up the blue ball.
      6. Place it on position 3 of layer 3.
      7. Wipe the table.
    goals: ["On(object_1, position_22)", "On(object_2, position_23)", "On(object_3, position_33)"]
