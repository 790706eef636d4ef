scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_s_01_terse
    steps: |
      1. Pick up the green block.
      2. Place it on position 2 of layer 1.
      3. Pick up the red ball.
      4. Place it on position 1.
    goals: ["On(object_1, position_12)", "On(object_9, position_1)"]

  - id: cargo_s_02_terse
    steps: |
      1. Pick up object 4.
      2. Place it on position 14.
      3. Pick up object 8.
      4. Place it on position 33.
      5. Pick up object 3.
    goals: ["On(object_4, position_14)", "On(object_8, position_33)", "Holding(object_3)"]

  - id: cargo_s_03_terse_error
    errors: true
    steps: |
      1. Pick up the blue cylinder.
      2. Place it on position 3 of layer 3.
      3. Pick up the purple block.
      4. Place the purple block on position 2 of layer 2.
    goals: ["On(object_6, position_33)"]

  - id: cargo_s_04_terse
    steps: |
      1. Pick up the yellow cylinder.
      2. Place it on position 5 of layer 1.
      3. Pick up the blue block.
      4. Place it on position 4 of layer 3.
      5. Pick up the green ball.
      6. Place it on position 1 of layer 3.
    goals: ["On(object_8, position_15)", "On(object_10, position_34)", "On(object_7, position_31)"]

  - id: cargo_s_05_terse_error
    errors: true
    steps: |
      1. Pick up the red cylinder.
      2. Place it on position 2 of layer 2.
      3. Push the blue ball to position 2.
      4. Pick up the block.
    goals: ["On(object_2, position_22)"]

  - id: cargo_s_06_terse
    steps: |
      1. Pick up the red block.
      2. Place it on position 3 of layer 2.
      3. Pick up the red block.
      4. Place it on position 4 of layer 1.
      5. Pick up the yellow block.
      6. Place it on position 3 of layer 3.
    goals: ["On(object_5, position_14)", "On(object_4, position_33)"]

  - id: cargo_s_07_chatty
    steps: |
      Sure! Here's a plan to gather the red objects on layer 2:

      1. Pick up the red block. (It's currently on position 3 of layer 1.)
      2. Place it on position 2 of layer 2. (This slot is free.)
      3. Pick up the red ball. (It sits on the top layer.)
      4. Place it on position 3 of layer 2.

      Let me know if you'd like me to move the red cylinder as well!
    goals: ["On(object_5, position_22)", "On(object_9, position_23)"]

  - id: cargo_s_08_chatty
    steps: |
      Here are the steps for the robot:

      1. Pick up the green ball.
      2. Place it on position 1 of layer 3.
      3. Pick up the blue block.
      4. Place it on position 3 of layer 3.

      Correction: step 4 should be "Place it on position 4 of layer 3."

      Hope this helps!
    goals: ["On(object_7, position_31)", "On(object_10, position_34)"]

  - id: cargo_s_09_chatty
    steps: |
      I'd be happy to help with that! However, there are four blocks on the map (a green, a yellow, a red and a blue one), so I'm not sure which one you mean.

      QUESTION: Which block should I move to position 2 of layer 2: the green, the yellow, the red or the blue one?
    goals: []

  - id: cargo_s_10_chatty_error
    errors: true
    steps: |
      Okay, here is what the robot should do:

      1. Pick up the yellow block. (It sits on position 1 of layer 1.)
      2. Place it on position 4 of layer 1.
      3. Put the blue cylinder on position 6 of layer 2. (Next to the others.)
      4. Pick up the green block.
      5. Place it on position 5 of layer 1.

      That should keep everything tidy!
    goals: ["On(object_4, position_14)", "On(object_1, position_15)"]

  - id: cargo_s_11_chatty_error
    errors: true
    steps: |
      Great question! To sort the balls onto the top layer, the robot can do this:

      1. Pick up the blue ball. (It's on the table.)
      2. Place it on position 3 of layer 3. (Top layer, middle.)
      3. Pick up the green ball.
      4. Place it on position 4 of layer 3.
      5. Stack the red block on top of the yellow block. (To save space.)
      6. Wipe the table.

      Note that the red ball is already on layer 3, so it can stay where it is. Let me know if you need anything else!
    goals: ["On(object_3, position_33)", "On(object_7, position_34)"]

  - id: cargo_s_12_chatty
    steps: |
      Here you go! Moving things onto layer 1:

      1. Pick up the red cylinder. (Position 2 on the table.)
      2. Place it on position 2 of layer 1.
      3. Pick up the blue cylinder.
      4. Place it on position 4 of layer 1.
      5. Pick up the yellow cylinder.
      6. Place it on position 5 of layer 1.

      Correction: step 3 should be "Pick up the blue ball." The blue cylinder can stay on layer 2.

      All done, let me know if the order matters!
    goals: ["On(object_2, position_12)", "On(object_3, position_14)", "On(object_8, position_15)"]

  - id: cargo_s_13_markdown
    steps: |
      ## Plan

      **Goal:** move the yellow objects to the top layer.

      ### Steps
      1. **Pick up** the yellow block.
      2. **Place** it on **position 1 of layer 3**.
      3. **Pick up** the yellow cylinder.
      4. **Place** it on **position 3 of layer 3**.
    goals: ["On(object_4, position_31)", "On(object_8, position_33)"]

  - id: cargo_s_14_markdown
    steps: |
      ### Steps

      | Step | Action | Target |
      |------|---------|-----------------------|
      | 1 | Pick up | the green block |
      | 2 | Place | position 4 of layer 1 |
      | 3 | Pick up | the blue ball |
      | 4 | Place | position 2 of layer 1 |
      | 5 | Pick up | the red cylinder |
    goals: ["On(object_1, position_14)", "On(object_3, position_12)", "Holding(object_2)"]

  - id: cargo_s_15_markdown_error
    errors: true
    steps: |
      ```json
      [
        "1. Pick up the blue block.",
        "2. Place it on position 2 of layer 2.",
        "3. Pick up the orange block.",
        "4. Place the orange block on position 3 of layer 2.",
        "5. Pick up the red ball.",
        "6. Place it on position 5 of layer 1."
      ]
      ```
    goals: ["On(object_10, position_22)", "On(object_9, position_15)"]

  - id: cargo_s_16_markdown
    steps: |
      ### Robot steps

      - **Phase 1: clear the table**
        - 1. Pick up the blue ball.
        - 2. Place it on position 2 of layer 1.
      - **Phase 2: bring a ball down**
        - 3. Pick up object 7.
        - 4. Place it on position 3.
    goals: ["On(object_3, position_12)", "On(object_7, position_3)"]

  - id: cargo_s_17_markdown_error
    errors: true
    steps: |
      **Task:** sort by color.

      ```
      1. Pick up the blue cylinder.
      2. Place it on position 3 of layer 2.
      3. Pick up the green one.
      4. Place the green one on position 2 of layer 2.
      5. Rotate the yellow cylinder by 90 degrees.
      ```
    goals: ["On(object_6, position_23)"]

  - id: cargo_s_18_drifting
    steps: |
      1. pick object_5 and put it on position_22
      2. grab object_9, drop it on position_23
      3. take the yellow block [object_4] to position_12
    goals: ["On(object_5, position_22)", "On(object_9, position_23)", "On(object_4, position_12)"]

  - id: cargo_s_19_drifting
    steps: |
      1. Move the gren block from position 1 to positon 15.
      2. Move the red cylindre from position 2 to position 1.
      3. fetch the blue bal and set it down on position 2
    goals: ["On(object_1, position_15)", "On(object_2, position_1)", "On(object_3, position_2)"]

  - id: cargo_s_20_drifting_error
    errors: true
    steps: |
      1. Pick up the blue block (object_10).
      2. Place it on position 4 of layer 3, no wait, position 3 of layer 3.
      3. Grab the white block and drop it on position 1 of layer 3.
      4. pick up the ball next to the yellow cylinder and put it on position 4 of layer 3
    goals: ["On(object_10, position_33)", "On(object_7, position_34)"]

  - id: cargo_s_21_drifting_error
    errors: true
    steps: |
      1. pick up red block
      2. place on position 2 of layer 2
      wait, let me start over.
      1. Pick up the red block.
      2. Place it on position 4 of layer 1.
      3. Pick up the red thing and put it on position 3 of layer 2.
      4. grab the yellow cylinder, place it on position 5 of layer 1
    goals: ["On(object_5, position_14)", "On(object_8, position_15)"]

  - id: cargo_s_22_drifting
    steps: |
      1. grab the yellow block, put it on position 31
      2. same for the yellow cylinder -> position 32 (oops, the red ball is there) -> position 33
      3. blue ball: bring it over to position 22
    goals: ["On(object_4, position_31)", "On(object_8, position_33)", "On(object_3, position_22)"]

  - id: cargo_s_23_drifting_error
    errors: true
    steps: |
      Step 1: pick up the green ball
      Step 2: place it -> position 2 of layer 2
      Step 3: throw the red cylinder into the bin
      Step 4: move blue cylinder to position 7
      Step 5: done!
    goals: ["On(object_7, position_22)"]

  - id: cargo_s_24_reasoning
    steps: |
      <think>
      The user wants the blue objects on layer 1. Blue ones: the blue ball on position 3, the blue cylinder on position 1 of layer 2, the blue block on position 5 of layer 3. Layer 1 has free slots at positions 2, 4 and 5 of layer 1.
      </think>
      1. Pick up the blue ball.
      2. Place it on position 2 of layer 1.
      3. Pick up the blue cylinder.
      4. Place it on position 4 of layer 1.
      5. Pick up the blue block.
      6. Place it on position 5 of layer 1.
    goals: ["On(object_3, position_12)", "On(object_6, position_14)", "On(object_10, position_15)"]

  - id: cargo_s_25_reasoning
    steps: |
      Analysis: Positions 1 and 2 on the table should end up holding the green ball and the red ball. Position 1 has the green block and position 2 the red cylinder, so both must be cleared first.

      Plan: move the green block to position 2 of layer 1 and the red cylinder to position 4 of layer 1, then bring the green ball and the red ball down to the table.

      Answer:
      1. Pick up the green block.
      2. Place it on position 2 of layer 1.
      3. Pick up the red cylinder.
      4. Place it on position 4 of layer 1.
      5. Pick up the green ball.
      6. Place it on position 1.
      7. Pick up the red ball.
      8. Place it on position 2.
    goals: ["On(object_1, position_12)", "On(object_2, position_14)", "On(object_7, position_1)", "On(object_9, position_2)"]

  - id: cargo_s_26_reasoning
    steps: |
      <think>
      The user says "put the ball back where it was". There are three balls (blue, green, red) and nothing has been moved in this conversation, so I cannot tell which ball is meant or where it was before.
      </think>
      QUESTION: Which ball should I put back: the blue, the green or the red one?
    goals: []

  - id: cargo_s_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The cylinders go to layer 3. Free slots there: position 1, position 3 and position 4 of layer 3.

      Final answer:
      1. Pick up the red cylinder.
      2. Place it on position 1 of layer 3.
      3. Pick up the blue cylinder.
      4. Place it on position 3 of layer 3.
      5. Pick up the green cylinder.
      6. Place the green cylinder on position 4 of layer 3.
    goals: ["On(object_2, position_31)", "On(object_6, position_33)"]

  - id: cargo_s_28_reasoning_error
    errors: true
    steps: |
      <think>
      Clear the top layer: the red ball is on position 2 of layer 3 and the blue block on position 5 of layer 3. Layer 2 has free slots at positions 2 and 3.
      </think>
      Plan: move both objects down to layer 2, then check the shelf.

      Answer:
      1. Pick up the red ball.
      2. Place it on position 3 of layer 2.
      3. Pick up the blue block.
      4. Place it on position 2 of layer 2.
      5. Move the yellow block to position 2 of the shelf.
      6. Scan the shelf to confirm that layer 3 is empty.
    goals: ["On(object_9, position_23)", "On(object_10, position_22)"]
