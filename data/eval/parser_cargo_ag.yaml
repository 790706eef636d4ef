scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_ag_01_terse
    steps: |
      1. Pick up the red block.
      2. Place the red block on position 2 of layer 1.
    goals: ["On(object_5, position_12)"]
  - id: cargo_ag_02_terse
    steps: |
      1. Pick up object 3.
      2. Place object 3 on position 22.
      3. Pick up object 9.
      4. Place object 9 on position 3.
    goals: ["On(object_3, position_22)", "On(object_9, position_3)"]
  - id: cargo_ag_03_terse_error
    errors: true
    steps: |
      1. Pick up the green cylinder.
      2. Place the green cylinder on position 14.
      3. Pick up the yellow cylinder.
      4. Place the yellow cylinder on position 15.
    goals: ["On(object_8, position_15)"]
  - id: cargo_ag_04_terse
    steps: |
      1. Pick up the blue cylinder.
      2. Place the blue cylinder on position 3 of layer 3.
      3. Pick up the green ball.
    goals: ["On(object_6, position_33)", "Holding(object_7)"]
  - id: cargo_ag_05_terse_error
    errors: true
    steps: |
      1. Pick up the yellow block.
      2. Place the yellow block on position 6 of layer 1.
      3. Pick up the blue ball.
      4. Place the blue ball on position 31.
    goals: ["On(object_3, position_31)"]
  - id: cargo_ag_06_terse
    steps: |
      1. Pick up the green block.
      2. Place the green block on position 1 of layer 3.
      3. Pick up the red cylinder.
      4. Place the red cylinder on position 1.
      5. Pick up the green block.
      6. Place the green block on position 2.
    goals: ["On(object_2, position_1)", "On(object_1, position_2)"]
  - id: cargo_ag_07_chatty
    steps: |
      Sure! Here are the steps for the robot:

      1. Pick up the red ball (it is on the top layer right now).
      2. Place the red ball on position 4 of layer 1 (this slot is free).
      3. Pick up the yellow cylinder.
      4. Place the yellow cylinder on position 2 of layer 2 (next to the blue cylinder).

      Let me know if you need anything else!
    goals: ["On(object_9, position_14)", "On(object_8, position_22)"]
  - id: cargo_ag_08_chatty
    steps: |
      Of course! To sort the blocks onto layer 3, the robot should:

      1. Pick up the green block.
      2. Place the green block on position 1 of layer 3.
      3. Pick up the yellow block.
      4. Place the yellow block on position 4 of layer 3.
      5. Pick up the red block.
      6. Place the red block on position 4 of layer 3.

      Correction: step 6 should be "Place the red block on position 3 of layer 3", since position 4 of layer 3 already holds the yellow block.
    goals: ["On(object_1, position_31)", "On(object_4, position_34)", "On(object_5, position_33)"]
  - id: cargo_ag_09_chatty
    steps: |
      I'd be happy to help, but the request is a little unclear: there are four blocks on the map (green, yellow, red and blue).

      QUESTION: Which block do you want me to move to layer 2?
    goals: []
  - id: cargo_ag_10_chatty_error
    errors: true
    steps: |
      Here's a plan to tidy up the table!

      1. Pick up the blue ball. (from position 3)
      2. Place the blue ball on position 5 of layer 1.
      3. Pick up the cylinder. [whichever one is closest]

      The robot can then keep holding it until you decide where it goes.
    goals: ["On(object_3, position_15)"]
  - id: cargo_ag_11_chatty_error
    errors: true
    steps: |
      Great question! Here's what I'd do:

      1. Pick up the yellow cylinder (at position 5 of layer 2).
      2. Place the yellow cylinder on position 4 of layer 3.
      3. Push the blue block to the left side of layer 3. (to make room)
      4. Pick up the green ball.
      5. Place the green ball on position 3 of layer 3.

      Hope this helps!
    goals: ["On(object_8, position_34)", "On(object_7, position_33)"]
  - id: cargo_ag_12_chatty
    steps: |
      Alright, here you go:

      1. Pick up object 2. (the red cylinder)
      2. Place object 2 on position 12. (that's position 2 of layer 1)
      3. Pick up object 6.
      4. Place object 6 on position 2.

      That's all, both cylinders are now where you wanted them.
    goals: ["On(object_2, position_12)", "On(object_6, position_2)"]
  - id: cargo_ag_13_markdown
    steps: |
      ## Plan

      **Steps:**

      1. **Pick up** the blue block.
      2. **Place** the blue block on **position 2 of layer 2**.
      3. **Pick up** the green ball.
      4. **Place** the green ball on **position 5 of layer 3**.
    goals: ["On(object_10, position_22)", "On(object_7, position_35)"]
  - id: cargo_ag_14_markdown
    steps: |
      ### Steps

      | Step | Action |
      |------|--------|
      | 1 | Pick up the red cylinder |
      | 2 | Place the red cylinder on position 1 of layer 3 |
      | 3 | Pick up the blue ball |
      | 4 | Place the blue ball on position 2 |
    goals: ["On(object_2, position_31)", "On(object_3, position_2)"]
  - id: cargo_ag_15_markdown
    steps: |
      ```json
      [
        "1. Pick up the yellow block.",
        "2. Place the yellow block on position 3 of layer 2.",
        "3. Pick up the red ball."
      ]
      ```
    goals: ["On(object_4, position_23)", "Holding(object_9)"]
  - id: cargo_ag_16_markdown_error
    errors: true
    steps: |
      ### Task: move the cylinders

      - **Step 1:** Pick up the yellow cylinder.
        - it is on position 5 of layer 2
      - **Step 2:** Place the yellow cylinder on layer 4.
      - **Step 3:** Pick up the blue cylinder.
      - **Step 4:** Place the blue cylinder on position 4 of layer 1.
        - position 4 of layer 1 is free
    goals: ["On(object_6, position_14)"]
  - id: cargo_ag_17_markdown_error
    errors: true
    steps: |
      ```
      1. Pick up the green one.
      2. Place the green one on position 1 of layer 3.
      3. Pick up the red block.
      4. Place the red block on position 3 of layer 3.
      ```
    goals: ["On(object_5, position_33)"]
  - id: cargo_ag_18_drifting
    steps: |
      1. grab object_5
      2. put it on position_14
      3. take object_9 and drop it at position_15
    goals: ["On(object_5, position_14)", "On(object_9, position_15)"]
  - id: cargo_ag_19_drifting
    steps: |
      1. pick up the yelow cylindr
      2. place it on positon 3 of layer 3 - no wait, position 4 of layer 3
      3. pick the blu ball
      4. set it down on position 2 of layer 2
    goals: ["On(object_8, position_34)", "On(object_3, position_22)"]
  - id: cargo_ag_20_drifting_error
    errors: true
    steps: |
      1. Pick up [object_7].
      2. Place [object_7] on [position_31].
      3. Stack [object_10] on top of [object_7].
      4. Pick up [object_2] and place it on [position_33].
    goals: ["On(object_7, position_31)", "On(object_2, position_33)"]
  - id: cargo_ag_21_drifting_error
    errors: true
    steps: |
      1. Pick up the red block
      2. Place
      Let me redo that.
      1. Pick up the red block.
      2. Move it to position 5 of layer 1.
      3. Fetch the orange ball and bring it to position 3 of layer 2.
      4. Pick up the blue cylinder.
      5. Carry it over to position 3 of layer 3.
    goals: ["On(object_5, position_15)", "On(object_6, position_33)"]
  - id: cargo_ag_22_drifting
    steps: |
      1. Move the green ball from position 4 of layer 2 to the first position on layer 3.
      2. Move the block sitting on position 1 over to position 12.
      3. Then take the yellow cylinder and place it where the green ball used to be.
    goals: ["On(object_7, position_31)", "On(object_1, position_12)", "On(object_8, position_24)"]
  - id: cargo_ag_23_drifting_error
    errors: true
    steps: |
      1. grab the red cylinder
      2. put it in the tray
      3. grab the green block and put it at position 5 of layer 1
    goals: ["On(object_1, position_15)"]
  - id: cargo_ag_24_reasoning
    steps: |
      <think>
      The user wants all the balls on layer 1. The blue ball is at position 3, the green ball at
      position 24 and the red ball at position 32. Free positions on layer 1: 12, 14 and 15.
      </think>
      1. Pick up the blue ball.
      2. Place the blue ball on position 2 of layer 1.
      3. Pick up the green ball.
      4. Place the green ball on position 4 of layer 1.
      5. Pick up the red ball.
      6. Place the red ball on position 5 of layer 1.
    goals: ["On(object_3, position_12)", "On(object_7, position_14)", "On(object_9, position_15)"]
  - id: cargo_ag_25_reasoning
    steps: |
      Analysis: The red cylinder is at position 2 on the table and the user wants it on the top layer. Position 1 of layer 3 is free.
      Plan: pick up the red cylinder, then place it there.
      Final answer:
      1. Pick up the red cylinder.
      2. Place the red cylinder on position 1 of layer 3.
    goals: ["On(object_2, position_31)"]
  - id: cargo_ag_26_reasoning
    steps: |
      Reasoning: The user asks to "put the ball away", but there are three balls (blue, green and red) and no place is given. I cannot tell which one is meant, so I should ask.
      Answer:
      QUESTION: Which ball should I put away, and where should it go?
    goals: []
  - id: cargo_ag_27_reasoning_error
    errors: true
    steps: |
      <think>
      The yellow block should go to the table. Positions 1 to 3 of the table are taken, so maybe position 4 of the table.
      Then the blue block goes to layer 2.
      </think>
      Answer:
      1. Pick up the yellow block.
      2. Place the yellow block on position 4 of the table.
      3. Pick up the blue block.
      4. Place the blue block on position 3 of layer 2.
    goals: ["On(object_10, position_23)"]
  - id: cargo_ag_28_reasoning_error
    errors: true
    steps: |
      Reasoning: The blue cylinder should go to position 14, and it has to be turned upright first.
      Final answer:
      1. Pick up the blue cylinder.
      2. Rotate the blue cylinder upright.
      3. Place the blue cylinder on position 14.
    goals: ["On(object_6, position_14)"]
