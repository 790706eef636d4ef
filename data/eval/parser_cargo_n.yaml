scene: scenes/cargo_sorting.xml
lists:
  # ---------------------------------------------------------------- terse
  - id: cargo_n_01_terse
    steps: |
      1. Pick up the red block.
      2. Place it on position 2 of layer 1.
      3. Pick up the blue ball.
      4. Place it on position 4 of layer 3.
    goals: ["On(object_5, position_12)", "On(object_3, position_34)"]
  - id: cargo_n_02_terse
    steps: |
      1. Pick up object 4.
      2. Place object 4 on position 22.
      3. Pick up object 9.
      4. Place object 9 on position 1 of layer 3.
    goals: ["On(object_4, position_22)", "On(object_9, position_31)"]
  - id: cargo_n_03_terse_error
    errors: true
    steps: |
      1. Pick up the green cylinder.
      2. Pick up the yellow cylinder.
      3. Place the yellow cylinder on position 5 of layer 1.
    goals: ["On(object_8, position_15)"]
  - id: cargo_n_04_terse
    steps: |
      1. Pick up the green ball.
      2. Place the green ball on position 3 of layer 2.
      3. Pick up the green block.
      4. Place the green block on position 4 of layer 2.
      5. Pick up the red cylinder.
    goals: ["On(object_7, position_23)", "On(object_1, position_24)", "Holding(object_2)"]
  - id: cargo_n_05_terse_error
    errors: true
    steps: |
      1. Pick up object 6.
      2. Place object 6 on position 33.
      3. Pick up object 10.
      4. Place object 10 on position 6 of layer 3.
    goals: ["On(object_6, position_33)"]
  - id: cargo_n_06_terse
    steps: |
      1. Pick up the yellow block.
      2. Place the yellow block on position 1 of layer 3.
      3. Pick up the red ball.
      4. Place the red ball on position 1 of layer 1.
    goals: ["On(object_4, position_31)", "On(object_9, position_11)"]
  # ---------------------------------------------------------------- chatty
  - id: cargo_n_07_chatty
    steps: |
      Sure! Here's the plan for the robot to sort the cylinders onto layer 1:

      1. Pick up the blue cylinder. (It's on position 1 of layer 2.)
      2. Place the blue cylinder on position 2 of layer 1. (This slot is free.)
      3. Pick up the yellow cylinder. (From position 5 of layer 2.)
      4. Place the yellow cylinder on position 4 of layer 1.

      Let me know if you'd like anything else!
    goals: ["On(object_6, position_12)", "On(object_8, position_14)"]
  - id: cargo_n_08_chatty
    steps: |
      Of course, here are the steps:

      1. Pick up the red ball.
      2. Place the red ball on position 3 of layer 3.
      3. Pick up the green block.
      4. Place the green block on position 4 of layer 3.

      Correction: step 4 should be "Place the green block on position 5 of layer 1."

      Hope this helps!
    goals: ["On(object_9, position_33)", "On(object_1, position_15)"]
  - id: cargo_n_09_chatty_error
    errors: true
    steps: |
      Happy to help! Here is what the robot should do:

      1. Pick up the blue ball. (It sits on position 3.)
      2. Place the blue ball on position 3 of layer 2.
      3. Pick up the red one. (Any of them is fine.)

      That's all, the red one will stay in the gripper.
    goals: ["On(object_3, position_23)"]
  - id: cargo_n_10_chatty_error
    errors: true
    steps: |
      Alright, here's my plan to tidy up the shelf:

      1. Pick up the yellow block. (from position 1 of layer 1)
      2. Place the yellow block on position 2 of layer 1.
      3. Rotate the blue block so that it faces the front. (just for neatness)
      4. Pick up the green ball.
      5. Place the green ball on position 4 of layer 1.

      All done. The shelf should look much tidier now!
    goals: ["On(object_4, position_12)", "On(object_7, position_14)"]
  - id: cargo_n_11_chatty
    steps: |
      I'd like to help, but the request isn't clear to me: there are three red objects on the map.

      QUESTION: Which red object should the robot move: the red block, the red cylinder or the red ball?
    goals: []
  # ---------------------------------------------------------------- markdown
  - id: cargo_n_12_markdown
    steps: |
      ## Plan

      1. **Pick up** the green block.
      2. **Place** the green block on **position 2 of layer 2**.
      3. **Pick up** the blue cylinder.
      4. **Place** the blue cylinder on **position 3 of layer 3**.
    goals: ["On(object_1, position_22)", "On(object_6, position_33)"]
  - id: cargo_n_13_markdown
    steps: |
      ### Steps

      | Step | Action |
      |------|--------|
      | 1 | Pick up the red block. |
      | 2 | Place the red block on position 1 of layer 3. |
      | 3 | Pick up the yellow cylinder. |
      | 4 | Place the yellow cylinder on position 3 of layer 2. |
    goals: ["On(object_5, position_31)", "On(object_8, position_23)"]
  - id: cargo_n_14_markdown
    steps: |
      ```json
      [
        "1. Pick up object 7.",
        "2. Place object 7 on position 34.",
        "3. Pick up object 2.",
        "4. Place object 2 on position 12."
      ]
      ```
    goals: ["On(object_7, position_34)", "On(object_2, position_12)"]
  - id: cargo_n_15_markdown_error
    errors: true
    steps: |
      # Steps

      - **Step 1:** Pick up the blue block.
        - *from:* position 5 of layer 3
      - **Step 2:** Place the blue block on position 2 of layer 2.
      - **Step 3:** Pick up the white ball.
        - *note:* the white ball is needed next
    goals: ["On(object_10, position_22)"]
  - id: cargo_n_16_markdown_error
    errors: true
    steps: |
      ```
      1. Pick up the green ball.
      2. Place the green ball on position 1 of layer 3.
      3. Pick up the red cylinder.
      4. Place the red cylinder on the conveyor belt.
      ```
    goals: ["On(object_7, position_31)"]
  - id: cargo_n_17_markdown
    steps: |
      ### Task: move the balls to layer 1

      **1.** Pick up the red ball.
      **2.** Place the red ball on position 2 of layer 1.
      **3.** Pick up the green ball.
      **4.** Place the green ball on position 4 of layer 1.
      **5.** Pick up the blue ball.
      **6.** Place the blue ball on position 5 of layer 1.

      ---
      *Total: 6 steps*
    goals: ["On(object_9, position_12)", "On(object_7, position_14)", "On(object_3, position_15)"]
  # ---------------------------------------------------------------- drifting
  - id: cargo_n_18_drifting
    steps: |
      1. pick_up(object_5)
      2. place(object_5, position_22)
      3. pick_up(object_4)
      4. place(object_4, position_14)
    goals: ["On(object_5, position_22)", "On(object_4, position_14)"]
  - id: cargo_n_19_drifting
    steps: |
      1) move the red cylinder from position 2 to position 5 of layer 1
      2) move the blue cylinder (the one at the left end of layer 2) to position 12
      3) fetch the yellow cylinder and set it down on position 14
    goals: ["On(object_2, position_15)", "On(object_6, position_12)", "On(object_8, position_14)"]
  - id: cargo_n_20_drifting_error
    errors: true
    steps: |
      1. pick up the green block
      2. place it on position 3 of layer 1 -- no wait, position 3 of layer 1 is taken, place it on position 4 of layer 3 instead
      3. grab the ball and put it on position 23
    goals: ["On(object_1, position_34)"]
  - id: cargo_n_21_drifting_error
    errors: true
    steps: |
      1. Pick up the red block
      2. Place on position 2 of layer 1

      Sorry, let me start over.

      1. Pick up the red block.
      2. Place it on position 3 of layer 3.
      3. Stack the blue block on top of the red block.
      4. Pick up object 1 and place it on position 4 of layer 1.
    goals: ["On(object_5, position_33)", "On(object_1, position_14)"]
  - id: cargo_n_22_drifting_error
    errors: true
    steps: |
      1. take [object_2] off the table and put it on [position_22]
      2. now grab [object_3]
      3. place [object_3] in the middle position of the table (where the red cylinder was)
      4. grab object 11 and drop it on layer 3
    goals: ["On(object_2, position_22)", "On(object_3, position_2)"]
  - id: cargo_n_23_drifting
    steps: |
      1. pikc up the blu cylinder,place it on positon 4 of layer 3
      2. Then pick the yelow cylinder & set it down on position 5 of layer 1.
      3. finally carry the green ball over to position 31
    goals: ["On(object_6, position_34)", "On(object_8, position_15)", "On(object_7, position_31)"]
  # ---------------------------------------------------------------- reasoning
  - id: cargo_n_24_reasoning
    steps: |
      <think>
      The user wants the red objects on layer 3. The red block is object 5 on position 3 of layer 1,
      the red cylinder is object 2 on position 2. The red ball is already on position 2 of layer 3.
      Free slots on layer 3: position 1, 3 and 4 of layer 3.
      </think>

      1. Pick up the red block.
      2. Place the red block on position 1 of layer 3.
      3. Pick up the red cylinder.
      4. Place the red cylinder on position 3 of layer 3.
    goals: ["On(object_5, position_31)", "On(object_2, position_33)"]
  - id: cargo_n_25_reasoning
    steps: |
      Analysis: The user wants the green block and the blue block to swap places. The green block is
      on position 1 of the table and the blue block is on position 5 of layer 3. The robot holds one
      object at a time, so the green block needs a temporary spot first: position 2 of layer 2 is free.

      Plan: park the green block, move the blue block to the table, then move the green block to
      where the blue block was.

      Answer:
      1. Pick up the green block.
      2. Place the green block on position 2 of layer 2.
      3. Pick up the blue block.
      4. Place the blue block on position 1.
      5. Pick up the green block.
      6. Place the green block on position 5 of layer 3.
    goals: ["On(object_10, position_1)", "On(object_1, position_35)"]
  - id: cargo_n_26_reasoning_error
    errors: true
    steps: |
      Reasoning: The user asked to clear the yellow block away and to move the red ball down.
      Position 4 of layer 1 is free, so the red ball can go there. The yellow block should go into
      the bin.

      Final answer:
      1. Pick up the red ball.
      2. Place the red ball on position 4 of layer 1.
      3. Pick up the yellow block.
      4. Place the yellow block in the bin.
    goals: ["On(object_9, position_14)"]
  - id: cargo_n_27_reasoning_error
    errors: true
    steps: |
      <think>
      Two things to do: the yellow cylinder goes to layer 1, and then a blue object goes next to it.
      Position 2 and position 4 of layer 1 are free.
      </think>

      Final answer:
      1. Pick up the yellow cylinder.
      2. Place the yellow cylinder on position 2 of layer 1.
      3. Pick up the blue one and place it on position 4 of layer 1.
    goals: ["On(object_8, position_12)"]
  - id: cargo_n_28_reasoning
    steps: |
      <think>
      The user says "put the ball away". There are three balls: the blue ball on position 3, the
      green ball on position 4 of layer 2 and the red ball on position 2 of layer 3. I cannot tell
      which one is meant, so I should not guess.
      </think>

      QUESTION: Which ball should the robot put away: the blue ball, the green ball or the red ball?
    goals: []
