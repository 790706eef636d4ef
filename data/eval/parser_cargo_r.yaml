scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_r_01_terse
    steps: |
      1. Pick up object 4.
      2. Place it on position 22.
      3. Pick up object 9.
      4. Place it on position 12.
    goals: ["On(object_4, position_22)", "On(object_9, position_12)"]

  - id: cargo_r_02_terse_error
    errors: true
    steps: |
      1. Pick up the green block.
      2. Place it on position 3 of layer 3.
      3. Pick up the purple cube.
      4. Place the purple cube on position 4 of layer 3.
      5. Pick up the blue ball.
      6. Place it on position 5 of layer 1.
    goals: ["On(object_1, position_33)", "On(object_3, position_15)"]

  - id: cargo_r_03_chatty
    steps: |
      Sure! Here's how the robot can gather the red items on the top layer:

      1. Pick up the red block. (It is currently on position 3 of layer 1.)
      2. Place it on position 3 of layer 3. (This spot is free.)
      3. Pick up the red cylinder. (It stands on position 2 on the table.)
      4. Place it on position 4 of layer 3.

      That should do it: both red items will sit on the top layer next to the red ball. Let me know if you'd like anything else!
    goals: ["On(object_5, position_33)", "On(object_2, position_34)"]

  - id: cargo_r_04_markdown
    steps: |
      ## Plan

      **Goal:** move the balls from the table and layer 2 to the top layer.

      1. **Pick up** the blue ball.
      2. **Place** it on **position 1 of layer 3**.
      3. **Pick up** the green ball.
      4. **Place** it on **position 3 of layer 3**.
    goals: ["On(object_3, position_31)", "On(object_7, position_33)"]

  - id: cargo_r_05_drifting
    steps: |
      1. pick up object_5 [red block] and put it on position_22
      2. then grab the green ball and drop it on position_14
      thats all, the red block and green ball are moved
    goals: ["On(object_5, position_22)", "On(object_7, position_14)"]

  - id: cargo_r_06_reasoning
    steps: |
      <think>
      The user wants the yellow cylinder on layer 1, near the other yellow item.
      The yellow block is on position 1 of layer 1. Free spots on layer 1: position 2, position 4 and position 5 of layer 1.
      Draft:
      1. Pick up the yellow cylinder.
      2. Place it on position 5 of layer 1.
      Hmm, position 2 of layer 1 is right next to the yellow block, that is better. Use that.
      </think>
      Answer:
      1. Pick up the yellow cylinder.
      2. Place it on position 2 of layer 1.
    goals: ["On(object_8, position_12)"]

  - id: cargo_r_07_terse
    steps: |
      1. Pick up the yellow cylinder.
      2. Place it on position 1 of layer 3.
      3. Pick up the red cylinder.
      4. Place it on position 5 of layer 2.
      5. Pick up the blue cylinder.
    goals: ["On(object_8, position_31)", "On(object_2, position_25)", "Holding(object_6)"]

  - id: cargo_r_08_chatty_error
    errors: true
    steps: |
      Of course! Here is the plan for the robot:

      1. Pick up the blue block. (top layer, far right)
      2. Place it on position 1 of layer 3.
      3. Move the yellow cylinder onto the conveyor belt. (so it can be shipped)
      4. Pick up the green block.
      5. Place it on position 5 of layer 1.

      Hope this helps, happy sorting!
    goals: ["On(object_10, position_31)", "On(object_1, position_15)"]

  - id: cargo_r_09_markdown_error
    errors: true
    steps: |
      ### Steps

      | Step | Action  | Object       | Target                |
      |------|---------|--------------|-----------------------|
      | 1    | Pick up | red cylinder | -                     |
      | 2    | Place   | red cylinder | position 3 of layer 2 |
      | 3    | Pick up | white block  | -                     |
      | 4    | Place   | white block  | position 4 of layer 3 |
      | 5    | Pick up | blue block   | -                     |
      | 6    | Place   | blue block   | position 2 of layer 1 |
    goals: ["On(object_2, position_23)", "On(object_10, position_12)"]

  - id: cargo_r_10_drifting_error
    errors: true
    steps: |
      1. pik up the yelow block
      2. put it on postion 23
      3. grab the green ball and drop it on position 36
      4. take the blue cylindr, set it down on position 34
    goals: ["On(object_4, position_23)", "On(object_6, position_34)"]

  - id: cargo_r_11_reasoning
    steps: |
      Analysis: The user asks to "put the red one on the top layer". The map has three red objects: the red cylinder (position 2), the red block (position 3 of layer 1) and the red ball (position 2 of layer 3, already on the top layer). I cannot tell which one is meant, so I should not guess.

      Final answer:
      QUESTION: Which red object do you want on the top layer: the red cylinder or the red block?
    goals: []

  - id: cargo_r_12_terse
    steps: |
      1. Pick up object 10.
      2. Place it on position 34.
      3. Pick up object 1.
      4. Place it on position 14.
      5. Pick up object 10.
      6. Place it on position 1.
    goals: ["On(object_1, position_14)", "On(object_10, position_1)"]

  - id: cargo_r_13_chatty
    steps: |
      I'd be happy to help with that! However, there are four blocks in the scene (green, yellow, red and blue), so I'm not sure which one you mean.

      QUESTION: Which block should I move to position 2 of layer 2: the green, the yellow, the red or the blue one?
    goals: []

  - id: cargo_r_14_markdown
    steps: |
      Here are the steps:

      ```json
      [
        "1. Pick up the yellow block.",
        "2. Place it on position 5 of layer 1.",
        "3. Pick up the blue cylinder.",
        "4. Place it on position 1 of layer 1."
      ]
      ```
    goals: ["On(object_4, position_15)", "On(object_6, position_11)"]

  - id: cargo_r_15_drifting
    steps: |
      1. move the red block from position 13 to the middle position of layer 3
      2. then take the red ball and put it where the red block was
      3. pick up the green block and the yellow block and put them on position 1 of layer 3 and position 2 of layer 3 respectively
    goals: ["On(object_5, position_33)", "On(object_9, position_13)", "On(object_1, position_31)", "On(object_4, position_32)"]

  - id: cargo_r_16_reasoning_error
    errors: true
    steps: |
      Reasoning: The user wants all the balls gathered on layer 2. The green ball is already on position 4 of layer 2. The blue ball is on position 3 of the table and the red ball on position 2 of layer 3. Free spots on layer 2 are position 2 and position 3 of layer 2.

      Answer:
      1. Pick up the blue ball.
      2. Place it on position 2 of layer 2.
      3. Pick up the red ball.
      4. Place it on position 3 of layer 2.
      5. Pick up the white ball.
      6. Place the white ball on position 5 of layer 2.
    goals: ["On(object_3, position_22)", "On(object_9, position_23)"]

  - id: cargo_r_17_terse_error
    errors: true
    steps: |
      1. Pick up the red ball.
      2. Place it on position 2 of layer 2.
      3. Push the blue block to position 4 of layer 3.
      4. Pick up the yellow block.
      5. Place it on position 3 of layer 2.
    goals: ["On(object_9, position_22)", "On(object_4, position_23)"]

  - id: cargo_r_18_chatty
    steps: |
      Here's the sequence for the robot:

      1. Pick up the green block. [currently at position 1]
      2. Place it on position 2 of layer 2. [free slot]
      3. Pick up the yellow block. [position 1 of layer 1]
      4. Place it on position 3 of layer 2.
      5. Pick up the blue ball.
      6. Place it on position 3 of layer 3.

      Correction: step 4 should be "Place it on position 4 of layer 3." so that the yellow block ends up on the top layer.

      Hope that helps!
    goals: ["On(object_1, position_22)", "On(object_4, position_34)", "On(object_3, position_33)"]

  - id: cargo_r_19_markdown
    steps: |
      ### Task: clear the table

      - **Step 1:** Pick up the green block.
        - it is on position 1
      - **Step 2:** Place it on position 3 of layer 2.
      - **Step 3:** Pick up the red cylinder.
        - it sits on position 2
      - **Step 4:** Place it on position 4 of layer 1.
      - **Step 5:** Pick up the blue ball.
        - last item left on the table
      - **Step 6:** Place it on position 1 of layer 3.
    goals: ["On(object_1, position_23)", "On(object_2, position_14)", "On(object_3, position_31)"]

  - id: cargo_r_20_drifting_error
    errors: true
    steps: |
      1. Pick up object 8 and place it on position 31... no wait, position 33.
      2. Pick up the blue one and put it on position 22.
      3. Pick up object 2. Place it on position 25.
    goals: ["On(object_8, position_33)", "On(object_2, position_25)"]

  - id: cargo_r_21_reasoning
    steps: |
      <think>
      The user wants object 6 and object 10 to swap places.
      object 6 = blue cylinder on position 21 (position 1 of layer 2).
      object 10 = blue block on position 35 (position 5 of layer 3).
      I need a free spot to park one of them: position 22 is free.
      So: object 6 to position 22, object 10 to position 21, then object 6 to position 35.
      </think>
      Final answer:
      1. Pick up object 6.
      2. Place it on position 22.
      3. Pick up object 10.
      4. Place it on position 21.
      5. Pick up object 6.
      6. Place it on position 35.
    goals: ["On(object_10, position_21)", "On(object_6, position_35)"]

  - id: cargo_r_22_terse
    steps: |
      1. Pick up the green ball.
      2. Place it on position 2 of layer 1.
      3. Pick up the red block.
      4. Place it on position 4 of layer 2.
      5. Pick up the blue ball.
      6. Place it on position 3 of layer 1.
    goals: ["On(object_7, position_12)", "On(object_5, position_24)", "On(object_3, position_13)"]

  - id: cargo_r_23_chatty_error
    errors: true
    steps: |
      Sure thing! Here's my plan:

      1. Pick up the green block. (It's on position 1.)
      2. Place it on position 4 of layer 1.
      3. Pick up the red ball.
      4. Place it on position 3 of layer 3.
      5. Pick up the cylinder. (ready for the next task)

      All set! Tell me where the cylinder should go next.
    goals: ["On(object_1, position_14)", "On(object_9, position_33)"]

  - id: cargo_r_24_markdown_error
    errors: true
    steps: |
      **Plan**

      ```
      1. Pick up the yellow cylinder.
      2. Place it on position 3 of layer 3.
      3. Rotate the red block by 90 degrees.
      4. Pick up the green ball.
      5. Place it on position 2 of layer 1.
      ```
    goals: ["On(object_8, position_33)", "On(object_7, position_12)"]

  - id: cargo_r_25_drifting
    steps: |
      1. pick up the blue block
      2. place it on position 2 of layer 1
      wait, I mixed up the request, the cylinder goes first. starting over:
      1. Pick up the blue cylinder.
      2. Place it on position 2 of layer 1.
      3. Pick up the blue block.
      4. Place it on position 4 of layer 1.
    goals: ["On(object_6, position_12)", "On(object_10, position_14)"]

  - id: cargo_r_26_drifting_error
    errors: true
    steps: |
      Step 1: grab [object_3] -> put on [position_34]
      Step 2: stack the yellow cylinder on top of the red block
      Step 3: carry the green block over to position 6 of layer 2
      Step 4: fetch object_7 and set it down on position 15
    goals: ["On(object_3, position_34)", "On(object_7, position_15)"]

  - id: cargo_r_27_reasoning_error
    errors: true
    steps: |
      Plan: The green items should leave the shelf and the table, and the yellow block should go to the top layer.
      Analysis: the green ball is on position 4 of layer 2, the green block on position 1. Position 3 of layer 3 and position 4 of layer 3 are free.

      Answer:
      1. Pick up the green ball.
      2. Place it on position 3 of layer 3.
      3. Put the green block in the sorting bin.
      4. Pick up the yellow block.
      5. Place it on position 4 of layer 3.
    goals: ["On(object_7, position_33)", "On(object_4, position_34)"]

  - id: cargo_r_28_chatty
    steps: |
      Okay! To put the blocks on the table, the robot first has to clear it:

      1. Pick up the red cylinder. (position 2)
      2. Place it on position 2 of layer 1.
      3. Pick up the blue ball. (position 3)
      4. Place it on position 3 of layer 2.
      5. Pick up the yellow block. (position 1 of layer 1)
      6. Place it on position 2.
      7. Pick up the red block.
      8. Place it on position 3.

      Now the green, yellow and red blocks stand on the table in that order. Anything else?
    goals: ["On(object_2, position_12)", "On(object_3, position_23)", "On(object_4, position_2)", "On(object_5, position_3)"]
