scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_af_01_terse
    steps: |
      1. Pick up the red block.
      2. Place it on position 2 of layer 2.
    goals: ["On(object_5, position_22)"]
  - id: cargo_af_02_terse
    steps: |
      1. Pick up object 4.
      2. Place it on position 15.
      3. Pick up object 9.
      4. Place it on position 33.
    goals: ["On(object_4, position_15)", "On(object_9, position_33)"]
  - id: cargo_af_03_terse_error
    errors: true
    steps: |
      1. Pick up the blue ball.
      2. Place it on position 14.
      3. Pick up the green cylinder.
    goals: ["On(object_3, position_14)"]
  - id: cargo_af_04_terse
    steps: |
      1. Pick up object 10.
      2. Place it on position 31.
      3. Pick up the yellow cylinder.
      4. Place it on position 12.
    goals: ["On(object_10, position_31)", "On(object_8, position_12)"]
  - id: cargo_af_05_terse_error
    errors: true
    steps: |
      1. Pick up the red cylinder.
      2. Place it on position 4.
      3. Pick up the green ball.
      4. Place it on position 23.
    goals: ["On(object_7, position_23)"]
  - id: cargo_af_06_terse
    steps: |
      1. Pick up the green block.
      2. Place it on position 34.
      3. Pick up the blue cylinder.
      4. Place it on position 1.
      5. Pick up the red ball.
    goals: ["On(object_1, position_34)", "On(object_6, position_1)", "Holding(object_9)"]
  - id: cargo_af_07_chatty
    steps: |
      Sure! Here is a plan the robot can follow:

      1. Pick up the red ball. (It is on position 2 of layer 3.)
      2. Place it on position 2 of layer 2. (This slot is free.)
      3. Pick up the yellow block. (From position 1 of layer 1.)
      4. Place it on position 4 of layer 1.

      That should sort everything as you asked. Let me know if you need anything else!
    goals: ["On(object_9, position_22)", "On(object_4, position_14)"]
  - id: cargo_af_08_chatty
    steps: |
      Okay, here's what I'd suggest:

      1. Pick up the blue block. [top layer, far right]
      2. Place it on position 1 of layer 3.
      3. Pick up the green block. [on the table]
      4. Place it on position 2 of layer 2.

      Correction: step 4 should be "Place it on position 3 of layer 3."

      Hope this helps!
    goals: ["On(object_10, position_31)", "On(object_1, position_33)"]
  - id: cargo_af_09_chatty
    steps: |
      I'd love to help with that, but the request could mean several different objects, so I need to check first.

      QUESTION: Which block should I move: the green, the yellow, the red or the blue one?
    goals: []
  - id: cargo_af_10_chatty_error
    errors: true
    steps: |
      Here you go:

      1. Pick up the yellow cylinder. (It is on the second layer.)
      2. Place it on an empty position of layer 2. (Any free one will do.)
      3. Pick up the red block.
      4. Place it on position 4 of layer 1. (Right next to where the yellow block is.)

      Done! The shelf should look tidier now.
    goals: ["On(object_5, position_14)"]
  - id: cargo_af_11_chatty_error
    errors: true
    steps: |
      Great question! This is how I would handle it:

      1. Pick up the blue cylinder. (Currently on position 1 of layer 2.)
      2. Place it on position 3 of layer 3.
      3. Push the red cylinder to the back of the table. (So it is out of the way.)

      Let me know if you'd like me to adjust anything.
    goals: ["On(object_6, position_33)"]
  - id: cargo_af_12_chatty
    steps: |
      Sure thing! Here are the steps:

      1. Pick up the green ball. (middle shelf)
      2. Place it on position 1 of layer 3.
      3. Pick up the yellow cylinder.
      4. Place it on position 4 of layer 3.

      Correction: step 2 should be "Place it on position 12."

      All done, enjoy!
    goals: ["On(object_7, position_12)", "On(object_8, position_34)"]
  - id: cargo_af_13_markdown
    steps: |
      ## Plan

      1. **Pick up** the **red cylinder**.
      2. **Place** it on **position 3 of layer 2**.
      3. **Pick up** the **blue ball**.
      4. **Place** it on **position 1 of layer 3**.
    goals: ["On(object_2, position_23)", "On(object_3, position_31)"]
  - id: cargo_af_14_markdown
    steps: |
      ### Steps

      | Step | Action | Target |
      |------|--------|--------|
      | 1 | Pick up object 4 | - |
      | 2 | Place it on position 22 | position 22 |
      | 3 | Pick up object 8 | - |
      | 4 | Place it on position 14 | position 14 |
    goals: ["On(object_4, position_22)", "On(object_8, position_14)"]
  - id: cargo_af_15_markdown
    steps: |
      Here is the plan as JSON:

      ```json
      [
        "1. Pick up the green block.",
        "2. Place it on position 15.",
        "3. Pick up the red ball.",
        "4. Place it on position 1."
      ]
      ```
    goals: ["On(object_1, position_15)", "On(object_9, position_1)"]
  - id: cargo_af_16_markdown_error
    errors: true
    steps: |
      # Task plan

      - **Step 1**: Pick up the blue block.
        - it is on position 5 of layer 3
      - **Step 2**: Place it on position 6 of layer 3.
      - **Step 3**: Pick up the yellow block.
        - from position 1 of layer 1
      - **Step 4**: Place it on position 3 of layer 3.
    goals: ["On(object_4, position_33)"]
  - id: cargo_af_17_markdown_error
    errors: true
    steps: |
      ```
      1. Pick up the red ball.
      2. Place it on position 4 of layer 3.
      3. Pick up the purple ball.
      ```
    goals: ["On(object_9, position_34)"]
  - id: cargo_af_18_drifting
    steps: |
      1. grab object_5 and put it on position_22
      2. then take [object_7] -> [position_14]
    goals: ["On(object_5, position_22)", "On(object_7, position_14)"]
  - id: cargo_af_19_drifting
    steps: |
      1. pick up teh yelow cylinder
      2. put it down on postion 3 of layer 3
      3. grab the blu ball
      4. set it down on position 12
    goals: ["On(object_8, position_33)", "On(object_3, position_12)"]
  - id: cargo_af_20_drifting
    steps: |
      1. Pick up the red ball - no wait, the red cylinder.
      2. Move it to position 15.
      3. Move the green block from position 1 to position 31.
    goals: ["On(object_2, position_15)", "On(object_1, position_31)"]
  - id: cargo_af_21_drifting_error
    errors: true
    steps: |
      1. fetch object 6
      2. drop it in the bin
      3. grab the green ball, put it on position 31
    goals: ["On(object_7, position_31)"]
  - id: cargo_af_22_drifting_error
    errors: true
    steps: |
      1. Pick up the red block
      2. Place it on position 12
      Actually let me start over, ignore the list above:
      1. take the blue block
      2. set it down on position 22
      3. grab the cylinder
    goals: ["On(object_10, position_22)"]
  - id: cargo_af_23_drifting_error
    errors: true
    steps: |
      1) carry the green ball to position 34
      2) rotate the red block 90 degrees
      3) bring object 9 over to position 12
    goals: ["On(object_7, position_34)", "On(object_9, position_12)"]
  - id: cargo_af_24_reasoning
    steps: |
      <think>
      The user wants the red block on the top layer and the blue ball on layer 1.
      The red block is object 5 on position 13. Position 31 is free. The blue ball is
      object 3 on position 3 of the table; position 14 is free.
      </think>
      1. Pick up the red block.
      2. Place it on position 1 of layer 3.
      3. Pick up the blue ball.
      4. Place it on position 4 of layer 1.
    goals: ["On(object_5, position_31)", "On(object_3, position_14)"]
  - id: cargo_af_25_reasoning
    steps: |
      Plan: the yellow block must go to the free position 2 of layer 1, and the user
      wants the robot to end up holding the green ball so it can hand it over.

      Final answer:
      1. Pick up the yellow block.
      2. Place it on position 2 of layer 1.
      3. Pick up the green ball.
    goals: ["On(object_4, position_12)", "Holding(object_7)"]
  - id: cargo_af_26_reasoning
    steps: |
      <think>
      The user says "put the cylinder on the table". There are three cylinders: the red
      one (already on the table), the blue one and the yellow one. I cannot tell which
      one is meant, so I should ask.
      </think>
      QUESTION: Which cylinder do you want on the table, the blue one or the yellow one?
    goals: []
  - id: cargo_af_27_reasoning_error
    errors: true
    steps: |
      Analysis: the blue cylinder should go to the top, and the green block to layer 2.
      Position 3 of layer 2 is free.

      Answer:
      1. Pick up the blue cylinder.
      2. Place it on position 1 of layer 4.
      3. Pick up the green block.
      4. Place it on position 3 of layer 2.
    goals: ["On(object_1, position_23)"]
  - id: cargo_af_28_reasoning_error
    errors: true
    steps: |
      Reasoning: first clean the table, then move the red cylinder to the free position 2
      of layer 1.

      Final answer:
      1. Wipe the table.
      2. Pick up the red cylinder.
      3. Place it on position 12.
    goals: ["On(object_2, position_12)"]
