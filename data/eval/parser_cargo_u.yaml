scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_u_01_terse
    steps: |
      1. Pick up the red block.
      2. Place it on position 3 of layer 2.
    goals: ["On(object_5, position_23)"]
  - id: cargo_u_02_terse
    steps: |
      1. Pick up object 4.
      2. Place it on position 22.
      3. Pick up object 9.
      4. Place it on position 14.
    goals: ["On(object_4, position_22)", "On(object_9, position_14)"]
  - id: cargo_u_03_terse_error
    errors: true
    steps: |
      1. Pick up the blue ball.
      2. Place it on position 15.
      3. Pick up the yellow cylinder.
      4. Place it on position 7.
    goals: ["On(object_3, position_15)"]
  - id: cargo_u_04_terse
    steps: |
      1. Pick up the green ball.
      2. Place it on position 1 of layer 3.
      3. Pick up the blue cylinder.
      4. Place it on position 5 of layer 1.
    goals: ["On(object_7, position_31)", "On(object_6, position_15)"]
  - id: cargo_u_05_terse_error
    errors: true
    steps: |
      1. Pick up object 2.
      2. Place it on position 33.
      3. Push object 10 to position 34.
      4. Pick up the yellow block.
    goals: ["On(object_2, position_33)", "Holding(object_4)"]
  - id: cargo_u_06_terse
    steps: |
      1. Pick up the green block.
      2. Place it on position 12.
      3. Pick up the red ball.
      4. Place it on position 22.
      5. Pick up the green block.
      6. Place it on position 34.
      7. Pick up the blue block.
    goals: ["On(object_9, position_22)", "On(object_1, position_34)", "Holding(object_10)"]
  - id: cargo_u_07_chatty
    steps: |
      Sure! Here's how the robot can move the yellow cylinder up to the top layer:

      1. Pick up the yellow cylinder. (It is currently at position 5 of layer 2.)
      2. Place it on position 3 of layer 3. (This slot is free.)

      Let me know if you'd like anything else!
    goals: ["On(object_8, position_33)"]
  - id: cargo_u_08_chatty
    steps: |
      Of course, here are the steps to sort the table:

      1. Pick up the green block.
      2. Place it on position 12.
      3. Pick up the blue ball.
      4. Place it on position 14.

      Correction: step 4 should be "Place it on position 23." I meant the second layer, sorry about that.
    goals: ["On(object_1, position_12)", "On(object_3, position_23)"]
  - id: cargo_u_09_chatty_error
    errors: true
    steps: |
      Happy to help! Here is the plan:

      1. Pick up the red ball. (It's on the top layer.)
      2. Place it on position 2 of layer 1.
      3. Pick up the yellow block.
      4. Place it on position 4. (It should be empty.)

      That should leave the shelf nicely organised.
    goals: ["On(object_9, position_12)"]
  - id: cargo_u_10_chatty_error
    errors: true
    steps: |
      Great question! To tidy up the shelf, the robot should:

      1. Pick up the blue cylinder. (from position 1 of layer 2)
      2. Place it on position 31. (a free slot on layer 3)
      3. Pick up the white cylinder. (so it can hand it over to you)

      That should do it - the robot will be holding the white cylinder at the end.
    goals: ["On(object_6, position_31)"]
  - id: cargo_u_11_chatty
    steps: |
      Thanks for the request! Before I plan anything I need one detail, since there are four blocks in the map (green, yellow, red and blue).

      QUESTION: Which block do you want me to move to layer 3?
    goals: []
  - id: cargo_u_12_chatty
    steps: |
      Here you go:

      1. Pick up object 3. (the blue ball on the table)
      2. Place it on position 34. (a free slot on layer 3)
      3. Pick up object 8. (the yellow cylinder)
      4. Place it on position 3. (the table slot the ball just left)
      5. Pick up the red cylinder.

      Hope this helps! The robot ends up holding a cylinder, ready for your next instruction.

      Correction: step 5 should be "Pick up the blue cylinder."
    goals: ["On(object_3, position_34)", "On(object_8, position_3)", "Holding(object_6)"]
  - id: cargo_u_13_markdown
    steps: |
      ## Plan

      1. **Pick up** the yellow block.
      2. **Place** it on **position 3 of layer 3**.
    goals: ["On(object_4, position_33)"]
  - id: cargo_u_14_markdown
    steps: |
      ### Steps

      | Step | Action  | Object        | Target                |
      |------|---------|---------------|-----------------------|
      | 1    | Pick up | red cylinder  | -                     |
      | 2    | Place   | red cylinder  | position 2 of layer 2 |
      | 3    | Pick up | green ball    | -                     |
      | 4    | Place   | green ball    | position 2            |
    goals: ["On(object_2, position_22)", "On(object_7, position_2)"]
  - id: cargo_u_15_markdown_error
    errors: true
    steps: |
      **Steps:**

      ```json
      [
        "Pick up the blue block.",
        "Place it on position 23.",
        "Pick up the red ball.",
        "Place it on position 4 of layer 4."
      ]
      ```
    goals: ["On(object_10, position_23)"]
  - id: cargo_u_16_markdown
    steps: |
      # Task: move the green block to layer 3 and the red block to the table

      - **Step 1:** Pick up the green block
        - it is currently at position 1
      - **Step 2:** Place it on position 4 of layer 3
      - **Step 3:** Pick up object 5
        - this is the red block
      - **Step 4:** Place it on position 1
        - the table slot freed in step 1
    goals: ["On(object_1, position_34)", "On(object_5, position_1)"]
  - id: cargo_u_17_markdown_error
    errors: true
    steps: |
      ```
      1. Pick up the blue ball.
      2. Place it on position 12.
      3. Rotate the yellow cylinder by 90 degrees.
      4. Pick up the red block.
      5. Place it on position 3.
      ```
    goals: ["On(object_3, position_12)", "On(object_5, position_3)"]
  - id: cargo_u_18_drifting
    steps: |
      1. grab object_4
      2. drop it at position_12
      3. take object_9 and put it on the first slot of the top layer
    goals: ["On(object_4, position_12)", "On(object_9, position_31)"]
  - id: cargo_u_19_drifting_error
    errors: true
    steps: |
      1. pick up teh red cylindr
      2. place it on postion 23
      3. grab the ball and set it down on position 14
    goals: ["On(object_2, position_23)"]
  - id: cargo_u_20_drifting
    steps: |
      1. Move the yellow block from position 11 to position 15.
      2. Move the blue ball from the table to position 22.

      Wait, let me redo that in the right format:

      1. Pick up the yellow block.
      2. Place it on position 14.
      3. Pick up the blue ball.
      4. Place it on position 22.
    goals: ["On(object_4, position_14)", "On(object_3, position_22)"]
  - id: cargo_u_21_drifting_error
    errors: true
    steps: |
      1. fetch the orange block and put it on position 12
      2. carry the green ball over to [position_33]
      3. bring [object_2] to position 15
    goals: ["On(object_7, position_33)", "On(object_2, position_15)"]
  - id: cargo_u_22_drifting
    steps: |
      1. pick up the red block
      2. put it on position 3 of layer 1, no wait, position 4 of layer 1
      3. then grab the green block and put it where the red block was before
    goals: ["On(object_5, position_14)", "On(object_1, position_13)"]
  - id: cargo_u_23_drifting_error
    errors: true
    steps: |
      ok here:
      1. pick up the red ball, place it on position 12
      2. pick up the blue block, place it on position 14
      3. push both of them to the back of the layer
    goals: ["On(object_9, position_12)", "On(object_10, position_14)"]
  - id: cargo_u_24_reasoning
    steps: |
      <think>
      The user wants all the balls on layer 3. The red ball is already at position 32.
      The blue ball is on the table at position 3 and the green ball is at position 24.
      I could also move the green block, but it is not a ball. Free slots on layer 3: 31, 33, 34.
      </think>
      1. Pick up the blue ball.
      2. Place it on position 31.
      3. Pick up the green ball.
      4. Place it on position 33.
    goals: ["On(object_3, position_31)", "On(object_7, position_33)"]
  - id: cargo_u_25_reasoning_error
    errors: true
    steps: |
      Plan: the yellow cylinder goes to the free slot on layer 1, then the robot keeps a blue object in hand for the user.

      Final answer:
      1. Pick up the yellow cylinder.
      2. Place it on position 12.
      3. Pick up the blue one.
    goals: ["On(object_8, position_12)"]
  - id: cargo_u_26_reasoning
    steps: |
      Analysis: The user asked to "put the ball away". The map has three balls: the blue ball on the table, the green ball on layer 2 and the red ball on layer 3. I cannot tell which one is meant, and "away" does not name a place either.

      Answer:
      QUESTION: Which ball should I put away: the blue, the green or the red one?
    goals: []
  - id: cargo_u_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The red cylinder should go above the other layers, and the green block belongs on layer 2 next to the blue cylinder.

      Final answer:
      1. Pick up the red cylinder.
      2. Place it on layer 4.
      3. Pick up the green block.
      4. Place it on position 22.
    goals: ["On(object_1, position_22)"]
  - id: cargo_u_28_reasoning
    steps: |
      Plan: Position 1 on the table is taken by the green block, so first move the green block up to layer 2 (position 23 is free), then put the red block on position 1.
      A first idea was to pick up object 5 straight away, but its target is occupied.

      Final answer:
      1. Pick up object 1.
      2. Place it on position 23.
      3. Pick up object 5.
      4. Place it on position 1.
    goals: ["On(object_1, position_23)", "On(object_5, position_1)"]
