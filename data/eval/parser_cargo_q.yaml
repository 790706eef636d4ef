scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_q_01_terse
    steps: |
      1. Pick up the red block.
      2. Place the red block on position 2 of layer 2.
      3. Pick up the blue ball.
      4. Place the blue ball on position 4 of layer 1.
    goals: ["On(object_5, position_22)", "On(object_3, position_14)"]

  - id: cargo_q_02_terse_error
    errors: true
    steps: |
      1. Pick up object 4.
      2. Place object 4 on position 12.
      3. Rotate object 6.
      4. Pick up object 8.
      5. Place object 8 on position 31.
    goals: ["On(object_4, position_12)", "On(object_8, position_31)"]

  - id: cargo_q_03_terse
    steps: |
      1. Pick up the green ball.
      2. Place it on position 3 of layer 3.
      3. Pick up the yellow cylinder.
    goals: ["On(object_7, position_33)", "Holding(object_8)"]

  - id: cargo_q_04_terse
    steps: |
      1. Pick up object 9.
      2. Place object 9 on position 15.
      3. Pick up object 2.
      4. Place object 2 on position 34.
      5. Pick up object 9.
      6. Place object 9 on position 23.
    goals: ["On(object_2, position_34)", "On(object_9, position_23)"]

  - id: cargo_q_05_terse_error
    errors: true
    steps: |
      1. Pick up the blue cylinder.
      2. Place it on position 1 of layer 3.
      3. Pick up the purple cube.
    goals: ["On(object_6, position_31)"]

  - id: cargo_q_06_terse
    steps: |
      1. Pick up the green block.
      2. Place the green block on position 5 of layer 1.
      3. Pick up the blue block.
      4. Place the blue block on position 1.
    goals: ["On(object_1, position_15)", "On(object_10, position_1)"]

  - id: cargo_q_07_chatty
    steps: |
      Sure! Here's how the robot can gather the balls on the top layer:

      1. Pick up the red ball. (It's already on layer 3, at position 2.)
      2. Place it on position 3 of layer 3.
      3. Pick up the blue ball. (this one is still on the table)
      4. Place it on position 4 of layer 3.
      5. Pick up the green ball.
      6. Place it on position 1 of layer 3. (the leftmost free spot)

      That should get all three balls together on the top layer. Let me know if you'd like a different order!
    goals: ["On(object_9, position_33)", "On(object_3, position_34)", "On(object_7, position_31)"]

  - id: cargo_q_08_chatty_error
    errors: true
    steps: |
      Of course. Here is the plan:

      1. Pick up the yellow block. [it sits on position 1 of layer 1]
      2. Place it on position 3 of layer 2.
      3. Pick up the red cylinder. [from the middle of the table]
      4. Place it on position 2 of layer 1.
      5. Pick up the green one.

      Hope this helps!

      Correction: step 4 should be "Place it on position 4 of layer 1".
    goals: ["On(object_4, position_23)", "On(object_2, position_14)"]

  - id: cargo_q_09_chatty
    steps: |
      Happy to help! Before I plan this I need one detail, because there are four blocks on the map (a green, a yellow, a red and a blue one).

      QUESTION: Which block should I move to position 3 of layer 2?
    goals: []

  - id: cargo_q_10_chatty
    steps: |
      Here you go, two of the cylinders moved up to layer 2:

      1. Pick up the red cylinder. (from position 2 on the table)
      2. Place it on position 2 of layer 2.
      3. Pick up the yellow cylinder.
      4. Place it on position 4 of layer 2.

      Everything else stays where it is. Have a great day!

      Correction: step 4 should be "Place it on position 3 of layer 2", because position 4 of layer 2 is taken by the green ball.
    goals: ["On(object_2, position_22)", "On(object_8, position_23)"]

  - id: cargo_q_11_chatty_error
    errors: true
    steps: |
      Great question! To tidy up the table, the arm should do this:

      1. Pick up the green block. (it's at position 1)
      2. Place it on position 4 of layer 3.
      3. Pick up the blue ball.
      4. Place it on position 3 of layer 3.
      5. Pick up the orange cone. (it should be next to the ball)

      That clears most of the table; the red cylinder can stay at position 2.
    goals: ["On(object_1, position_34)", "On(object_3, position_33)"]

  - id: cargo_q_12_chatty
    steps: |
      No problem! Here's the sequence to swap the blue and the yellow block:

      1. Pick up the blue block. (it's the one at position 5 of layer 3)
      2. Place it on position 2 of layer 1. [a free slot right next to the yellow block]
      3. Pick up the yellow block.
      4. Place it on position 5 of layer 3. [where the blue block was]

      Done, the two blocks have traded layers. 😊
    goals: ["On(object_10, position_12)", "On(object_4, position_35)"]

  - id: cargo_q_13_markdown
    steps: |
      ## Plan

      **1.** Pick up the **red ball**.
      **2.** Place it on **position 2 of layer 1**.
      **3.** Pick up the **green block**.
      **4.** Place it on **position 5 of layer 1**.
    goals: ["On(object_9, position_12)", "On(object_1, position_15)"]

  - id: cargo_q_14_markdown_error
    errors: true
    steps: |
      ### Steps

      | # | Action |
      |---|--------|
      | 1 | Pick up the yellow cylinder |
      | 2 | Place it on position 2 of layer 2 |
      | 3 | Pick up the blue cylinder |
      | 4 | Place it on position 4 of layer 1 |
      | 5 | Pick up the ball |
    goals: ["On(object_8, position_22)", "On(object_6, position_14)"]

  - id: cargo_q_15_markdown
    steps: |
      Here are the steps as a JSON array:

      ```json
      [
        "Pick up object 7.",
        "Place object 7 on position 12.",
        "Pick up object 3.",
        "Place object 3 on position 24."
      ]
      ```
    goals: ["On(object_7, position_12)", "On(object_3, position_24)"]

  - id: cargo_q_16_markdown_error
    errors: true
    steps: |
      # Sorting plan

      - **Cylinders**
        - 1. Pick up the blue cylinder.
        - 2. Place it on position 3 of layer 3.
      - **Blocks**
        - 3. Pick up the red block.
        - 4. Place it on position 4 of layer 3.
      - **Finish**
        - 5. Open the drawer under the table.
    goals: ["On(object_6, position_33)", "On(object_5, position_34)"]

  - id: cargo_q_17_markdown
    steps: |
      ```
      1. Pick up the yellow block.
      2. Place the yellow block on position 4 of layer 1.
      3. Pick up the red block.
      4. Place the red block on position 1 of layer 1.
      5. Pick up the green ball.
      ```
    goals: ["On(object_4, position_14)", "On(object_5, position_11)", "Holding(object_7)"]

  - id: cargo_q_18_drifting_error
    errors: true
    steps: |
      1. grab object_5 and put it on position_14
      2. take [object_9] -> position_22
      3. push object_2 off the table
    goals: ["On(object_5, position_14)", "On(object_9, position_22)"]

  - id: cargo_q_19_drifting
    steps: |
      1. grab the red block and drop it on position 15
      2. fetch the yelow cylinder
      3. set it down where the red block was
      4. then take the red ball from the top layer and put it on position 12
    goals: ["On(object_5, position_15)", "On(object_8, position_13)", "On(object_9, position_12)"]

  - id: cargo_q_20_drifting_error
    errors: true
    steps: |
      1. Pick up the green block
      2. Place on position 22
      wait, let me restart.
      1. pick up the green block
      2. place it on position 23
      3. pick the blue ball, place it on position 22
      4. pick up the white block
    goals: ["On(object_1, position_23)", "On(object_3, position_22)"]

  - id: cargo_q_21_drifting
    steps: |
      1. pick up the blue block [object_10]
      2. place it on position 33.. no sorry, position 34
      3. pick up the green block [object_1]
      4. put it on position 33
      both blocks now on the top layer
    goals: ["On(object_10, position_34)", "On(object_1, position_33)"]

  - id: cargo_q_22_drifting_error
    errors: true
    steps: |
      1. Move the yellow block from position 11 to position 12.
      2. Move the blue cylinder from layer 2 to layer 1, position 5.
      3. Move the red one to position 31.
    goals: ["On(object_4, position_12)", "On(object_6, position_15)"]

  - id: cargo_q_23_drifting
    steps: |
      ok so:
      1) take object 5 off layer 1 and carry it up to the top layer, 4th position
      2) take object 2 (the red cylinder) and drop it in the middle slot of layer 1
      3) and finally pick up the blu ball
    goals: ["On(object_5, position_34)", "On(object_2, position_13)", "Holding(object_3)"]

  - id: cargo_q_24_reasoning
    steps: |
      <think>
      The user wants all red objects on layer 3. Red objects: the red cylinder (object 2, position 2 on the table), the red block (object 5, position 3 of layer 1) and the red ball (object 9, already on layer 3). Free slots on layer 3: positions 1, 3 and 4. So the red cylinder goes to position 1 of layer 3 and the red block to position 3 of layer 3.
      </think>
      1. Pick up the red cylinder.
      2. Place it on position 1 of layer 3.
      3. Pick up the red block.
      4. Place it on position 3 of layer 3.
    goals: ["On(object_2, position_31)", "On(object_5, position_33)"]

  - id: cargo_q_25_reasoning_error
    errors: true
    steps: |
      Analysis: The blue ball is on the table at position 3 and has to go to the shelf; position 2 of layer 2 is free. The yellow block should go next to it, and its code should be checked first.

      Final answer:
      1. Pick up the blue ball.
      2. Place it on position 2 of layer 2.
      3. Scan the barcode of the yellow block.
      4. Pick up the yellow block.
      5. Place it on position 3 of layer 2.
    goals: ["On(object_3, position_22)", "On(object_4, position_23)"]

  - id: cargo_q_26_reasoning
    steps: |
      <think>
      The user says "put the cylinder on the top layer". There are three cylinders: a red one, a blue one and a yellow one. Nothing in the request says which one, so I should not guess.
      </think>
      QUESTION: Which cylinder do you want on layer 3: the red, the blue or the yellow one?
    goals: []

  - id: cargo_q_27_reasoning_error
    errors: true
    steps: |
      <think>
      Draft:
      1. Pick up the green block.
      2. Place it on position 1 of layer 2.
      Position 1 of layer 2 holds the blue cylinder, so use position 5 of layer 1 instead.
      </think>
      Plan: move the green block to the shelf, open the parts box, then move the blue cylinder down to layer 1.

      Final answer:
      1. Pick up the green block.
      2. Place it on position 5 of layer 1.
      3. Open the parts box.
      4. Pick up the blue cylinder.
      5. Place it on position 2 of layer 1.
    goals: ["On(object_1, position_15)", "On(object_6, position_12)"]

  - id: cargo_q_28_reasoning
    steps: |
      Reasoning: The request is to clear the table. The table holds the green block (position 1), the red cylinder (position 2) and the blue ball (position 3). Free slots on layer 1 are position 12, position 14 and position 15, so everything can go to layer 1.

      Answer:
      1. Pick up object 1.
      2. Place object 1 on position 12.
      3. Pick up object 2.
      4. Place object 2 on position 14.
      5. Pick up object 3.
      6. Place object 3 on position 15.
    goals: ["On(object_1, position_12)", "On(object_2, position_14)", "On(object_3, position_15)"]
