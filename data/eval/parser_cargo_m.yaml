scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_m_01_terse
    steps: |
      1. Pick up the red ball.
      2. Place the red ball on position 3 of layer 3.
    goals: ["On(object_9, position_33)"]

  - id: cargo_m_02_terse
    steps: |
      1. Pick up object 4.
      2. Place object 4 on position 22.
      3. Pick up object 7.
      4. Place object 7 on position 14.
    goals: ["On(object_4, position_22)", "On(object_7, position_14)"]

  - id: cargo_m_03_terse_error
    errors: true
    steps: |
      1. Pick up the block.
      2. Place it on position 2 of layer 1.
      3. Pick up the blue ball.
      4. Place the blue ball on position 1 of layer 3.
    goals: ["On(object_3, position_31)"]

  - id: cargo_m_04_terse
    steps: |
      1. Pick up the yellow cylinder.
    goals: ["Holding(object_8)"]

  - id: cargo_m_05_terse_error
    errors: true
    steps: |
      1. Pick up the green cylinder.
      2. Place it on layer 3.
      3. Pick up the red block.
      4. Place the red block on layer 3.
    goals: ["On(object_5, layer_3)"]

  - id: cargo_m_06_terse
    steps: |
      1. Go to the shelf.
      2. Pick up the blue cylinder.
      3. Place the blue cylinder on layer 1.
      4. Pick up the green ball.
      5. Place the green ball on position 3 of layer 2.
    goals: ["On(object_6, layer_1)", "On(object_7, position_23)"]

  - id: cargo_m_07_chatty
    steps: |
      Sure! Here's the plan to gather the balls on layer 3:

      1. Pick up the blue ball (it's at position 3 on the table).
      2. Place the blue ball on position 3 of layer 3.
      3. Pick up the green ball [currently on position 4 of layer 2].
      4. Place the green ball on position 4 of layer 3.

      Both balls will then sit next to the red ball on layer 3. Let me know if you'd like anything else!
    goals: ["On(object_3, position_33)", "On(object_7, position_34)"]

  - id: cargo_m_08_chatty_error
    errors: true
    steps: |
      Happy to help! Here's what the robot will do:

      1. Scan the shelf to confirm which positions are free.
      2. Pick up the yellow block.
      3. Place the yellow block on position 5 of layer 1 (the far end of the bottom layer).

      That way the yellow block ends up at the end of layer 1. 😊
    goals: ["On(object_4, position_15)"]

  - id: cargo_m_09_chatty
    steps: |
      I'd love to help, but there are four blocks in the map (green, yellow, red and blue), so I'm not sure which one you mean.

      QUESTION: Which block should I put on the top layer: the green, the yellow, the red or the blue one?
    goals: []

  - id: cargo_m_10_chatty
    steps: |
      Of course! To line up all the cylinders on layer 1:

      1. Pick up the red cylinder (object 2, on the table).
      2. Place it on position 2 of layer 1.
      3. Pick up the blue cylinder.
      4. Place it on position 4 of layer 1.
      5. Pick up the yellow cylinder.
      6. Place it on position 5 of layer 1.

      That's it — all three cylinders will be on layer 1, next to the blocks already there!
    goals: ["On(object_2, position_12)", "On(object_6, position_14)", "On(object_8, position_15)"]

  - id: cargo_m_11_chatty_error
    errors: true
    steps: |
      Sure thing! Here are the steps:

      1. Pick up the red block.
      2. Place the red block on position 1 of layer 3 (the left end of the top layer).
      3. Pick up the white ball.
      4. Place it on position 3 of layer 3.

      Note: I moved the block first so the ball can sit right beside it. Have a great day!
    goals: ["On(object_5, position_31)"]

  - id: cargo_m_12_chatty
    steps: |
      Alright, here's what the robot should do:

      1. Pick up the green block.
      2. Place the green block on position 2 of layer 2.
      3. Pick up the red ball.
      4. Place the red ball on position 3 of layer 2.

      Wait — you asked for the red ball on layer 1, not layer 2. Correction: step 4 should be "Place the red ball on position 4 of layer 1."

      Hope this helps!
    goals: ["On(object_1, position_22)", "On(object_9, position_14)"]

  - id: cargo_m_13_markdown
    steps: |
      ## Plan

      **Goal:** move the blue block down to layer 2.

      ### Steps
      1. **Pick up** the blue block.
      2. **Place** the blue block on **position 3 of layer 2**.
    goals: ["On(object_10, position_23)"]

  - id: cargo_m_14_markdown
    steps: |
      ### Task plan

      | Step | Action  | Object       | Target                 |
      |------|---------|--------------|------------------------|
      | 1    | Pick up | yellow block | —                      |
      | 2    | Place   | yellow block | position 2 of layer 1  |
      | 3    | Pick up | green ball   | —                      |
      | 4    | Place   | green ball   | position 1 of layer 3  |
    goals: ["On(object_4, position_12)", "On(object_7, position_31)"]

  - id: cargo_m_15_markdown_error
    errors: true
    steps: |
      Here are the steps as a JSON array:

      ```json
      [
        "Pick up the red cylinder",
        "Place the red cylinder on position 4 of layer 3",
        "Push the blue block to the back of layer 3"
      ]
      ```
    goals: ["On(object_2, position_34)"]

  - id: cargo_m_16_markdown
    steps: |
      # Sorting plan

      - **Ball**
        - Pick up the red ball.
        - Place the red ball on position 2 of layer 1.
      - **Cylinder**
        - Pick up the blue cylinder.
        - Place the blue cylinder on position 3 of layer 3.
    goals: ["On(object_9, position_12)", "On(object_6, position_33)"]

  - id: cargo_m_17_markdown_error
    errors: true
    steps: |
      **Steps:**

      ```
      1. Pick up the ball.
      2. Place it on position 5 of layer 1.
      3. Pick up the yellow cylinder.
      4. Place the yellow cylinder on position 2 of layer 2.
      ```
    goals: ["On(object_8, position_22)"]

  - id: cargo_m_18_drifting
    steps: |
      1. pick object_5
      2. place object_5 on position_14
      3. pick object_9 -> put it in the middle of layer 3 (position_33)
    goals: ["On(object_5, position_14)", "On(object_9, position_33)"]

  - id: cargo_m_19_drifting
    steps: |
      1. Grab the green ball (object_7) from layer 2 and the blue ball (object_3) from the table
      2. set both down on the top layer
    goals: ["On(object_7, layer_3)", "On(object_3, layer_3)"]

  - id: cargo_m_20_drifting_error
    errors: true
    steps: |
      1. move the red cylinder from the table to position 2 of layer 1
      2. move yellow cylinder from layer 2 to position 4 of layer 1
      3. wipe the table
    goals: ["On(object_2, position_12)", "On(object_8, position_14)"]

  - id: cargo_m_21_drifting
    steps: |
      1. Pick up the blue block
      2. Place on layer 1
      hmm wait, let me start over, the green block should go first:
      1. take the green block
      2. put it on position 2 of layer 1
      3. take the blue block
      4. put it on position 4 of layer 1
    goals: ["On(object_1, position_12)", "On(object_10, position_14)"]

  - id: cargo_m_22_drifting_error
    errors: true
    steps: |
      1. grab the orange block, slide it onto position 31
      2. after that take object 3 to position 34
    goals: ["On(object_3, position_34)"]

  - id: cargo_m_23_drifting_error
    errors: true
    steps: |
      1. pick up red one; put it on position 23
      2. then yelow block -> position 31
    goals: ["On(object_4, position_31)"]

  - id: cargo_m_24_reasoning
    steps: |
      <think>
      The user wants the red block and the yellow block on layer 3. Layer 3 has free positions 1, 3 and 4 (the red ball is on position 2, the blue block on position 5). The robot holds one object at a time, so pick and place each block in turn.
      </think>
      1. Pick up the red block.
      2. Place the red block on position 1 of layer 3.
      3. Pick up the yellow block.
      4. Place the yellow block on position 3 of layer 3.
    goals: ["On(object_5, position_31)", "On(object_4, position_33)"]

  - id: cargo_m_25_reasoning
    steps: |
      Reasoning: The user asks to put "the cylinder" on the shelf, but the map has three cylinders: a red one on the table, a blue one on layer 2 and a yellow one on layer 2. I cannot tell which one is meant, so I should ask.

      Final answer:
      QUESTION: Which cylinder should I put on the shelf: the red, the blue or the yellow one?
    goals: []

  - id: cargo_m_26_reasoning_error
    errors: true
    steps: |
      Plan: The blue cylinder has to go from layer 2 to the bottom layer. First the arm moves over to the conveyor belt so it has a clear path, then it moves the cylinder to the free position 5 of layer 1.

      1. Go to the conveyor belt.
      2. Pick up the blue cylinder.
      3. Place the blue cylinder on position 5 of layer 1.
    goals: ["On(object_6, position_15)"]

  - id: cargo_m_27_reasoning
    steps: |
      Analysis: The green block and the red ball go to layer 2, which has free positions. Afterwards the user wants the blue ball handed to them, so the robot ends holding it.

      Answer:
      1. Pick up the green block.
      2. Place the green block on layer 2.
      3. Pick up the red ball.
      4. Place the red ball on layer 2.
      5. Pick up the blue ball.
    goals: ["On(object_1, layer_2)", "On(object_9, layer_2)", "Holding(object_3)"]

  - id: cargo_m_28_reasoning_error
    errors: true
    steps: |
      <think>
      The user mentioned object 11 and object 8. Object 8 is the yellow cylinder on position 5 of layer 2. Object 11 should be the last item, I'll move it to position 4 of layer 3 and object 8 to position 3 of layer 3.
      </think>
      1. Pick up object 11.
      2. Place it on position 4 of layer 3.
      3. Pick up object 8.
      4. Place object 8 on position 3 of layer 3.
    goals: ["On(object_8, position_33)"]
