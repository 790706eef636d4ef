scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_w_01_terse
    steps: |
      1. Pick up the red block.
      2. Place it on position 2 of layer 1.
      3. Pick up the green ball.
      4. Place it on position 3 of layer 3.
    goals: ["On(object_5, position_12)", "On(object_7, position_33)"]

  - id: cargo_w_02_terse_error
    errors: true
    steps: |
      1. Pick up the blue ball.
      2. Place it on position 6 of layer 2.
      3. Pick up the yellow cylinder.
      4. Place it on position 2 of layer 2.
    goals: ["On(object_8, position_22)"]

  - id: cargo_w_03_terse
    steps: |
      1. Pick up object 4.
      2. Place it on position 14.
      3. Pick up object 10.
      4. Place it on position 31.
      5. Pick up object 1.
      6. Place it on position 11.
    goals: ["On(object_4, position_14)", "On(object_10, position_31)", "On(object_1, position_11)"]

  - id: cargo_w_04_terse_error
    errors: true
    steps: |
      1. Pick up the yellow block.
      2. Place it on position 1 of layer 3.
      3. Pick up the red ball.
      4. Place it on position 4 of the shelf.
    goals: ["On(object_4, position_31)"]

  - id: cargo_w_05_terse
    steps: |
      1. Pick up the green block.
      2. Place it on position 5 of layer 1.
      3. Pick up the red cylinder.
      4. Place it on position 1.
      5. Pick up the green block.
      6. Place it on position 2.
    goals: ["On(object_2, position_1)", "On(object_1, position_2)"]

  - id: cargo_w_06_terse
    steps: |
      1. Pick up the blue cylinder.
      2. Place it on position 4 of layer 3.
      3. Pick up the red ball.
    goals: ["On(object_6, position_34)", "Holding(object_9)"]

  - id: cargo_w_07_chatty
    steps: |
      Sure! Here's the plan for gathering the balls on layer 3:

      1. Pick up the blue ball. (it's on position 3 of the table)
      2. Place it on position 1 of layer 3. (the leftmost free spot)
      3. Pick up the green ball.
      4. Place it on position 3 of layer 3. (right next to the red ball)

      That puts all three balls together on the top layer. Let me know if you need anything else!
    goals: ["On(object_3, position_31)", "On(object_7, position_33)"]

  - id: cargo_w_08_chatty_error
    errors: true
    steps: |
      Okay, here is how the robot can do it:

      1. Pick up the red block. (from position 3 of layer 1)
      2. Place it on position 3 of layer 2.
      3. Push the yellow cylinder to position 4 of layer 2. (it's close enough to just slide over)
      4. Pick up the blue block.
      5. Place it on position 3 of layer 3.

      Hope this helps, and happy sorting!
    goals: ["On(object_5, position_23)", "On(object_10, position_33)"]

  - id: cargo_w_09_chatty
    steps: |
      Here you go! These steps move the two cylinders off layer 2's ends:

      1. Pick up the blue cylinder. [it's on position 1 of layer 2]
      2. Place it on position 2 of layer 2.
      3. Pick up the yellow cylinder.
      4. Place it on position 5 of layer 1.

      Correction: step 4 should be "Place it on position 4 of layer 1."

      Let me know if you'd like a different arrangement!
    goals: ["On(object_6, position_22)", "On(object_8, position_14)"]

  - id: cargo_w_10_chatty
    steps: |
      I'd be happy to help, but the request is a little unclear: there are four blocks (green, yellow, red and blue) and I'm not sure which one you mean.

      QUESTION: Which block should I move to layer 2: the green, the yellow, the red or the blue one?
    goals: []

  - id: cargo_w_11_chatty_error
    errors: true
    steps: |
      Great question! To gather the red items on layer 1, the robot should:

      1. Pick up the red cylinder. (currently at position 2)
      2. Place it on position 2 of layer 1.
      3. Pick up the red block.
      4. Place it on position 4 of layer 1.
      5. Pick up the red cone. (this should be the last red item)

      After these steps all the red things will be together. Anything else?
    goals: ["On(object_2, position_12)", "On(object_5, position_14)"]

  - id: cargo_w_12_chatty
    steps: |
      Of course! Here's what the robot should do to bring the red block down to the table:

      1. Pick up the green block. (it's sitting on position 1)
      2. Place it on position 5 of layer 1. [a free slot]
      3. Pick up the red cube. (that's the red block, object 5)
      4. Place it on position 1.

      I'm fairly confident this works, but let me know if the positions should be different!
    goals: ["On(object_1, position_15)", "On(object_5, position_1)"]

  - id: cargo_w_13_markdown
    steps: |
      ## Plan

      **Steps:**

      1. **Pick up** the yellow cylinder.
      2. **Place** it on **position 3 of layer 2**.
      3. **Pick up** the blue block.
      4. **Place** it on **position 5 of layer 2**.
    goals: ["On(object_8, position_23)", "On(object_10, position_25)"]

  - id: cargo_w_14_markdown_error
    errors: true
    steps: |
      ### Steps

      | # | Action  | Object     | Target                |
      |---|---------|------------|-----------------------|
      | 1 | Pick up | green ball | -                     |
      | 2 | Place   | green ball | position 2 of layer 2 |
      | 3 | Pick up | blue ball  | -                     |
      | 4 | Place   | blue ball  | the tray              |
    goals: ["On(object_7, position_22)"]

  - id: cargo_w_15_markdown
    steps: |
      Here are the steps as a JSON array:

      ```json
      [
        "Pick up object 9.",
        "Place it on position 3 of layer 3.",
        "Pick up object 3.",
        "Place it on position 2 of layer 3."
      ]
      ```
    goals: ["On(object_9, position_33)", "On(object_3, position_32)"]

  - id: cargo_w_16_markdown_error
    errors: true
    steps: |
      # Task: put the yellow items together

      - **Yellow block**
        - Pick up the yellow block.
        - Place it on position 3 of layer 3.
      - **Yellow cylinder**
        - Pick up the yellow cylinder.
        - Stack it on top of the yellow block.
    goals: ["On(object_4, position_33)"]

  - id: cargo_w_17_markdown
    steps: |
      Plan:

      ```
      1. Pick up the blue cylinder.
      2. Place it on position 1 of layer 3.
      3. Pick up the red ball.
      4. Place it on position 1 of layer 2.
      ```
    goals: ["On(object_6, position_31)", "On(object_9, position_21)"]

  - id: cargo_w_18_drifting
    steps: |
      1. grab object_7
      2. put it on position_22
      3. take object_2 and drop it on position_15
      4. fetch [object_3] and set it down on [position_34]
    goals: ["On(object_7, position_22)", "On(object_2, position_15)", "On(object_3, position_34)"]

  - id: cargo_w_19_drifting_error
    errors: true
    steps: |
      1. move the yellow block from position 1 of layer 1 to position 2 of layer 1
      2. move the cylinder on layer 2 to position 3 of layer 3
      3. move the blue ball from the table to position 4 of layer 1
    goals: ["On(object_4, position_12)", "On(object_3, position_14)"]

  - id: cargo_w_20_drifting
    steps: |
      1. pick up the gren block
      2. put it in the free spot between the yellow block and the red block
      3. now the blu ball -> pick it up
      4. place it on the frist position of layer 3
    goals: ["On(object_1, position_12)", "On(object_3, position_31)"]

  - id: cargo_w_21_drifting_error
    errors: true
    steps: |
      1. pick up the red ball
      2. place it on position 3 of layer 2, sorry, i mean position 4 of layer 3
      3. move the purple cylinder to position 5 of layer 1
      4. pick up the green ball and place it on position 3 of layer 2
    goals: ["On(object_9, position_34)", "On(object_7, position_23)"]

  - id: cargo_w_22_drifting
    steps: |
      1. Pick up the yellow cylinder
      2. Place it on

      Let me start over.

      1. Pick up the yellow cylinder.
      2. Place it on position 5 of layer 1.
      3. Pick up the red cylinder.
      4. Place it on position 3 of layer 2.
    goals: ["On(object_8, position_15)", "On(object_2, position_23)"]

  - id: cargo_w_23_drifting_error
    errors: true
    steps: |
      1. pick up the blue block, put it on position 4 of layer 1, then grab the green ball and put it on position 5 of layer 1
      2. shake the red cylinder to check it's empty
      3. take object 6 to position 33
    goals: ["On(object_10, position_14)", "On(object_7, position_15)", "On(object_6, position_33)"]

  - id: cargo_w_24_reasoning
    steps: |
      <think>
      The user wants the green ball on the table. The green block is at position 1, the red cylinder at position 2 and the blue ball at position 3, so every table position is taken. I have to clear one first: the red cylinder can go to layer 1, position 2 is free there. Then the green ball (position 4 of layer 2) goes to position 2 of the table.
      </think>

      1. Pick up the red cylinder.
      2. Place it on position 2 of layer 1.
      3. Pick up the green ball.
      4. Place it on position 2.
    goals: ["On(object_2, position_12)", "On(object_7, position_2)"]

  - id: cargo_w_25_reasoning_error
    errors: true
    steps: |
      Reasoning: Layer 3 still has free positions 1, 3 and 4. The blue ball and the blue cylinder should go up there; the blue block is already on layer 3.

      Final answer:
      1. Pick up the blue ball.
      2. Place it on position 1 of layer 3.
      3. Pick up the blue cylinder.
      4. Place it on position 6 of layer 3.
    goals: ["On(object_3, position_31)"]

  - id: cargo_w_26_reasoning
    steps: |
      <think>
      The user says "put the ball on the top layer". There are three balls: the blue one on the table, the green one on layer 2 and the red one already on layer 3. Either of the first two could be meant, so I must not guess.
      </think>

      QUESTION: Which ball should I put on layer 3, the blue one or the green one?
    goals: []

  - id: cargo_w_27_reasoning
    steps: |
      <think>
      Draft:
      1. Pick up the yellow block.
      2. Place it on position 2 of layer 2.
      Hmm, the user wants the yellow things next to each other. Position 2 of layer 2 is not next to the yellow cylinder at position 5 of layer 2, and position 4 of layer 2 holds the green ball. Better: move the yellow cylinder down next to the yellow block on layer 1 instead.
      </think>

      Plan: move the yellow cylinder onto layer 1, beside the yellow block.

      Final answer:
      1. Pick up the yellow cylinder.
      2. Place it on position 2 of layer 1.
    goals: ["On(object_8, position_12)"]

  - id: cargo_w_28_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants the blocks from layer 1 moved to the top layer, and the blue block turned around. Layer 3 has free positions 1, 3 and 4.
      </think>

      Answer:
      1. Pick up the red block.
      2. Place it on position 3 of layer 3.
      3. Pick up the yellow block.
      4. Place it on position 4 of layer 3.
      5. Rotate the blue block so its label faces the camera.
    goals: ["On(object_5, position_33)", "On(object_4, position_34)"]
