scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_ah_01_terse
    steps: |
      1. Pick up object 5.
      2. Place it on position 22.
    goals: ["On(object_5, position_22)"]
  - id: cargo_ah_02_terse
    steps: |
      1. Pick up the blue ball.
      2. Place the blue ball on position 3 of layer 3.
      3. Pick up the green block.
      4. Place the green block on position 2 of layer 1.
    goals: ["On(object_3, position_33)", "On(object_1, position_12)"]
  - id: cargo_ah_03_terse_error
    errors: true
    steps: |
      1. Pick up object 9.
      2. Place object 9 on position 1 of layer 3.
      3. Pick up the green cylinder.
    goals: ["On(object_9, position_31)"]
  - id: cargo_ah_04_terse
    steps: |
      1. Pick up the yellow cylinder.
    goals: ["Holding(object_8)"]
  - id: cargo_ah_05_terse_error
    errors: true
    steps: |
      1. Pick up object 7.
      2. Place it on position 4 of layer 3.
      3. Pick up the yellow block.
      4. Place the yellow block on position 6 of layer 2.
    goals: ["On(object_7, position_34)"]
  - id: cargo_ah_06_chatty
    steps: |
      Sure! Here is how the arm can sort the red items:
      1. Pick up the red cylinder. (it currently sits on position 2)
      2. Place the red cylinder on position 5 of layer 1. (this slot is free)
      3. Pick up the red block.
      4. Place the red block on position 3 of layer 2.
      That should keep all the red cargo together. Let me know if you need anything else!
    goals: ["On(object_2, position_15)", "On(object_5, position_23)"]
  - id: cargo_ah_07_chatty
    steps: |
      Happy to help! Here are the steps:
      1. Pick up the blue block.
      2. Place the blue block on position 3 of layer 1.
      3. Pick up the green ball.
      4. Place the green ball on position 1 of layer 3.
      Correction: step 2 should be "Place the blue block on position 4 of layer 1."
    goals: ["On(object_10, position_14)", "On(object_7, position_31)"]
  - id: cargo_ah_08_chatty
    steps: |
      I'd be glad to help, but your request mentions "the block" and there are four blocks
      (green, yellow, red and blue) on the table and the shelf.
      QUESTION: Which block should I move to layer 2 – the green, yellow, red or blue one?
    goals: []
  - id: cargo_ah_09_chatty_error
    errors: true
    steps: |
      Of course! Here's my plan:
      1. Pick up the blue cylinder. (on layer 2)
      2. Place the blue cylinder on position 4 of layer 1.
      3. Pick up the red block.
      4. Place it on the empty position of layer 3. (any of them is fine)
      Hope this helps!
    goals: ["On(object_6, position_14)"]
  - id: cargo_ah_10_chatty_error
    errors: true
    steps: |
      Great, let's get started:
      1. Pick up the yellow block.
      2. Place the yellow block on position 3 of layer 3. (top layer, middle)
      3. Rotate the red cylinder so its label faces the camera.
      4. Pick up the green ball.
      5. Place the green ball on position 1. (the table's first slot)
      All done – the shelf should look much tidier now.
    goals: ["On(object_4, position_33)"]
  - id: cargo_ah_11_chatty
    steps: |
      Here you go:
      1. Pick up object 10. (the blue block on the top layer)
      2. Place object 10 on position 2 of layer 2.
      3. Pick up object 6.
      Note: the arm keeps holding the blue cylinder at the end, as you asked.
    goals: ["On(object_10, position_22)", "Holding(object_6)"]
  - id: cargo_ah_12_markdown
    steps: |
      ## Plan

      1. **Pick up** the red ball.
      2. **Place** the red ball on **position 4 of layer 1**.
      3. **Pick up** the yellow cylinder.
      4. **Place** the yellow cylinder on **position 2 of layer 2**.
    goals: ["On(object_9, position_14)", "On(object_8, position_22)"]
  - id: cargo_ah_13_markdown
    steps: |
      | Step | Action | Object | Place |
      |------|--------|--------|-------|
      | 1 | Pick up | the green block | |
      | 2 | Place | the green block | position 5 of layer 1 |
      | 3 | Pick up | the blue ball | |
      | 4 | Place | the blue ball | position 1 |
    goals: ["On(object_1, position_15)", "On(object_3, position_1)"]
  - id: cargo_ah_14_markdown
    steps: |
      ```json
      [
        "1. Pick up object 4.",
        "2. Place object 4 on position 3 of layer 2.",
        "3. Pick up object 2.",
        "4. Place object 2 on position 4 of layer 3."
      ]
      ```
    goals: ["On(object_4, position_23)", "On(object_2, position_34)"]
  - id: cargo_ah_15_markdown_error
    errors: true
    steps: |
      ### Steps
      - **Step 1:** Pick up the blue cylinder.
        - it stands on position 1 of layer 2
      - **Step 2:** Place the blue cylinder on layer 4.
      - **Step 3:** Pick up the red block.
        - from position 3 of layer 1
      - **Step 4:** Place the red block on position 3 of layer 3.
    goals: ["On(object_5, position_33)"]
  - id: cargo_ah_16_markdown_error
    errors: true
    steps: |
      ```
      1. Pick up the yellow block.
      2. Place the yellow block on position 5 of layer 1.
      3. Pick up the orange ball.
      ```
    goals: ["On(object_4, position_15)"]
  - id: cargo_ah_17_markdown
    steps: |
      # Sorting plan
      **Goal:** cylinders on layer 3.

      1. Pick up the *red cylinder*.
      2. Place the *red cylinder* on `position 1 of layer 3`.
      3. Pick up the *blue cylinder*.
      4. Place the *blue cylinder* on `position 3 of layer 3`.
    goals: ["On(object_2, position_31)", "On(object_6, position_33)"]
  - id: cargo_ah_18_drifting
    steps: |
      1. grab object_4
      2. drop it at position_31
      3. take object_3 and set it down on position_12
    goals: ["On(object_4, position_31)", "On(object_3, position_12)"]
  - id: cargo_ah_19_drifting
    steps: |
      1. pick up [object 7]
      2. put it on postion 4 of layer 1
      3. pick [object 8] then place it on position 5 of layr 3... sorry, position 2 of layer 2
    goals: ["On(object_7, position_14)", "On(object_8, position_22)"]
  - id: cargo_ah_20_drifting_error
    errors: true
    steps: |
      1. Grab the red cylinder
      2. set it down on a free position of layer 1
      3. move the green ball from position 4 of layer 2 to position 1 of layer 3
    goals: ["On(object_7, position_31)"]
  - id: cargo_ah_21_drifting_error
    errors: true
    steps: |
      1) fetch the blue block
      2) bring it to position 2 of layer 2
      3) stack the yellow cylinder on top of the blue block
    goals: ["On(object_10, position_22)"]
  - id: cargo_ah_22_drifting_error
    errors: true
    steps: |
      1. pick up the red ball and place it in the empty slot between the yellow block and the red block on layer 1
      2. pick up object 12
    goals: ["On(object_9, position_12)"]
  - id: cargo_ah_23_drifting
    steps: |
      1. Take the yellow block.
      2. Put it on position 2 of layer 1.
      Wait, let me redo this.
      1. Pick up the yellow block.
      2. Place it on position 4 of layer 1.
      3. Carry the green ball over to position 2 of layer 2.
    goals: ["On(object_4, position_14)", "On(object_7, position_22)"]
  - id: cargo_ah_24_reasoning
    steps: |
      <think>
      The user wants the red ball on the table. Position 3 holds the blue ball, so I first move
      the blue ball to a free slot on layer 3, then put the red ball on position 3.
      </think>
      1. Pick up the blue ball.
      2. Place the blue ball on position 4 of layer 3.
      3. Pick up the red ball.
      4. Place the red ball on position 3.
    goals: ["On(object_3, position_34)", "On(object_9, position_3)"]
  - id: cargo_ah_25_reasoning
    steps: |
      Analysis: the request "put away the ball" fits three objects: the blue ball, the green ball
      and the red ball. I cannot tell which one is meant.
      Final answer:
      QUESTION: Which ball should I put away: the blue, the green or the red one?
    goals: []
  - id: cargo_ah_26_reasoning_error
    errors: true
    steps: |
      Reasoning: The yellow items should go to layer 1. The yellow cylinder is on position 5 of
      layer 2 and the yellow block is already on layer 1. There is also a yellow ball.
      Answer:
      1. Pick up the yellow cylinder.
      2. Place the yellow cylinder on position 4 of layer 1.
      3. Pick up the yellow ball.
    goals: ["On(object_8, position_14)"]
  - id: cargo_ah_27_reasoning
    steps: |
      Plan: free the table by moving its three objects to layer 3.
      Answer:
      1. Pick up object 1.
      2. Place object 1 on position 1 of layer 3.
      3. Pick up object 2.
      4. Place object 2 on position 3 of layer 3.
      5. Pick up object 3.
      6. Place object 3 on position 4 of layer 3.
    goals: ["On(object_1, position_31)", "On(object_2, position_33)", "On(object_3, position_34)"]
  - id: cargo_ah_28_reasoning_error
    errors: true
    steps: |
      <think>
      Green block goes up; then the blue cylinder should be wiped clean before it is stored.
      </think>
      Final answer:
      1. Pick up the green block.
      2. Place the green block on position 2 of layer 2.
      3. Wipe the blue cylinder.
      4. Pick up the blue cylinder.
      5. Place the blue cylinder on position 4 of layer 1.
    goals: ["On(object_1, position_22)", "On(object_6, position_14)"]
