scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_aa_01_terse
    steps: |
      1. Pick up the red block.
      2. Place the red block on position 3 of layer 3.
      3. Pick up the blue ball.
      4. Place the blue ball on position 2 of layer 2.
    goals: ["On(object_5, position_33)", "On(object_3, position_22)"]

  - id: cargo_aa_02_terse
    steps: |
      1. Pick up object 4.
      2. Place object 4 on position 22.
      3. Pick up object 7.
      4. Place object 7 on position 31.
    goals: ["On(object_4, position_22)", "On(object_7, position_31)"]

  - id: cargo_aa_03_terse_error
    errors: true
    steps: |
      1. Pick up the green cylinder.
      2. Place the green cylinder on position 4 of layer 1.
      3. Pick up the yellow cylinder.
      4. Place the yellow cylinder on position 4 of layer 1.
    goals: ["On(object_8, position_14)"]

  - id: cargo_aa_04_terse
    steps: |
      1. Pick up the green block.
      2. Place the green block on position 5 of layer 1.
      3. Pick up the red ball.
    goals: ["On(object_1, position_15)", "Holding(object_9)"]

  - id: cargo_aa_05_terse_error
    errors: true
    steps: |
      1. Pick up the blue cylinder.
      2. Place the blue cylinder on position 6 of layer 2.
      3. Pick up the red cylinder.
      4. Place the red cylinder on position 4 of layer 3.
    goals: ["On(object_2, position_34)"]

  - id: cargo_aa_06_terse
    steps: |
      1. Pick up object 2.
      2. Place object 2 on position 12.
      3. Pick up object 1.
      4. Place object 1 on position 2.
      5. Pick up object 2.
      6. Place object 2 on position 1.
    goals: ["On(object_1, position_2)", "On(object_2, position_1)"]

  - id: cargo_aa_07_chatty
    steps: |
      Sure! Here's a plan to sort the cylinders onto the top layer of the shelf:

      1. Pick up the red cylinder. (It's on position 2 of the table.)
      2. Place the red cylinder on position 1 of layer 3. (This slot is free.)
      3. Pick up the yellow cylinder. (It's on layer 2, at the far end.)
      4. Place the yellow cylinder on position 3 of layer 3. (Right next to the red ball.)

      Let me know if you'd like me to move the blue cylinder too!
    goals: ["On(object_2, position_31)", "On(object_8, position_33)"]

  - id: cargo_aa_08_chatty
    steps: |
      Here is the plan to put the balls on layer 1:

      1. Pick up the green ball. (from layer 2)
      2. Place the green ball on position 2 of layer 1.
      3. Pick up the blue ball. (from the table)
      4. Place the blue ball on position 4 of layer 1.

      That leaves the red ball where it is, as requested.

      Correction: step 4 should be "Place the blue ball on position 5 of layer 1."
    goals: ["On(object_7, position_12)", "On(object_3, position_15)"]

  - id: cargo_aa_09_chatty
    steps: |
      I'd be happy to help, but the request is a bit unclear: there are four blocks on the map
      (green, yellow, red and blue), and I don't know which one you want moved.

      QUESTION: Which block should I move to layer 3: the green, the yellow, the red or the blue one?
    goals: []

  - id: cargo_aa_10_chatty_error
    errors: true
    steps: |
      Okay, here's how I'd tidy up the shelf:

      1. Pick up the yellow block. (It's on layer 1.)
      2. Place the yellow block on position 3 of layer 2. (the middle of layer 2)
      3. Pick up the cylinder. (any of them will do)
      4. Place the cylinder on position 4 of layer 3.

      That should do it, the shelf will look much tidier!
    goals: ["On(object_4, position_23)"]

  - id: cargo_aa_11_chatty_error
    errors: true
    steps: |
      Sure thing! To bring the blue block down from the top layer and fill its slot:

      1. Pick up the blue block. (top layer, far right)
      2. Place the blue block on position 2 of layer 1. (a free slot)
      3. Wipe down position 5 of layer 3. (it's probably dusty)
      4. Pick up the yellow cylinder.
      5. Place the yellow cylinder on position 5 of layer 3.

      Hope this helps! Let me know if you need anything else.
    goals: ["On(object_10, position_12)", "On(object_8, position_35)"]

  - id: cargo_aa_12_chatty
    steps: |
      Of course! Here's the sequence to move those two items to the shelf:

      1. Pick up the red ball. (It's on layer 3.)
      2. Place the red ball on position 3 of layer 3.
      3. Pick up the green block. [the one on the table]
      4. Place the green block on position 2 of layer 2.

      All done, the red ball and the green block end up on the shelf.

      Correction: step 2 should be "Place the red ball on position 4 of layer 3."
    goals: ["On(object_9, position_34)", "On(object_1, position_22)"]

  - id: cargo_aa_13_markdown
    steps: |
      ### Plan: move the balls to layer 3

      1. **Pick up** the *green ball*.
      2. **Place** the green ball on **position 1 of layer 3**.
      3. **Pick up** the *blue ball*.
      4. **Place** the blue ball on **position 3 of layer 3**.
    goals: ["On(object_7, position_31)", "On(object_3, position_33)"]

  - id: cargo_aa_14_markdown
    steps: |
      ## Steps

      | Step | Action  | Object        | Target                |
      |------|---------|---------------|-----------------------|
      | 1    | Pick up | yellow block  | -                     |
      | 2    | Place   | yellow block  | position 4 of layer 1 |
      | 3    | Pick up | blue cylinder | -                     |
      | 4    | Place   | blue cylinder | position 2 of layer 2 |
    goals: ["On(object_4, position_14)", "On(object_6, position_22)"]

  - id: cargo_aa_15_markdown
    steps: |
      **Plan**

      ```json
      ["Pick up object 9.", "Place object 9 on position 14.", "Pick up object 1.", "Place object 1 on position 23."]
      ```
    goals: ["On(object_9, position_14)", "On(object_1, position_23)"]

  - id: cargo_aa_16_markdown_error
    errors: true
    steps: |
      ## Steps

      - **Cylinders**
        - 1. Pick up the red cylinder.
        - 2. Place the red cylinder on position 5 of layer 1.
      - **Blocks**
        - 3. Pick up the blue block.
        - 4. Place the blue block on layer 4.
    goals: ["On(object_2, position_15)"]

  - id: cargo_aa_17_markdown_error
    errors: true
    steps: |
      Here are the steps:

      ```
      1. Pick up the yellow ball.
      2. Place the yellow ball on position 2 of layer 1.
      3. Pick up the red block.
      4. Place the red block on position 3 of layer 2.
      ```
    goals: ["On(object_5, position_23)"]

  - id: cargo_aa_18_drifting
    steps: |
      1) grab object_5
      2) put it on position_14
      3) take object_6 and drop it at position_34
    goals: ["On(object_5, position_14)", "On(object_6, position_34)"]

  - id: cargo_aa_19_drifting
    steps: |
      1. move the yelow cylinder from position 5 of layer 2 to position 2 of layer 2
      2. then move the red bal from layer 3 to position 1 of layer 3
    goals: ["On(object_8, position_22)", "On(object_9, position_31)"]

  - id: cargo_aa_20_drifting_error
    errors: true
    steps: |
      1. Pick up the green block [object_1] and place it on position 12.
      2. Pick up the green ball (object_7), set it down on position 15.
      3. fetch the orange block
      4. put the orange block on position 33
    goals: ["On(object_1, position_12)", "On(object_7, position_15)"]

  - id: cargo_aa_21_drifting_error
    errors: true
    steps: |
      1. take the blue block from the top layer
      2. set it down on the free slot next to the red ball
      3. pick up the red cylinder, no wait, the blue cylinder
      4. put it on position 3 of layer 2
    goals: ["On(object_6, position_23)"]

  - id: cargo_aa_22_drifting
    steps: |
      1. Pick up the red block
      2. Place the
      Sorry, let me restart.
      1. Pick up the red block.
      2. Place the red block on position 4 of layer 3.
      3. Pick up the green block.
      4. Place the green block on position 3 of layer 3.
    goals: ["On(object_5, position_34)", "On(object_1, position_33)"]

  - id: cargo_aa_23_drifting_error
    errors: true
    steps: |
      1. grab the yellow block and carry it over to position 15
      2. now stack the blue ball on top of the yellow block
      3. bring the red cylinder to position 31
    goals: ["On(object_4, position_15)", "On(object_2, position_31)"]

  - id: cargo_aa_24_reasoning
    steps: |
      <think>
      The user wants the red items on layer 2. The red block is on position 3 of layer 1, the red
      cylinder is on position 2 of the table, and the red ball is on position 2 of layer 3. Free
      slots on layer 2 are position 2 and position 3 of layer 2, so only two of them fit. I'll move
      the red block and the red cylinder.
      </think>
      1. Pick up the red block.
      2. Place the red block on position 2 of layer 2.
      3. Pick up the red cylinder.
      4. Place the red cylinder on position 3 of layer 2.
    goals: ["On(object_5, position_22)", "On(object_2, position_23)"]

  - id: cargo_aa_25_reasoning
    steps: |
      Analysis: The user wants the robot to hold the blue ball, but first the green block should be
      cleared off the table onto the shelf.
      Plan: move the green block to position 4 of layer 1, then pick up the blue ball and keep it.
      Final answer:
      1. Pick up the green block.
      2. Place the green block on position 4 of layer 1.
      3. Pick up the blue ball.
    goals: ["On(object_1, position_14)", "Holding(object_3)"]

  - id: cargo_aa_26_reasoning
    steps: |
      <think>
      "Put the ball away." There are three balls: the blue ball on position 3 of the table, the
      green ball on position 4 of layer 2 and the red ball on position 2 of layer 3. The request
      does not say which one, and "away" does not say where either, but the object is the first
      thing to settle.
      </think>
      QUESTION: Which ball do you want me to put away: the blue, the green or the red one?
    goals: []

  - id: cargo_aa_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The yellow cylinder is on position 5 of layer 2 and should go down to the table.
      The blue cylinder then goes to the top layer.
      Answer:
      1. Pick up the yellow cylinder.
      2. Place the yellow cylinder on position 4.
      3. Pick up the blue cylinder.
      4. Place the blue cylinder on position 1 of layer 3.
    goals: ["On(object_6, position_31)"]

  - id: cargo_aa_28_reasoning_error
    errors: true
    steps: |
      <think>
      First I should check what is on layer 2, then move the green block to layer 1 and grab a
      cylinder from layer 2.
      </think>
      Final answer:
      1. Scan layer 2 with the camera.
      2. Pick up the green block.
      3. Place the green block on position 5 of layer 1.
      4. Pick up the cylinder on layer 2.
    goals: ["On(object_1, position_15)"]
