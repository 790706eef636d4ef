scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_p_01_terse
    steps: |
      1. Pick up the red block.
      2. Place the red block on position 2 of layer 1.
    goals: ["On(object_5, position_12)"]

  - id: cargo_p_02_terse
    steps: |
      1. Pick up the blue ball.
      2. Place the blue ball on position 3 of layer 3.
      3. Pick up the green ball.
      4. Place the green ball on position 3.
    goals: ["On(object_3, position_33)", "On(object_7, position_3)"]

  - id: cargo_p_03_terse_error
    errors: true
    steps: |
      1. Open the bin.
      2. Pick up the yellow block.
      3. Place the yellow block on position 14.
    goals: ["On(object_4, position_14)"]

  - id: cargo_p_04_terse
    steps: |
      1. Pick up object 10.
      2. Place object 10 on position 31.
      3. Pick up object 6.
      4. Place object 6 on position 22.
      5. Pick up object 2.
    goals: ["On(object_10, position_31)", "On(object_6, position_22)", "Holding(object_2)"]

  - id: cargo_p_05_terse_error
    errors: true
    steps: |
      1. Pick up the blue cylinder.
      2. Place the blue cylinder on position 23.
      3. Pick up the ball.
      4. Place the ball on position 34.
    goals: ["On(object_6, position_23)"]

  - id: cargo_p_06_terse
    steps: |
      1. Pick up the green block.
      2. Place the green block on position 1 of layer 3.
      3. Pick up the yellow cylinder.
      4. Place the yellow cylinder on position 1.
      5. Pick up the red ball.
      6. Place the red ball on layer 2.
    goals: ["On(object_1, position_31)", "On(object_8, position_1)", "On(object_9, layer_2)"]

  - id: cargo_p_07_chatty
    steps: |
      Sure! Here's how the robot can gather the red objects on the top layer:

      1. Pick up the red block. (It's on position 3 of layer 1.)
      2. Place the red block on position 3 of layer 3. (This spot is free.)
      3. Pick up the red cylinder. (From position 2 on the table.)
      4. Place the red cylinder on position 4 of layer 3. (Right next to the red block.)

      The red ball is already on layer 3, so all three reds will be together. Let me know if you'd like anything else!
    goals: ["On(object_5, position_33)", "On(object_2, position_34)"]

  - id: cargo_p_08_chatty
    steps: |
      Here are the steps for the robot:

      1. Pick up the blue block.
      2. Place the blue block on position 4 of layer 1. (Free at the moment.)
      3. Pick up the green ball.
      4. Place the green ball on position 5 of layer 1.

      Correction: step 4 should be "Place the green ball on position 5 of layer 3." That spot is free once the blue block has left it.
    goals: ["On(object_10, position_14)", "On(object_7, position_35)"]

  - id: cargo_p_09_chatty_error
    errors: true
    steps: |
      Of course! To clear the front of the table, the robot can do this:

      1. Pick up the green block. (It sits on position 1.)
      2. Place the green block on position 2 of layer 2.
      3. Wipe position 1 with the gripper. (Just to clean the spot.)
      4. Pick up the blue ball.
      5. Place the blue ball on position 3 of layer 2.

      Hope this helps!
    goals: ["On(object_1, position_22)", "On(object_3, position_23)"]

  - id: cargo_p_10_chatty
    steps: |
      I'd be happy to help with that! However, there are four blocks on the map (green, yellow, red and blue), so I'm not sure which one you mean.

      QUESTION: Which block should the robot move to the table: the green, the yellow, the red or the blue one?
    goals: []

  - id: cargo_p_11_chatty_error
    errors: true
    steps: |
      Sure thing, here's the plan:

      1. Pick up the yellow block. (It's at position 11.)
      2. Place the yellow block on position 12.
      3. Pick up the orange ball.
      4. Place the orange ball on position 14.

      That should do it: the two will sit side by side on layer 1.
    goals: ["On(object_4, position_12)"]

  - id: cargo_p_12_chatty
    steps: |
      Okay! Here is what the robot should do:

      1. Pick up object 9. (the red ball)
      2. Place object 9 on position 15.
      3. Pick up object 3. (the blue ball)
      4. Place object 3 on position 34.

      Correction: step 2 should be "Place object 9 on position 14."
      Let me know if the robot needs anything else.
    goals: ["On(object_9, position_14)", "On(object_3, position_34)"]

  - id: cargo_p_13_markdown
    steps: |
      ## Plan

      **Goal:** put the red and blue cylinders on layer 3.

      - **Step 1:** Pick up the red cylinder.
        - current place: position 2
      - **Step 2:** Place the red cylinder on position 1 of layer 3.
      - **Step 3:** Pick up the blue cylinder.
        - current place: position 1 of layer 2
      - **Step 4:** Place the blue cylinder on position 3 of layer 3.
    goals: ["On(object_2, position_31)", "On(object_6, position_33)"]

  - id: cargo_p_14_markdown
    steps: |
      ### Steps

      | Step | Action |
      |------|--------|
      | 1 | Pick up the yellow cylinder |
      | 2 | Place the yellow cylinder on position 2 of layer 2 |
      | 3 | Pick up the green ball |
      | 4 | Place the green ball on position 5 of layer 1 |
    goals: ["On(object_8, position_22)", "On(object_7, position_15)"]

  - id: cargo_p_15_markdown_error
    errors: true
    steps: |
      Here is the plan as a JSON array:

      ```json
      [
        "1. Pick up the red ball.",
        "2. Place the red ball on position 2 of layer 1.",
        "3. Push the blue block to position 4 of layer 3.",
        "4. Pick up the green block."
      ]
      ```
    goals: ["On(object_9, position_12)", "Holding(object_1)"]

  - id: cargo_p_16_markdown_error
    errors: true
    steps: |
      ### Robot steps

      ```
      1. Pick up the green ball.
      2. Place the green ball on position 2 of layer 2.
      3. Pick up the yellow block.
      4. Place the yellow block on position 4 of layer 2.
      5. Pick up the cylinder on layer 2.
      ```
    goals: ["On(object_7, position_22)", "On(object_4, position_24)"]

  - id: cargo_p_17_markdown
    steps: |
      # Task plan

      ## Moving the block
      1. **Pick up** the blue block.
      2. **Place** the blue block on **position 4 of layer 3**.

      ## Moving the ball
      3. **Pick up** the blue ball.
      4. **Place** the blue ball on **position 5 of layer 3**.
    goals: ["On(object_10, position_34)", "On(object_3, position_35)"]

  - id: cargo_p_18_drifting
    steps: |
      1. grab object_5 [red block]
      2. put it on position_22
      3. take the yelow cylinder (object_8) and drop it at position_15
    goals: ["On(object_5, position_22)", "On(object_8, position_15)"]

  - id: cargo_p_19_drifting_error
    errors: true
    steps: |
      1. grab the green block from position 1
      2. set it down on position 33
      3. rotate the blue cylinder 90 degrees so the label faces out
      4. move the blue ball from position 3 to position 1
    goals: ["On(object_1, position_33)", "On(object_3, position_1)"]

  - id: cargo_p_20_drifting
    steps: |
      1. Pick up the red ball
      2. Put it in the empty slot between the yellow block and the red block on layer 1
      3. Fetch the blue cylinder and place it on position 14 - no wait, position 15
      4. bring the yellow block to the top layer, first position
    goals: ["On(object_9, position_12)", "On(object_6, position_15)", "On(object_4, position_31)"]

  - id: cargo_p_21_drifting_error
    errors: true
    steps: |
      ok here is the plan:
      1 pick up the red cylinder, put it on position 12.
      2 pick up teh green cilinder and put the green cilinder on position 14
      3 then take the green ball and drop it on position 34
    goals: ["On(object_2, position_12)", "On(object_7, position_34)"]

  - id: cargo_p_22_drifting
    steps: |
      1. Pick up object 1.
      2. Place object 1 on position 12.
      Sorry, that's wrong, the yellow block has to go there. Let me start over.
      1. Pick up object 4.
      2. Place object 4 on position 12.
      3. Pick up object 1.
      4. Place object 1 on position 11.
    goals: ["On(object_4, position_12)", "On(object_1, position_11)"]

  - id: cargo_p_23_drifting_error
    errors: true
    steps: |
      steps:
      1) move object_5 -> position_23
      2) grab the yellow cylinder (object_8), drop it on position_31
      3) finally pick up the ball and keep holding it
    goals: ["On(object_5, position_23)", "On(object_8, position_31)"]

  - id: cargo_p_24_reasoning
    steps: |
      <think>
      The user wants all the balls on layer 3. The red ball (object 9) is already on position 2 of layer 3. The blue ball is on position 3 of the table and the green ball on position 4 of layer 2. Free spots on layer 3: positions 1, 3 and 4. I'll put the blue ball on position 1 of layer 3 and the green ball on position 3 of layer 3.
      </think>

      1. Pick up the blue ball.
      2. Place the blue ball on position 1 of layer 3.
      3. Pick up the green ball.
      4. Place the green ball on position 3 of layer 3.
    goals: ["On(object_3, position_31)", "On(object_7, position_33)"]

  - id: cargo_p_25_reasoning_error
    errors: true
    steps: |
      Analysis: The yellow objects are the yellow block (object 4) and the yellow cylinder (object 8). The user wants them on the table, but all three table positions are taken, so two of them must be freed first.

      Plan: move the green block and the red cylinder to layer 1, then put the yellow ones on positions 1 and 2, and sort what is left.

      Answer:
      1. Pick up the green block.
      2. Place the green block on position 4 of layer 1.
      3. Pick up the red cylinder.
      4. Place the red cylinder on position 5 of layer 1.
      5. Pick up the yellow block.
      6. Place the yellow block on position 1.
      7. Pick up the yellow cylinder.
      8. Place the yellow cylinder on position 2.
      9. Sort the remaining blocks by color.
    goals: ["On(object_1, position_14)", "On(object_2, position_15)", "On(object_4, position_1)", "On(object_8, position_2)"]

  - id: cargo_p_26_reasoning
    steps: |
      <think>
      Okay, so the user wants the blue block next to the blue cylinder. The blue cylinder is object 6 at position 1 of layer 2. Draft:
      1. Pick up the blue block.
      2. Place the blue block on position 3 of layer 2.
      Wait, position 3 of layer 2 is not next to position 1 of layer 2. Position 2 of layer 2 is, and it is free. Let me fix that.
      </think>

      Final answer:
      1. Pick up the blue block.
      2. Place the blue block on position 2 of layer 2.
    goals: ["On(object_10, position_22)"]

  - id: cargo_p_27_reasoning
    steps: |
      <think>
      The user says "put the red one on the shelf". There are three red objects: the red cylinder on the table, the red block on layer 1 and the red ball on layer 3. Two of them are already on the shelf, but I can't tell which one is meant. I should not guess.
      </think>

      QUESTION: Which red object do you mean: the red cylinder, the red block or the red ball?
    goals: []

  - id: cargo_p_28_reasoning_error
    errors: true
    steps: |
      Reasoning: The user wants the table cleared. The table holds object 1, object 2 and object 3. On layer 3, positions 1, 3 and 4 are free, so each object gets one of them. Afterwards I'll open the drawer so the user can put the tools away.

      Final answer:
      1. Pick up object 1.
      2. Place object 1 on position 31.
      3. Pick up object 2.
      4. Place object 2 on position 33.
      5. Pick up object 3.
      6. Place object 3 on position 34.
      7. Open the drawer.
    goals: ["On(object_1, position_31)", "On(object_2, position_33)", "On(object_3, position_34)"]
