scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_y_01_terse
    steps: |
      1. Pick up the red block.
      2. Place it on position 12.
      3. Pick up the blue ball.
      4. Place it on position 2 of layer 2.
    goals: ["On(object_5, position_12)", "On(object_3, position_22)"]
  - id: cargo_y_02_terse
    steps: |
      1. Pick up object 8.
      2. Place it on position 33.
      3. Pick up object 2.
      4. Place it on position 34.
    goals: ["On(object_8, position_33)", "On(object_2, position_34)"]
  - id: cargo_y_03_terse_error
    errors: true
    steps: |
      1. Pick up the yellow block.
      2. Place it on position 3 of layer 3.
      3. Pick up the green cylinder.
    goals: ["On(object_4, position_33)"]
  - id: cargo_y_04_terse
    steps: |
      1. Pick up the green ball.
      2. Place it on layer 3.
      3. Pick up the blue block.
    goals: ["On(object_7, layer_3)", "Holding(object_10)"]
  - id: cargo_y_05_terse_error
    errors: true
    steps: |
      1. Pick up the red ball.
      2. Place it on position 1 of layer 3.
      3. Pick up the blue cylinder.
      4. Place it on position 6 of layer 2.
    goals: ["On(object_9, position_31)"]
  - id: cargo_y_06_terse
    steps: |
      1. Pick up object 1.
      2. Place it on position 15.
      3. Pick up object 3.
      4. Place it on position 1.
    goals: ["On(object_1, position_15)", "On(object_3, position_1)"]
  - id: cargo_y_07_chatty
    steps: |
      Sure! Here is a plan to move the balls up to the top layer of the shelf:

      1. Pick up the red ball. (It is currently on position 2 of layer 3.)
      2. Place it on position 3 of layer 3.
      3. Pick up the green ball. (It sits on layer 2.)
      4. Place it on position 4 of layer 3.

      Let me know if you need anything else!
    goals: ["On(object_9, position_33)", "On(object_7, position_34)"]
  - id: cargo_y_08_chatty
    steps: |
      Here's what the robot should do:

      1. Pick up the yellow cylinder.
      2. Place it on position 2 of layer 1.
      3. Pick up the blue block.
      4. Place it on position 4 of layer 1.

      Correction: step 4 should be "Place it on position 5 of layer 1", so that position 4 stays free for the next item.
    goals: ["On(object_8, position_12)", "On(object_10, position_15)"]
  - id: cargo_y_09_chatty_error
    errors: true
    steps: |
      Happy to help! Sorting the blocks now:

      1. Pick up the green block. (From the table.)
      2. Place it on position 2 of layer 2. (Right next to the blue cylinder.)
      3. Pick up the block. (The robot can keep it in hand until you decide where it goes.)

      That's it, hope this helps!
    goals: ["On(object_1, position_22)"]
  - id: cargo_y_10_chatty_error
    errors: true
    steps: |
      Sure thing! First I'll clear the middle of the table:

      1. Pick up the red cylinder. [it is in the middle of the table]
      2. Place it on position 3 of layer 2.
      3. Wipe position 2. [so it is clean for the next item]
      4. Pick up the blue ball.
      5. Place it on position 2.

      Hope this works for you!
    goals: ["On(object_2, position_23)", "On(object_3, position_2)"]
  - id: cargo_y_11_chatty
    steps: |
      I'd love to help, but the request is a little unclear: there are three red objects in the workspace (a block, a cylinder and a ball).

      QUESTION: Which red object should I move to layer 3: the red block, the red cylinder or the red ball?
    goals: []
  - id: cargo_y_12_markdown
    steps: |
      ### Plan

      1. **Pick up** the blue cylinder.
      2. **Place** it on **position 2 of layer 2**.
      3. **Pick up** the yellow block.
      4. **Place** it on **position 4 of layer 1**.
    goals: ["On(object_6, position_22)", "On(object_4, position_14)"]
  - id: cargo_y_13_markdown
    steps: |
      ## Steps

      | Step | Action | Object / place |
      |------|--------|----------------|
      | 1 | Pick up | the green block |
      | 2 | Place | position 1 of layer 3 |
      | 3 | Pick up | the red ball |
      | 4 | Place | position 1 |
    goals: ["On(object_1, position_31)", "On(object_9, position_1)"]
  - id: cargo_y_14_markdown
    steps: |
      ```json
      [
        "1. Pick up object 10.",
        "2. Place it on position 34.",
        "3. Pick up object 5.",
        "4. Place it on position 35."
      ]
      ```
    goals: ["On(object_10, position_34)", "On(object_5, position_35)"]
  - id: cargo_y_15_markdown_error
    errors: true
    steps: |
      ## Steps

      - **Step 1:** Pick up the blue block.
        - it is on position 5 of layer 3
      - **Step 2:** Place it on position 4 of layer 3.
      - **Step 3:** Pick up the yellow cylinder.
        - it is on position 5 of layer 2
      - **Step 4:** Place it on the conveyor belt.
    goals: ["On(object_10, position_34)"]
  - id: cargo_y_16_markdown
    steps: |
      ```
      1. Pick up the red cylinder.
      2. Place it on layer 1.
      3. Pick up the blue ball.
      4. Place it on layer 1.
      ```
    goals: ["On(object_2, layer_1)", "On(object_3, layer_1)"]
  - id: cargo_y_17_markdown_error
    errors: true
    steps: |
      **Task: sort the cargo**

      1. Pick up **the green ball**.
      2. Place it on **position 2 of the shelf**.
      3. Pick up **the yellow block**.
      4. Place it on **position 3 of layer 2**.
    goals: ["On(object_4, position_23)"]
  - id: cargo_y_18_drifting
    steps: |
      1) grab object_4
      2) drop it on position_12
      3) grab object_9 and set it down on position_14
    goals: ["On(object_4, position_12)", "On(object_9, position_14)"]
  - id: cargo_y_19_drifting
    steps: |
      1. Move the red block [object_5] from position 13 to position 15.
      2. Move the yellow cylinder [object_8] from position 25 to position 13.
      3. Same for the blue ball [object_3]: take it from the table and put it on position 14.
    goals: ["On(object_5, position_15)", "On(object_8, position_13)", "On(object_3, position_14)"]
  - id: cargo_y_20_drifting_error
    errors: true
    steps: |
      1. pikc up the bleu ball
      2. put it on postion 23
      3. take the purple block
    goals: ["On(object_3, position_23)"]
  - id: cargo_y_21_drifting
    steps: |
      1. Pick up the green block from the table.
      2. Place it on position 14, no wait, position 15.
      3. Take the blue cylinder and put it in the empty slot between the yellow block and the red block.
    goals: ["On(object_1, position_15)", "On(object_6, position_12)"]
  - id: cargo_y_22_drifting_error
    errors: true
    steps: |
      1. Pick up the red ball.
      2. Place it on position 31.
      Wait, let me start over.
      1. Pick up the red ball.
      2. Put it on position 22.
      3. Push the blue block to the edge of layer 3.
      4. Fetch the yellow block and set it down on layer 2.
    goals: ["On(object_9, position_22)", "On(object_4, layer_2)"]
  - id: cargo_y_23_drifting_error
    errors: true
    steps: |
      both greens go up top:
      1. take the green block, put it on position 31
      2. take the green ball and put it on position 34 -> both on layer 3 now
      3. now grab the cylinder on layer 2
    goals: ["On(object_1, position_31)", "On(object_7, position_34)"]
  - id: cargo_y_24_reasoning
    steps: |
      <think>
      The user wants all blue objects on layer 1. The blue objects are the blue ball (position 3),
      the blue cylinder (position 21) and the blue block (position 35). Layer 1 has free slots at
      position 12, position 14 and position 15. I will fill them in that order.
      </think>
      1. Pick up the blue ball.
      2. Place it on position 12.
      3. Pick up the blue cylinder.
      4. Place it on position 14.
      5. Pick up the blue block.
      6. Place it on position 15.
    goals: ["On(object_3, position_12)", "On(object_6, position_14)", "On(object_10, position_15)"]
  - id: cargo_y_25_reasoning
    steps: |
      Analysis: The red cylinder stands on position 2 of the table and has to go to the top layer.
      Position 1 of layer 3 is free. Afterwards the user wants the robot to hold the green ball.

      Plan: move the red cylinder first, then pick up the green ball and keep it.

      Answer:
      1. Pick up the red cylinder.
      2. Place it on position 1 of layer 3.
      3. Pick up the green ball.
    goals: ["On(object_2, position_31)", "Holding(object_7)"]
  - id: cargo_y_26_reasoning_error
    errors: true
    steps: |
      Reasoning: The yellow objects are the yellow block and the yellow cylinder. The user wants them
      out of the way, so one goes to layer 2 and the other into the bin beside the table.

      Final answer:
      1. Pick up the yellow block.
      2. Place it on position 3 of layer 2.
      3. Pick up the yellow cylinder.
      4. Place it in the bin.
    goals: ["On(object_4, position_23)"]
  - id: cargo_y_27_reasoning_error
    errors: true
    steps: |
      <think>
      Both green ball and red ball should end up higher. Position 22 and position 31 are free.
      The red cylinder label is facing away, maybe turn it.
      </think>
      Final answer:
      1. Pick up the green ball.
      2. Place it on position 22.
      3. Rotate the red cylinder to face the camera.
      4. Pick up the red ball.
      5. Place it on position 31.
    goals: ["On(object_7, position_22)", "On(object_9, position_31)"]
  - id: cargo_y_28_reasoning
    steps: |
      <think>
      The user said "put the block away". There are four blocks: green, yellow, red and blue.
      "Away" is not a place in the map either. I cannot tell which block is meant.
      </think>
      QUESTION: Which block should I move, and to which position?
    goals: []
