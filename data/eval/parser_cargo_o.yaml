scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_o_01_terse
    steps: |
      1. Pick up the red block.
      2. Place the red block on position 2 of layer 2.
      3. Pick up the blue ball.
      4. Place the blue ball on position 4 of layer 1.
    goals: ["On(object_5, position_22)", "On(object_3, position_14)"]

  - id: cargo_o_02_terse
    steps: |
      1. Pick up object 7.
      2. Place object 7 on position 33.
      3. Pick up object 2.
      4. Place object 2 on position 15.
      5. Pick up object 10.
    goals: ["On(object_7, position_33)", "On(object_2, position_15)", "Holding(object_10)"]

  - id: cargo_o_03_terse_error
    errors: true
    steps: |
      1. Pick up the yellow cylinder.
      2. Place the yellow cylinder on position 1 of layer 3.
      3. Pick up the white cylinder.
      4. Place the white cylinder on position 4 of layer 3.
      5. Pick up the green block.
      6. Place the green block on position 3 of layer 2.
    goals: ["On(object_8, position_31)", "On(object_1, position_23)"]

  - id: cargo_o_04_terse
    steps: |
      1. Pick up the red cylinder.
      2. Place the red cylinder on position 2 of layer 1.
      3. Pick up the yellow block.
      4. Place the yellow block on position 2.
    goals: ["On(object_2, position_12)", "On(object_4, position_2)"]

  - id: cargo_o_05_terse_error
    errors: true
    steps: |
      1. Pick up the blue block.
      2. Place the blue block on position 3 of layer 3.
      3. Push the green ball to position 5 of layer 1.
      4. Pick up the red ball.
      5. Place the red ball on position 4 of layer 3.
    goals: ["On(object_10, position_33)", "On(object_9, position_34)"]

  - id: cargo_o_06_terse
    steps: |
      1. Pick up the green block.
      2. Place the green block on position 2 of layer 2.
      3. Pick up the blue ball.
      4. Place the blue ball on position 1 of layer 3.
      5. Pick up the green block.
      6. Place the green block on position 2 of layer 1.
    goals: ["On(object_3, position_31)", "On(object_1, position_12)"]

  - id: cargo_o_07_chatty
    steps: |
      Sure! Here's a plan to gather the blue and green balls on the top layer of the shelf:

      1. Pick up the blue ball. (It is currently on position 3 of the table.)
      2. Place the blue ball on position 1 of layer 3. (This slot is free.)
      3. Pick up the green ball. (You'll find it on position 4 of layer 2.)
      4. Place the green ball on position 3 of layer 3. (The middle of the top layer.)

      After these steps all three balls will be on layer 3. Let me know if you need anything else!
    goals: ["On(object_3, position_31)", "On(object_7, position_33)"]

  - id: cargo_o_08_chatty
    steps: |
      Of course, here are the steps to put both cylinders on layer 1:

      1. Pick up the red cylinder. (from the table)
      2. Place the red cylinder on position 2 of layer 1.
      3. Pick up the yellow cylinder. (it's on layer 2)
      4. Place the yellow cylinder on position 5 of layer 1.

      Hope that helps!

      Correction: step 4 should be "Place the yellow cylinder on position 4 of layer 1." so that both cylinders are closer together.
    goals: ["On(object_2, position_12)", "On(object_8, position_14)"]

  - id: cargo_o_09_chatty
    steps: |
      I'd be glad to help with that! However, there are four blocks on the map (green, yellow, red and blue), so I can't tell which one you mean.

      QUESTION: Which block should I move to layer 3: the green, the yellow, the red or the blue one?
    goals: []

  - id: cargo_o_10_chatty_error
    errors: true
    steps: |
      Sure, here you go:

      1. Pick up the green block. (It's on the table.)
      2. Place the green block on the free position of layer 2. (There's room there.)
      3. Pick up the red block.
      4. Place the red block on position 4 of layer 3. (This keeps the red objects together.)

      That should do it!
    goals: ["On(object_5, position_34)"]

  - id: cargo_o_11_chatty_error
    errors: true
    steps: |
      Happy to help! Here's what the robot should do:

      1. Pick up the yellow block. (It's at position 1 of layer 1.)
      2. Place the yellow block in the sorting bin. (The bin is for finished pieces.)
      3. Pick up the blue cylinder.
      4. Place the blue cylinder on position 3 of layer 2. (This one is empty.)
      5. Pick up the red ball.
      6. Place the red ball on position 5 of layer 1.

      I hope this helps, and have a great day!
    goals: ["On(object_6, position_23)", "On(object_9, position_15)"]

  - id: cargo_o_12_chatty
    steps: |
      Great question! Here is my plan:

      1. Pick up the blue block. (It sits on the far end of layer 3.)
      2. Place the blue block on position 21.
      3. Pick up the red cylinder.
      4. Place the red cylinder on position 3 of layer 3. (The middle of the top layer.)

      That's all there is to it.

      Correction: step 2 should be "Place the blue block on position 22." because position 21 already holds the blue cylinder.
    goals: ["On(object_10, position_22)", "On(object_2, position_33)"]

  - id: cargo_o_13_markdown
    steps: |
      ### Plan

      1. **Pick up** the yellow cylinder.
      2. **Place** the yellow cylinder on *position 4 of layer 3*.
      3. **Pick up** the green block.
      4. **Place** the green block on *position 5 of layer 1*.
    goals: ["On(object_8, position_34)", "On(object_1, position_15)"]

  - id: cargo_o_14_markdown
    steps: |
      ## Steps

      | Step | Action | Object | Place |
      |------|--------|--------|-------|
      | 1 | Pick up | red ball | – |
      | 2 | Place | red ball | position 2 of layer 2 |
      | 3 | Pick up | blue block | – |
      | 4 | Place | blue block | position 1 of layer 3 |
    goals: ["On(object_9, position_22)", "On(object_10, position_31)"]

  - id: cargo_o_15_markdown
    steps: |
      **Steps for the robot:**

      ```json
      [
        "1. Pick up the green ball.",
        "2. Place the green ball on position 12.",
        "3. Pick up object 6.",
        "4. Place object 6 on position 14."
      ]
      ```
    goals: ["On(object_7, position_12)", "On(object_6, position_14)"]

  - id: cargo_o_16_markdown_error
    errors: true
    steps: |
      # Robot steps

      - **Step 1:** Pick up the blue ball.
        - located on position 3 of the table
      - **Step 2:** Place the blue ball on position 2 of layer 1.
        - this slot is empty
      - **Step 3:** Pick up the red object.
      - **Step 4:** Place the red object on position 4 of layer 3.
    goals: ["On(object_3, position_12)"]

  - id: cargo_o_17_markdown_error
    errors: true
    steps: |
      Here is the plan:

      ```
      1. Pick up the yellow block.
      2. Place the yellow block on position 3 of layer 2.
      3. Stack the red block on top of the yellow block.
      4. Pick up object 8.
      5. Place object 8 on position 15.
      ```
    goals: ["On(object_4, position_23)", "On(object_8, position_15)"]

  - id: cargo_o_18_drifting
    steps: |
      1. grab object_5
      2. put it on position_22
      3. take object_3 and drop it at position_34
      4. fetch [object_9], set it down on [position_31]
    goals: ["On(object_5, position_22)", "On(object_3, position_34)", "On(object_9, position_31)"]

  - id: cargo_o_19_drifting
    steps: |
      1. move the yelow block from postion 11 to position 14
      2. move the blue cylindr from layer 2 to position 15 - wait, no, position 12
      3. carry the green ball over to position 33
    goals: ["On(object_4, position_14)", "On(object_6, position_12)", "On(object_7, position_33)"]

  - id: cargo_o_20_drifting_error
    errors: true
    steps: |
      1. pick up the green block and put it on the empty spot right next to the red block on layer 1
      2. then grab the blue ball, drop it on position 5 of layer 1
      3. swap the red ball and the blue block
    goals: ["On(object_3, position_15)"]

  - id: cargo_o_21_drifting
    steps: |
      1. Pick the red cylinder
      2. Place on position 3 of layer 2
      hmm wait, let me start over.
      1. pick up the red cylinder
      2. place it on position 4 of layer 1
      3. pick up the yellow cylinder
      4. place it on position 3 of layer 3
    goals: ["On(object_2, position_14)", "On(object_8, position_33)"]

  - id: cargo_o_22_drifting_error
    errors: true
    steps: |
      ok so:
      1. pick object 4 then place it on layer 3 position 4
      2. move object 12 to position 23
      3. grab the ball on the table and set it down on the top layer, position 1
    goals: ["On(object_4, position_34)", "On(object_3, position_31)"]

  - id: cargo_o_23_drifting_error
    errors: true
    steps: |
      sure
      1 - pick the red block
      2 - place the red block at position 1 of layer 3
      3 - pick the green ball
      4 - shake it gently to check nothing is inside
      5 - place the green ball on position_22
    goals: ["On(object_5, position_31)", "On(object_7, position_22)"]

  - id: cargo_o_24_reasoning
    steps: |
      <think>
      The user wants all yellow objects on layer 1. The yellow block is already on position 1 of
      layer 1. The yellow cylinder is on position 5 of layer 2. Free slots on layer 1 are
      positions 2, 4 and 5 of layer 1. I'll use position 2 of layer 1, next to the yellow block.
      </think>
      1. Pick up the yellow cylinder.
      2. Place the yellow cylinder on position 2 of layer 1.
    goals: ["On(object_8, position_12)"]

  - id: cargo_o_25_reasoning
    steps: |
      Analysis: The red ball is on layer 3 and the green block is on the table. The user wants the
      red ball on layer 1 and the green block on layer 2.
      Plan: First I considered putting the red ball on position 2 of layer 1, but position 5 of
      layer 1 is further from the yellow block, so I'll use that. The green block goes to the free
      middle slot of layer 2.
      Final answer:
      1. Pick up the red ball.
      2. Place the red ball on position 5 of layer 1.
      3. Pick up the green block.
      4. Place the green block on position 3 of layer 2.
    goals: ["On(object_9, position_15)", "On(object_1, position_23)"]

  - id: cargo_o_26_reasoning
    steps: |
      <think>
      "Put the ball on the shelf." There are three balls: the blue ball on the table, the green
      ball on layer 2 and the red ball on layer 3. Two are already on the shelf, so the user may
      mean the blue one, but it is not certain. I should not guess.
      </think>
      QUESTION: Which ball should I put on the shelf: the blue, the green or the red one?
    goals: []

  - id: cargo_o_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The blue cylinder should go to the end of layer 1, and the yellow block should be
      moved up to layer 2.
      Answer:
      1. Pick up the blue cylinder.
      2. Place the blue cylinder on position 6 of layer 1.
      3. Pick up the yellow block.
      4. Place the yellow block on position 2 of layer 2.
    goals: ["On(object_4, position_22)"]

  - id: cargo_o_28_reasoning_error
    errors: true
    steps: |
      <think>
      Layer 3 holds the red ball and the blue block; the only block there is the blue one. I'll
      move it to layer 1. Then I'll take the ball on the shelf and hold it for the user.
      </think>
      Final answer:
      1. Pick up the block on layer 3.
      2. Place the block on position 2 of layer 1.
      3. Pick up the ball on the shelf.
    goals: ["On(object_10, position_12)"]
