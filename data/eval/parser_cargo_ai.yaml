scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_ai_01_terse
    steps: |
      1. Pick up the red block.
      2. Place the red block on position 3 of layer 3.
      3. Pick up the blue ball.
      4. Place the blue ball on position 4 of layer 1.
    goals: ["On(object_5, position_33)", "On(object_3, position_14)"]
  - id: cargo_ai_02_terse
    steps: |
      1. Pick up object 4.
      2. Place object 4 on position 22.
      3. Pick up object 8.
      4. Place object 8 on position 34.
    goals: ["On(object_4, position_22)", "On(object_8, position_34)"]
  - id: cargo_ai_03_terse
    steps: |
      1. Pick up the blue cylinder.
      2. Place the blue cylinder on position 3 of layer 2.
      3. Pick up the green ball.
      4. Place the green ball on position 1 of layer 2.
      5. Pick up the yellow cylinder.
    goals: ["On(object_6, position_23)", "On(object_7, position_21)", "Holding(object_8)"]
  - id: cargo_ai_04_terse_error
    errors: true
    steps: |
      1. Pick up the purple block.
      2. Place the purple block on position 2 of layer 1.
      3. Pick up the red ball.
      4. Place the red ball on position 2 of layer 1.
    goals: ["On(object_9, position_12)"]
  - id: cargo_ai_05_terse_error
    errors: true
    steps: |
      1. Pick up object 2.
      2. Place object 2 on position 6 of layer 1.
      3. Pick up object 10.
      4. Place object 10 on position 31.
    goals: ["On(object_10, position_31)"]
  - id: cargo_ai_06_terse
    steps: |
      1. Pick up the yellow block.
      2. Place the yellow block on position 2 of layer 1.
      3. Pick up the green block.
      4. Place the green block on position 1 of layer 1.
      5. Pick up the yellow block.
      6. Place the yellow block on position 5 of layer 1.
    goals: ["On(object_1, position_11)", "On(object_4, position_15)"]
  - id: cargo_ai_07_chatty
    steps: |
      Sure! Here is the plan for sorting the cargo:

      1. Pick up the red cylinder. (It is on position 2 of the table.)
      2. Place the red cylinder on position 4 of layer 3. (This slot is free.)
      3. Pick up the blue block.
      4. Place the blue block on position 2 of layer 1. (Next to the yellow block.)

      Let me know if you need anything else!
    goals: ["On(object_2, position_34)", "On(object_10, position_12)"]
  - id: cargo_ai_08_chatty
    steps: |
      Here are the steps you asked for:

      1. Pick up the green block.
      2. Place the green block on position 3 of layer 2.
      3. Pick up the red ball.
      4. Place the red ball on position 1 of layer 3.

      Correction: step 4 should be "Place the red ball on position 4 of layer 1."
    goals: ["On(object_1, position_23)", "On(object_9, position_14)"]
  - id: cargo_ai_09_chatty_error
    errors: true
    steps: |
      Of course! I'll move the ball and the cylinder for you.

      1. Pick up the blue ball. (It is on position 3 of the table.)
      2. Place the blue ball on the free position of layer 2. (There is room there.)
      3. Pick up the yellow cylinder. (On position 5 of layer 2.)
      4. Place the yellow cylinder on position 1 of layer 3.

      Happy sorting!
    goals: ["On(object_8, position_31)"]
  - id: cargo_ai_10_chatty_error
    errors: true
    steps: |
      Sure thing, here you go:

      1. Pick up object 6. (the blue cylinder)
      2. Rotate object 6 by 90 degrees. (so that it stands upright)
      3. Place object 6 on position 5 of layer 1.
      4. Pick up object 3.
      5. Place object 3 on position 2 of layer 2.

      That should do it. Let me know how it goes!
    goals: ["On(object_6, position_15)", "On(object_3, position_22)"]
  - id: cargo_ai_11_chatty
    steps: |
      Thanks for the request! There are four blocks in the scene, one on the table and three on the shelf, so I can't tell which one you mean.

      QUESTION: Which block should I move: the green, the yellow, the red or the blue one?
    goals: []
  - id: cargo_ai_12_markdown
    steps: |
      ## Plan

      1. **Pick up** the green ball.
      2. **Place** the green ball on **position 3 of layer 3**.
      3. **Pick up** the red cylinder.
      4. **Place** the red cylinder on **position 5 of layer 1**.
    goals: ["On(object_7, position_33)", "On(object_2, position_15)"]
  - id: cargo_ai_13_markdown
    steps: |
      | Step | Action |
      |------|--------|
      | 1 | Pick up the yellow cylinder |
      | 2 | Place the yellow cylinder on position 2 of layer 1 |
      | 3 | Pick up the blue ball |
      | 4 | Place the blue ball on position 4 of layer 3 |
    goals: ["On(object_8, position_12)", "On(object_3, position_34)"]
  - id: cargo_ai_14_markdown
    steps: |
      ```json
      [
        "1. Pick up object 9.",
        "2. Place object 9 on position 23.",
        "3. Pick up object 1.",
        "4. Place object 1 on position 31."
      ]
      ```
    goals: ["On(object_9, position_23)", "On(object_1, position_31)"]
  - id: cargo_ai_15_markdown
    steps: |
      ### Steps

      - **Step 1:** Pick up the red block.
        - it is on position 3 of layer 1
      - **Step 2:** Place the red block on position 2 of layer 2.
      - **Step 3:** Pick up the blue cylinder.
        - from position 1 of layer 2
      - **Step 4:** Place the blue cylinder on position 3 of layer 3.
      - **Step 5:** Pick up the green block.
    goals: ["On(object_5, position_22)", "On(object_6, position_33)", "Holding(object_1)"]
  - id: cargo_ai_16_markdown_error
    errors: true
    steps: |
      ```
      1. Pick up the yellow block.
      2. Place the yellow block on layer 4.
      3. Pick up the red ball.
      4. Place the red ball on position 2 of layer 1.
      ```
    goals: ["On(object_9, position_12)"]
  - id: cargo_ai_17_markdown_error
    errors: true
    steps: |
      **Plan**

      | # | Step |
      |---|------|
      | 1 | Pick up the blue block |
      | 2 | Shake the blue block |
      | 3 | Place the blue block on position 4 of layer 1 |
      | 4 | Pick up the orange cube |
      | 5 | Place the orange cube on position 2 of layer 2 |
    goals: ["On(object_10, position_14)"]
  - id: cargo_ai_18_drifting
    steps: |
      1. pick object_5
      2. place object_5 on position_12
      3. pick object_7 and put it on position_31
    goals: ["On(object_5, position_12)", "On(object_7, position_31)"]
  - id: cargo_ai_19_drifting
    steps: |
      1. Grab the yellow cylinder and drop it on position 4 of layer 3.
      2. Then take the blue ball, set it down on position 2 of layer 2.
      3. Move the red block from position 3 of layer 1 to position 5 of layer 1.
    goals: ["On(object_8, position_34)", "On(object_3, position_22)", "On(object_5, position_15)"]
  - id: cargo_ai_20_drifting
    steps: |
      1. pick up the gren block
      2. place it on positon 3 of layer 3 -- no wait

      Sorry, let me restart:
      1. pick up the green block
      2. place it on position 2 of layer 1
      3. fetch [object_9]
      4. set it down on [position_23]
    goals: ["On(object_1, position_12)", "On(object_9, position_23)"]
  - id: cargo_ai_21_drifting_error
    errors: true
    steps: |
      1. take object 4, carry it to position 31
      2. grab the red cylinder and drop it at the free spot on layer 3
      3. bring the blue ball to position 14
    goals: ["On(object_4, position_31)", "On(object_3, position_14)"]
  - id: cargo_ai_22_drifting_error
    errors: true
    steps: |
      1. pick up the yellow block, put it on position 22
      2. pick up the white ball
      3. put the white ball on position 23
      4. pick the blue block up and place it on position 33
    goals: ["On(object_4, position_22)", "On(object_10, position_33)"]
  - id: cargo_ai_23_drifting_error
    errors: true
    steps: |
      ok so
      1. take object 2
      2. stack it on top of object 5
      3. push object 8 to the left
      4. grab object 6 and set it down on position 12
    goals: ["On(object_6, position_12)"]
  - id: cargo_ai_24_reasoning
    steps: |
      <think>
      The user wants the red objects on layer 1. The red cylinder is on position 2 of the table and
      the red ball is on position 2 of layer 3. The red block is already on layer 1. Free slots on
      layer 1: position 2, position 4 and position 5.
      </think>
      1. Pick up the red cylinder.
      2. Place the red cylinder on position 2 of layer 1.
      3. Pick up the red ball.
      4. Place the red ball on position 4 of layer 1.
    goals: ["On(object_2, position_12)", "On(object_9, position_14)"]
  - id: cargo_ai_25_reasoning
    steps: |
      Analysis: The blue block sits on position 5 of layer 3, the top layer. The user wants it lower
      and wants to be handed the yellow cylinder.
      Plan: move the blue block to layer 2, then pick up the yellow cylinder and keep it.

      Final answer:
      1. Pick up object 10.
      2. Place object 10 on position 3 of layer 2.
      3. Pick up object 8.
    goals: ["On(object_10, position_23)", "Holding(object_8)"]
  - id: cargo_ai_26_reasoning_error
    errors: true
    steps: |
      Reasoning: The green ball is not needed any more, so it goes to the bin. The blue cylinder
      should go to the top layer.

      Answer:
      1. Pick up the green ball.
      2. Place the green ball in the bin.
      3. Pick up the blue cylinder.
      4. Place the blue cylinder on position 1 of layer 3.
    goals: ["On(object_6, position_31)"]
  - id: cargo_ai_27_reasoning_error
    errors: true
    steps: |
      <think>
      Yellow block first, it goes to layer 3. Then the red block should go where the yellow block
      was. Maybe I should check the red block's label first.
      </think>
      Answer:
      1. Pick up the yellow block.
      2. Place the yellow block on position 3 of layer 3.
      3. Scan the red block.
      4. Pick up the red block.
      5. Place the red block on position 1 of layer 1.
    goals: ["On(object_4, position_33)", "On(object_5, position_11)"]
  - id: cargo_ai_28_reasoning
    steps: |
      <think>
      The user says "put the ball away". There are three balls: the blue ball on the table, the
      green ball on layer 2 and the red ball on layer 3. I cannot tell which one is meant, and
      "away" does not name a place either.
      </think>
      QUESTION: Which ball should I put away: the blue, the green or the red one?
    goals: []
