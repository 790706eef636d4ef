scene: scenes/cargo_sorting.xml
lists:
  # ---------------- terse ----------------
  - id: cargo_ae_01_terse
    steps: |
      1. Pick up the red block.
      2. Place the red block on position 2 of layer 1.
      3. Pick up the blue ball.
      4. Place the blue ball on position 4 of layer 1.
    goals: ["On(object_5, position_12)", "On(object_3, position_14)"]
  - id: cargo_ae_02_terse
    steps: |
      1. Pick up object 4.
      2. Place object 4 on position 23.
      3. Pick up object 1.
      4. Place object 1 on position 11.
      5. Pick up object 8.
      6. Place object 8 on position 31.
    goals: ["On(object_4, position_23)", "On(object_1, position_11)", "On(object_8, position_31)"]
  - id: cargo_ae_03_terse
    steps: |
      1. Pick up the green ball.
      2. Place the green ball on position 3 of layer 3.
      3. Pick up the yellow cylinder.
    goals: ["On(object_7, position_33)", "Holding(object_8)"]
  - id: cargo_ae_04_terse_error
    errors: true
    steps: |
      1. Pick up the blue cylinder.
      2. Place the blue cylinder on position 5 of layer 1.
      3. Pick up the green cylinder.
    goals: ["On(object_6, position_15)"]
  - id: cargo_ae_05_terse_error
    errors: true
    steps: |
      1. Pick up the red ball.
      2. Place the red ball on position 4 of layer 1.
      3. Pick up the yellow block.
      4. Place the yellow block on position 6 of layer 3.
    goals: ["On(object_9, position_14)"]
  - id: cargo_ae_06_terse
    steps: |
      1. Pick up object 10.
      2. Place object 10 on position 22.
      3. Pick up object 3.
      4. Place object 3 on position 34.
      5. Pick up object 2.
      6. Place object 2 on position 3.
    goals: ["On(object_10, position_22)", "On(object_3, position_34)", "On(object_2, position_3)"]
  # ---------------- chatty ----------------
  - id: cargo_ae_07_chatty
    steps: |
      Sure! Here is the plan for the robot:

      1. Pick up the yellow cylinder. (It is currently on position 5 of layer 2.)
      2. Place the yellow cylinder on position 1 of layer 3. (This position is free.)
      3. Pick up the green block.
      4. Place the green block on position 5 of layer 2. (Now that the yellow cylinder has moved, this spot is empty.)

      That's it! The shelf should now be sorted as you asked. Let me know if you need anything else!
    goals: ["On(object_8, position_31)", "On(object_1, position_25)"]
  - id: cargo_ae_08_chatty
    steps: |
      Of course! To gather the balls on layer 3, the robot should do the following:

      1. Pick up the blue ball. (from position 3 on the table)
      2. Place the blue ball on position 1 of layer 3.
      3. Pick up the green ball.
      4. Place the green ball on position 3 of layer 3.

      Correction: step 4 should be "Place the green ball on position 4 of layer 3."

      Hope this helps!
    goals: ["On(object_3, position_31)", "On(object_7, position_34)"]
  - id: cargo_ae_09_chatty
    steps: |
      I'd be happy to help, but the request is a little unclear: there are three red objects in the scene (a cylinder, a block and a ball).

      QUESTION: Which red object do you want me to move to layer 2: the red cylinder, the red block or the red ball?
    goals: []
  - id: cargo_ae_10_chatty_error
    errors: true
    steps: |
      Great, here's what the robot needs to do:

      1. Pick up the blue block. (top layer, position 5)
      2. Place the blue block on position 2 of layer 2.
      3. Stack the red ball on top of the blue block. (so they form a small tower)
      4. Pick up the yellow block.
      5. Place the yellow block on position 3 of layer 2.

      Let me know if the tower should be built differently!
    goals: ["On(object_10, position_22)", "On(object_4, position_23)"]
  - id: cargo_ae_11_chatty_error
    errors: true
    steps: |
      Sure thing! Below are the steps.

      1. Pick up the red cylinder. (on position 2 of the table)
      2. Place the red cylinder on position 4 of layer 3.
      3. Pick up the green ball.
      4. Place the green ball on position 1 of layer 3.
      5. Pick up the cylinder on layer 2. (the robot keeps holding it for you)

      Just tell me if you'd like a different order.
    goals: ["On(object_2, position_34)", "On(object_7, position_31)"]
  - id: cargo_ae_12_chatty
    steps: |
      Here you go! I've kept it simple.

      1. Pick up object 9. (the red ball)
      2. Place object 9 on position 12. (that is position 2 of layer 1)
      3. Pick up object 5. (the red block)
      4. Place object 5 on position 14.

      All the red items will be on layer 1 afterwards.
      Correction: step 4 should be "Place object 5 on position 15." so that the red block ends up at the far end.
    goals: ["On(object_9, position_12)", "On(object_5, position_15)"]
  # ---------------- markdown ----------------
  - id: cargo_ae_13_markdown
    steps: |
      ## Plan

      **Goal:** move the two blocks to layer 3.

      1. **Pick up** the green block.
      2. **Place** the green block on **position 1 of layer 3**.
      3. **Pick up** the yellow block.
      4. **Place** the yellow block on **position 3 of layer 3**.
    goals: ["On(object_1, position_31)", "On(object_4, position_33)"]
  - id: cargo_ae_14_markdown
    steps: |
      ### Steps

      | Step | Action |
      |------|--------|
      | 1 | Pick up the blue cylinder. |
      | 2 | Place the blue cylinder on position 2 of layer 2. |
      | 3 | Pick up the red ball. |
      | 4 | Place the red ball on position 1 of layer 2. |
    goals: ["On(object_6, position_22)", "On(object_9, position_21)"]
  - id: cargo_ae_15_markdown
    steps: |
      Here are the steps as JSON:

      ```json
      [
        "1. Pick up object 7.",
        "2. Place object 7 on position 15.",
        "3. Pick up object 2."
      ]
      ```
    goals: ["On(object_7, position_15)", "Holding(object_2)"]
  - id: cargo_ae_16_markdown_error
    errors: true
    steps: |
      # Sorting plan

      1. Pick up the yellow cylinder.
         - *from position 5 of layer 2*
      2. Place the yellow cylinder on position 4 of layer 1.
      3. Push the blue ball to position 1.
         - *it only needs to slide along the table*
      4. Pick up the red block.
      5. Place the red block on position 5 of layer 2.
    goals: ["On(object_8, position_14)", "On(object_5, position_25)"]
  - id: cargo_ae_17_markdown_error
    errors: true
    steps: |
      ```
      1. Pick up the blue block.
      2. Place the blue block on position 3 of layer 2.
      3. Pick up the green ball.
      4. Place the green ball on layer 4.
      ```
    goals: ["On(object_10, position_23)"]
  # ---------------- drifting ----------------
  - id: cargo_ae_18_drifting
    steps: |
      1. grab object_5
      2. drop object_5 on position_12
      3. grab object_9 and put it on position_13
    goals: ["On(object_5, position_12)", "On(object_9, position_13)"]
  - id: cargo_ae_19_drifting
    steps: |
      1. Move the yelow block [object_4] from position 1 of layer 1 to postion 2 of layer 2 [position_22].
      2. Take the blue ball [object_3] and set it down on position 1 of layer 1.
    goals: ["On(object_4, position_22)", "On(object_3, position_11)"]
  - id: cargo_ae_20_drifting_error
    errors: true
    steps: |
      1. pick up the green ball, then place it on position 14, wait, no, position 5 of layer 1.
      2. fetch the orange cube
      3. carry the red cylinder over to the first position of layer 3
    goals: ["On(object_7, position_15)", "On(object_2, position_31)"]
  - id: cargo_ae_21_drifting
    steps: |
      1. Pick up the red block.
      2. Place it on position 2 of layer 1.
      Sorry, let me start again, the red block should go higher:
      1. Pick up the red block.
      2. Place it on position 3 of layer 3.
      3. Pick up the blue cylinder.
      4. Place it on position 4 of layer 3.
    goals: ["On(object_5, position_33)", "On(object_6, position_34)"]
  - id: cargo_ae_22_drifting_error
    errors: true
    steps: |
      ok so:
      1) take the block next to the red cylinder and put it on the free position right after the yellow block on layer 1
      2) then the red one to position 3 of layer 2
    goals: ["On(object_1, position_12)"]
  - id: cargo_ae_23_drifting_error
    errors: true
    steps: |
      1. Pick up obj 10 (the blue blok) and set down at position 14.
      2. Rotate the yellow cylinder so its label faces the camera.
      3. Grab the green ball.
      4. Put it on position 22.
      5. done!
    goals: ["On(object_10, position_14)", "On(object_7, position_22)"]
  # ---------------- reasoning ----------------
  - id: cargo_ae_24_reasoning
    steps: |
      <think>
      The user wants the cylinders on layer 1. The red cylinder is on position 2 of the table, the blue cylinder on position 1 of layer 2, the yellow cylinder on position 5 of layer 2. Free spots on layer 1: position 2, 4 and 5. I could also put the red cylinder on position 3 of layer 3, but layer 1 is what was asked.
      </think>
      1. Pick up the red cylinder.
      2. Place the red cylinder on position 2 of layer 1.
      3. Pick up the blue cylinder.
      4. Place the blue cylinder on position 4 of layer 1.
      5. Pick up the yellow cylinder.
      6. Place the yellow cylinder on position 5 of layer 1.
    goals: ["On(object_2, position_12)", "On(object_6, position_14)", "On(object_8, position_15)"]
  - id: cargo_ae_25_reasoning
    steps: |
      Analysis: The green block sits on position 1 of the table and the user wants it on the top layer. Position 1 of layer 3 is free. Afterwards the user wants the robot to hold the blue ball.

      Plan: move the green block first, then pick up the blue ball and keep it.

      Final answer:
      1. Pick up the green block.
      2. Place the green block on position 1 of layer 3.
      3. Pick up the blue ball.
    goals: ["On(object_1, position_31)", "Holding(object_3)"]
  - id: cargo_ae_26_reasoning
    steps: |
      <think>
      "Put the block on the shelf." There are four blocks: green, yellow, red and blue. Three of them are already on the shelf, and the request does not say which one or where. I cannot tell which one is meant, so I should ask.
      </think>
      QUESTION: Which block should I put on the shelf, and on which position: the green, the yellow, the red or the blue block?
    goals: []
  - id: cargo_ae_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The yellow block has to go to the table and the red ball to layer 1. Position 1 of layer 1 becomes free once the yellow block is gone.

      Answer:
      1. Pick up the yellow block.
      2. Place the yellow block on position 4.
      3. Pick up the red ball.
      4. Place the red ball on position 1 of layer 1.
    goals: ["On(object_9, position_11)"]
  - id: cargo_ae_28_reasoning_error
    errors: true
    steps: |
      <think>
      The blue objects should be grouped on layer 3. The blue ball is on position 3 of the table, the blue cylinder on position 1 of layer 2, and the blue block is already on position 5 of layer 3. Free on layer 3: positions 1, 3 and 4.
      </think>
      Plan: bring the blue ball and the blue cylinder up to the blue block.

      Final answer:
      1. Pick up the blue ball.
      2. Place the blue ball on position 4 of layer 3.
      3. Pick up the blue cylinder.
      4. Place the blue cylinder on the free position of layer 3.
    goals: ["On(object_3, position_34)"]
