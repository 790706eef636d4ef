scene: scenes/cargo_sorting.xml
lists:
  # ---------------------------------------------------------------- terse
  - id: cargo_ab_01_terse
    steps: |
      1. Pick up the red block.
      2. Place it on position 3 of layer 3.
      3. Pick up the blue ball.
      4. Place it on position 2 of layer 1.
    goals: ["On(object_5, position_33)", "On(object_3, position_12)"]

  - id: cargo_ab_02_terse
    steps: |
      1. Pick up object 7.
      2. Place it on position 22.
      3. Pick up object 2.
      4. Place it on position 14.
      5. Pick up object 9.
    goals: ["On(object_7, position_22)", "On(object_2, position_14)", "Holding(object_9)"]

  - id: cargo_ab_03_terse_error
    errors: true
    steps: |
      1. Pick up the yellow cylinder.
      2. Place it on position 4 of layer 1.
      3. Pick up the orange ball.
      4. Place the orange ball on position 5 of layer 1.
    goals: ["On(object_8, position_14)"]

  - id: cargo_ab_04_terse
    steps: |
      1. Pick up the green block.
      2. Place it on position 3 of layer 2.
      3. Pick up the red cylinder.
      4. Place it on position 1.
      5. Pick up the green block.
      6. Place it on position 4 of layer 3.
    goals: ["On(object_2, position_1)", "On(object_1, position_34)"]

  - id: cargo_ab_05_terse_error
    errors: true
    steps: |
      1. Pick up the blue cylinder.
      2. Place it on position 1 of layer 3.
      3. Push the blue block to the left.
      4. Pick up the green ball.
      5. Place it on position 2 of layer 2.
    goals: ["On(object_6, position_31)", "On(object_7, position_22)"]

  - id: cargo_ab_06_terse
    steps: |
      1. Pick up object 10.
      2. Place it on layer 1.
      3. Pick up the yellow block.
      4. Place it on position 23.
    goals: ["On(object_10, layer_1)", "On(object_4, position_23)"]

  # ---------------------------------------------------------------- chatty
  - id: cargo_ab_07_chatty
    steps: |
      Sure! Here's how the robot can gather the balls on the top layer:

      1. Pick up the blue ball. (It's sitting on position 3 of the table.)
      2. Place it on position 1 of layer 3.
      3. Pick up the green ball. (This one is on layer 2.)
      4. Place it on position 3 of layer 3.

      That leaves all three balls together on layer 3. Let me know if you need anything else!
    goals: ["On(object_3, position_31)", "On(object_7, position_33)"]

  - id: cargo_ab_08_chatty
    steps: |
      Of course, here are the steps to line up the cylinders:

      1. Pick up the yellow cylinder.
      2. Place it on position 2 of layer 1.
      3. Pick up the blue cylinder.
      4. Place it on position 4 of layer 1.
      5. Pick up the red cylinder.
      6. Place it on position 5 of layer 1.

      Correction: step 4 should be "Place it on position 3 of layer 2", since the blue cylinder is meant to stay on layer 2.
    goals: ["On(object_8, position_12)", "On(object_6, position_23)", "On(object_2, position_15)"]

  - id: cargo_ab_09_chatty
    steps: |
      Happy to help with that! Before I write any steps, there's one thing I can't tell from the request: there are four blocks on the table and the shelf, and you only said "move the block to the top layer".

      QUESTION: Which block should I move to layer 3: the green, the yellow, the red or the blue one?
    goals: []

  - id: cargo_ab_10_chatty_error
    errors: true
    steps: |
      Great, here's a plan (the arm can reach everything from where it stands):

      1. Pick up the red ball. (top layer, position 2)
      2. Place it on position 6 of layer 3. (the rightmost spot)
      3. Pick up the yellow block. (bottom layer)
      4. Place it on position 2 of layer 2. (middle layer, free)

      Hope this helps, happy sorting!
    goals: ["On(object_4, position_22)"]

  - id: cargo_ab_11_chatty_error
    errors: true
    steps: |
      Sure thing! I'll tidy the table first and then deal with the red one.

      1. Pick up the green block. [on position 1]
      2. Place it on position 4 of layer 1. [free spot]
      3. Pick up the red one. [the one you mentioned earlier]
      4. Place the red one on position 1. [now empty]

      Let me know if the red one should go somewhere else.
    goals: ["On(object_1, position_14)"]

  - id: cargo_ab_12_chatty
    steps: |
      Here you go! I've kept it to the allowed actions only.

      1. Pick up object 4 (the yellow block).
      2. Place it on position 15 (far end of layer 1).
      3. Pick up object 8 (the yellow cylinder).
      4. Place it on position 12 (next to where the yellow block used to be).

      Both yellow items will end up on layer 1. Anything else I can do?
    goals: ["On(object_4, position_15)", "On(object_8, position_12)"]

  # ---------------------------------------------------------------- markdown
  - id: cargo_ab_13_markdown
    steps: |
      ## Plan: move the red objects to layer 1

      ### Red ball
      1. **Pick up** the red ball.
      2. **Place** it on **position 2 of layer 1**.

      ### Red cylinder
      3. **Pick up** the red cylinder.
      4. **Place** it on **position 4 of layer 1**.
    goals: ["On(object_9, position_12)", "On(object_2, position_14)"]

  - id: cargo_ab_14_markdown
    steps: |
      | Step | Action  | Object        | Place                 |
      |------|---------|---------------|-----------------------|
      | 1    | Pick up | green ball    | –                     |
      | 2    | Place   | green ball    | position 3 of layer 3 |
      | 3    | Pick up | blue cylinder | –                     |
      | 4    | Place   | blue cylinder | position 2 of layer 2 |
    goals: ["On(object_7, position_33)", "On(object_6, position_22)"]

  - id: cargo_ab_15_markdown_error
    errors: true
    steps: |
      Here are the steps as a JSON array:

      ```json
      [
        "1. Pick up the yellow block.",
        "2. Place it on position 5 of layer 1.",
        "3. Pick up the blue block.",
        "4. Place it on the position next to the red ball."
      ]
      ```
    goals: ["On(object_4, position_15)"]

  - id: cargo_ab_16_markdown_error
    errors: true
    steps: |
      **Steps**

      ```
      1. Pick up the red cylinder.
      2. Place it on position 4 of layer 3.
      3. Scan layer 2 with the camera.
      4. Pick up object 6.
      5. Place it on position 5 of layer 1.
      ```
    goals: ["On(object_2, position_34)", "On(object_6, position_15)"]

  - id: cargo_ab_17_markdown
    steps: |
      # Sorting plan

      - **Step 1:** Pick up the blue ball.
        - it is on position 3 of the table
      - **Step 2:** Place it on position 3 of layer 2.
      - **Step 3:** Pick up the yellow cylinder.
        - from position 5 of layer 2
      - **Step 4:** Place it on position 3.
        - position 3 was freed in step 1
    goals: ["On(object_3, position_23)", "On(object_8, position_3)"]

  # ---------------------------------------------------------------- drifting
  - id: cargo_ab_18_drifting
    steps: |
      1. grab object_5
      2. put it on [position_34]
      3. take object_3 and drop it on position_22
    goals: ["On(object_5, position_34)", "On(object_3, position_22)"]

  - id: cargo_ab_19_drifting
    steps: |
      1. Pick up the green ball and set it down on the top layer, first position.
      2. Then do the same with the red block: put it on the middle layer at position 3.
    goals: ["On(object_7, position_31)", "On(object_5, position_23)"]

  - id: cargo_ab_20_drifting_error
    errors: true
    steps: |
      1. grab the ball from the table and move it to position 12
      2. fetch the cylinder n drop it on position 31
      3. take object 1 to position 15
    goals: ["On(object_3, position_12)", "On(object_1, position_15)"]

  - id: cargo_ab_21_drifting_error
    errors: true
    steps: |
      1) pick up yelow block
      2) place it on positon 4 of layer 3
      3) pick the white cube and put it on position 14
      4) pick up the blue block, place it onto position 1 of layer 3
    goals: ["On(object_4, position_34)", "On(object_10, position_31)"]

  - id: cargo_ab_22_drifting_error
    errors: true
    steps: |
      1. Take the red cylinder from position 2 and put it on layer 2, position 3 - no wait, position 2.
      2. move the yellow cylinder from position 25 to the bin
      3. Bring the red ball to position 33 and set it down.
    goals: ["On(object_2, position_22)", "On(object_9, position_33)"]

  - id: cargo_ab_23_drifting
    steps: |
      1. pick up the blue cylinder
      2. put it on position 12
      oops let me start over, the blue cylinder should go on layer 3:
      1. pick up the blue cylinder
      2. put it in the free spot next to the blue block
      3. pick up the yellow cylinder
      4. put it on position 33
      now both cylinders r on layer 3
    goals: ["On(object_6, position_34)", "On(object_8, position_33)"]

  # ---------------------------------------------------------------- reasoning
  - id: cargo_ab_24_reasoning
    steps: |
      <think>
      The user wants all the blocks on layer 1. Layer 1 has the yellow block on position 1 and the red block on position 3, so positions 2, 4 and 5 are free. The green block is on the table (position 1) and the blue block is on layer 3 (position 5).
      Draft:
      1. Pick up the green block.
      2. Place it on position 5 of layer 1.
      Hmm, better to keep position 5 free at the end. Use positions 2 and 4 instead.
      </think>
      1. Pick up the green block.
      2. Place it on position 2 of layer 1.
      3. Pick up the blue block.
      4. Place it on position 4 of layer 1.
    goals: ["On(object_1, position_12)", "On(object_10, position_14)"]

  - id: cargo_ab_25_reasoning
    steps: |
      Analysis: The request is to clear the table. The table holds the green block (position 1), the red cylinder (position 2) and the blue ball (position 3). Free positions on the shelf: 12, 14, 15, 22, 23, 31, 33, 34.
      Plan: put each table object on layer 2 or layer 3. My first idea was position 12 for the ball, but layer 1 should stay free for the next delivery.
      Answer:
      1. Pick up the green block.
      2. Place it on position 22.
      3. Pick up the red cylinder.
      4. Place it on position 23.
      5. Pick up the blue ball.
      6. Place it on position 31.
    goals: ["On(object_1, position_22)", "On(object_2, position_23)", "On(object_3, position_31)"]

  - id: cargo_ab_26_reasoning
    steps: |
      <think>
      The user says "put the ball next to the other one". There are three balls: the blue ball on the table, the green ball on layer 2 and the red ball on layer 3. "The other one" could be any of them, so I cannot tell which ball to move. I should ask.
      </think>
      QUESTION: Which ball do you want me to move: the blue ball on the table, the green ball on layer 2 or the red ball on layer 3?
    goals: []

  - id: cargo_ab_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The user wants the blue objects on the highest layer. The blue block is already there. The blue cylinder is on position 1 of layer 2 and the blue ball on position 3 of the table, so both must move up. The shelf has a fourth layer above layer 3 with free positions.
      Final answer:
      1. Pick up the blue cylinder.
      2. Place it on position 1 of layer 4.
      3. Pick up the blue ball.
      4. Place it on position 3 of layer 3.
    goals: ["On(object_3, position_33)"]

  - id: cargo_ab_28_reasoning_error
    errors: true
    steps: |
      <think>
      Layer 1 should get the yellow block and the green ball. The red cylinder on the table is lying on its side according to the user, so I'll also stand it upright. Position 4 and position 5 of layer 1 are free.
      </think>
      Final answer:
      1. Pick up the yellow block.
      2. Place it on position 4 of layer 1.
      3. Rotate the red cylinder so it stands upright.
      4. Pick up the green ball.
      5. Place it on position 5 of layer 1.
    goals: ["On(object_4, position_14)", "On(object_7, position_15)"]
