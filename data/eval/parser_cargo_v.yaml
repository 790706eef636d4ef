scene: scenes/cargo_sorting.xml
lists:
  # ---------------------------------------------------------------- terse
  - id: cargo_v_01_terse
    steps: |
      1. Pick up object 4.
      2. Place it on position 22.
      3. Pick up object 9.
      4. Place it on position 14.
    goals: ["On(object_4, position_22)", "On(object_9, position_14)"]
  - id: cargo_v_02_terse
    steps: |
      1. Pick up the red cylinder.
      2. Place it on position 1 of layer 3.
      3. Pick up the green block.
      4. Place it on position 2.
      5. Pick up the blue ball.
    goals: ["On(object_2, position_31)", "On(object_1, position_2)", "Holding(object_3)"]
  - id: cargo_v_03_terse_error
    errors: true
    steps: |
      1. Pick up object 5.
      2. Place it on position 15.
      3. Pick up the yellow ball.
    goals: ["On(object_5, position_15)"]
  - id: cargo_v_04_terse_error
    errors: true
    steps: |
      1. Pick up the blue cylinder.
      2. Place it on position 6 of layer 1.
      3. Pick up object 8.
      4. Place it on position 23.
    goals: ["On(object_8, position_23)"]
  - id: cargo_v_05_terse
    steps: |
      1. Pick up the yellow block.
      2. Place it on position 3 of layer 3.
      3. Pick up the red block.
      4. Place it on position 1 of layer 1.
    goals: ["On(object_4, position_33)", "On(object_5, position_11)"]
  - id: cargo_v_06_terse
    steps: |
      1. Pick up object 7.
      2. Place it on position 34.
      3. Pick up object 10.
      4. Place it on position 12.
      5. Pick up object 7.
      6. Place it on position 35.
    goals: ["On(object_10, position_12)", "On(object_7, position_35)"]
  # ---------------------------------------------------------------- chatty
  - id: cargo_v_07_chatty
    steps: |
      Sure! Here's a plan to sort the balls for you:

      1. Pick up the blue ball. (It's currently on position 3 of the table.)
      2. Place it on position 4 of layer 1. (This slot is free.)
      3. Pick up the green ball.
      4. Place it on position 3. (Now that the blue ball is gone, this spot is open.)

      Let me know if you'd like me to adjust anything!
    goals: ["On(object_3, position_14)", "On(object_7, position_3)"]
  - id: cargo_v_08_chatty
    steps: |
      Here is what the robot should do:

      1. Pick up the red ball.
      2. Place it on position 2 of layer 2.
      3. Pick up the blue block.
      4. Place it on position 4 of layer 3.

      Correction: step 4 should be "Place it on position 5 of layer 1."

      Hope this helps!
    goals: ["On(object_9, position_22)", "On(object_10, position_15)"]
  - id: cargo_v_09_chatty
    steps: |
      Happy to help with that! There are four blocks on the table and the shelf, though, so I want
      to be sure I move the right one.

      QUESTION: Which block should I move to layer 2: the green, the yellow, the red or the blue one?
    goals: []
  - id: cargo_v_10_chatty_error
    errors: true
    steps: |
      Of course! Here's the plan:

      1. Pick up the red block. (It's on layer 1.)
      2. Place it on position 4 of layer 3. (That one is still empty.)
      3. Pick up the ball. (So it's ready for the next task.)

      That should do it!
    goals: ["On(object_5, position_34)"]
  - id: cargo_v_11_chatty_error
    errors: true
    steps: |
      Sure thing! Here's how I'd do it:

      1. Pick up the yellow cylinder. (It's at position 5 of layer 2.)
      2. Place it on position 2 of layer 1.
      3. Push the green block to the back of the table. (Just a small nudge so it's out of the way.)
      4. Pick up the blue cylinder.
      5. Place it on position 5 of layer 2. (Where the yellow cylinder was.)

      Let me know if anything else is needed!
    goals: ["On(object_8, position_12)", "On(object_6, position_25)"]
  - id: cargo_v_12_chatty
    steps: |
      Got it, you want the red objects together on layer 3. Here are the steps:

      1. Pick up the red cylinder. (From position 2 on the table.)
      2. Place it on position 1 of layer 3.
      3. Pick up the red block.
      4. Place it on position 4 of layer 3. (The red ball is already on layer 3, so it can stay.)

      Oops, one fix: in step 4, use position 3 of layer 3 instead, so the red objects sit side by side.

      All three red objects will then be on layer 3!
    goals: ["On(object_2, position_31)", "On(object_5, position_33)"]
  # ---------------------------------------------------------------- markdown
  - id: cargo_v_13_markdown
    steps: |
      ## Plan

      **Goal:** move the blue objects to layer 1.

      ### Steps
      1. **Pick up** the blue ball.
      2. **Place** it on **position 4 of layer 1**.
      3. **Pick up** the blue cylinder.
      4. **Place** it on **position 5 of layer 1**.
      5. **Pick up** the blue block.
      6. **Place** it on **position 2 of layer 1**.
    goals: ["On(object_3, position_14)", "On(object_6, position_15)", "On(object_10, position_12)"]
  - id: cargo_v_14_markdown
    steps: |
      ### Steps

      | Step | Action  | Object   | Location    |
      |------|---------|----------|-------------|
      | 1    | Pick up | object 2 | position 2  |
      | 2    | Place   | object 2 | position 23 |
      | 3    | Pick up | object 1 | position 1  |
      | 4    | Place   | object 1 | position 2  |
    goals: ["On(object_2, position_23)", "On(object_1, position_2)"]
  - id: cargo_v_15_markdown_error
    errors: true
    steps: |
      Here are the steps as a JSON array:

      ```json
      [
        "1. Pick up object 6.",
        "2. Place it on position 33.",
        "3. Pick up object 11."
      ]
      ```
    goals: ["On(object_6, position_33)"]
  - id: cargo_v_16_markdown_error
    errors: true
    steps: |
      # Sorting plan

      - **Table**
        - Step 1: Pick up the green block.
        - Step 2: Place it on position 3 of layer 2.
      - **Shelf**
        - Step 3: Pick up the red ball.
        - Step 4: Place it on position 5.
    goals: ["On(object_1, position_23)"]
  - id: cargo_v_17_markdown
    steps: |
      **Yellow items to layer 3**

      ```
      1. Pick up the yellow cylinder.
      2. Place it on position 1 of layer 3.
      3. Pick up the yellow block.
      4. Place it on position 3 of layer 3.
      ```
    goals: ["On(object_8, position_31)", "On(object_4, position_33)"]
  # ---------------------------------------------------------------- drifting
  - id: cargo_v_18_drifting
    steps: |
      1. grab object_3 and put it on position_12
      2. take [object_9] -> drop on [position_15]
      3. fetch the green ball (object_7), set it down on pos 34
    goals: ["On(object_3, position_12)", "On(object_9, position_15)", "On(object_7, position_34)"]
  - id: cargo_v_19_drifting
    steps: |
      1. move the red cilinder from position 2 to position 2 of layer 2
      2. then the blue blok goes to positon 1 of layer 3
    goals: ["On(object_2, position_22)", "On(object_10, position_31)"]
  - id: cargo_v_20_drifting_error
    errors: true
    steps: |
      1. pick up the green block, place it on position 4 of layer 2 - wait no, that's where the green ball is. place it on position 5 of layer 1 instead
      2. take the red ball and put it on position 3 of layer 3
      3. then grab the orange cylinder too
    goals: ["On(object_1, position_15)", "On(object_9, position_33)"]
  - id: cargo_v_21_drifting_error
    errors: true
    steps: |
      ok so:
      1) pick up object 8 (the yellow cylinder) and put it in the empty slot between the yellow block and the red block on layer 1
      2) stack the blue block on top of the green block
      3) Pick up the blue ball -> put on layer 2, slot 3
    goals: ["On(object_8, position_12)", "On(object_3, position_23)"]
  - id: cargo_v_22_drifting
    steps: |
      1. Pick up the red block
      2. Place it on

      Sorry, let me start over.

      1. Pick up the red block.
      2. Place it on position 4 of layer 3.
      3. Pick up the red ball.
      4. Place it on position 3 of layer 3.
      both red ones on layer 3 now
    goals: ["On(object_5, position_34)", "On(object_9, position_33)"]
  - id: cargo_v_23_drifting_error
    errors: true
    steps: |
      1 - Pick Up Object 10
      2 - Place On Position 4 Of Layer 4
      3 - Pick Up Object 2
      4 - Place On Position 14
    goals: ["On(object_2, position_14)"]
  # ---------------------------------------------------------------- reasoning
  - id: cargo_v_24_reasoning
    steps: |
      <think>
      The user wants the green objects on layer 2. The green block is on position 1 of the table,
      and the green ball is already on position 4 of layer 2, so only the green block has to move.
      The free positions on layer 2 are 2 and 3. I'll use position 2 of layer 2.
      </think>

      1. Pick up the green block.
      2. Place it on position 2 of layer 2.
    goals: ["On(object_1, position_22)"]
  - id: cargo_v_25_reasoning
    steps: |
      <think>
      The user says "put the ball away". There are three balls: the blue one on position 3, the
      green one on position 4 of layer 2 and the red one on position 2 of layer 3. I can't tell
      which one is meant, so I should not guess.
      </think>

      QUESTION: Which ball should I put away: the blue, the green or the red one?
    goals: []
  - id: cargo_v_26_reasoning
    steps: |
      Analysis: The yellow block (object 4) is on position 1 of layer 1 and the yellow cylinder
      (object 8) is on position 5 of layer 2. The user wants them swapped. A direct swap needs a
      free spot, so I'll use position 4 of layer 1 as a buffer.

      Plan: move the block to the buffer, move the cylinder into the block's old spot, then move
      the block into the cylinder's old spot.

      Final answer:
      1. Pick up object 4.
      2. Place it on position 14.
      3. Pick up object 8.
      4. Place it on position 11.
      5. Pick up object 4.
      6. Place it on position 25.
    goals: ["On(object_8, position_11)", "On(object_4, position_25)"]
  - id: cargo_v_27_reasoning_error
    errors: true
    steps: |
      <think>
      The blue cylinder should go to layer 3; position 4 of layer 3 is free. Afterwards I'll
      have the arm check layer 2 so we know it is empty on that side.
      </think>

      Answer:
      1. Pick up the blue cylinder.
      2. Place it on position 4 of layer 3.
      3. Scan layer 2 with the camera to confirm it is clear.
    goals: ["On(object_6, position_34)"]
  - id: cargo_v_28_reasoning_error
    errors: true
    steps: |
      Plan: clear position 1 of the table, then put the red ball there.

      Reasoning: the green block sits on position 1. It is not needed, so it can go into the side
      bin. After that the red ball from layer 3 can be moved down.

      Final answer:
      1. Pick up the green block.
      2. Place it in the side bin.
      3. Pick up the red ball.
      4. Place it on position 1.
    goals: ["On(object_9, position_1)"]
