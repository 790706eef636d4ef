scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_ad_01_terse
    steps: |
      1. Pick up the red block.
      2. Place the red block on position 2 of layer 2.
    goals: ["On(object_5, position_22)"]
  - id: cargo_ad_02_terse
    steps: |
      1. Pick up object 3.
      2. Place object 3 on position 14.
      3. Pick up object 9.
      4. Place object 9 on position 33.
    goals: ["On(object_3, position_14)", "On(object_9, position_33)"]
  - id: cargo_ad_03_terse
    steps: |
      1. Pick up the green ball.
      2. Place the green ball on position 1 of layer 3.
      3. Pick up the yellow cylinder.
      4. Place the yellow cylinder on position 4 of layer 2.
    goals: ["On(object_7, position_31)", "On(object_8, position_24)"]
  - id: cargo_ad_04_terse
    steps: |
      1. Pick up the blue block.
    goals: ["Holding(object_10)"]
  - id: cargo_ad_05_terse_error
    errors: true
    steps: |
      1. Pick up the purple block.
      2. Pick up the red cylinder.
      3. Place the red cylinder on position 15.
    goals: ["On(object_2, position_15)"]
  - id: cargo_ad_06_terse_error
    errors: true
    steps: |
      1. Pick up object 4.
      2. Place object 4 on position 6 of layer 1.
      3. Pick up object 6.
      4. Place object 6 on position 23.
    goals: ["On(object_6, position_23)"]
  - id: cargo_ad_07_chatty
    steps: |
      Sure! Here's the plan for sorting the blocks:

      1. Pick up the yellow block. (it's currently at position 1 of layer 1)
      2. Place the yellow block on position 2 of layer 1. (right next to where it was)
      3. Pick up the green block. (from the table)
      4. Place the green block on position 3 of layer 2. (this keeps all the blocks on the shelf)

      Let me know if you'd like me to adjust anything!
    goals: ["On(object_4, position_12)", "On(object_1, position_23)"]
  - id: cargo_ad_08_chatty
    steps: |
      Of course, here are the steps:

      1. Pick up the blue ball.
      2. Place the blue ball on position 4 of layer 3.
      3. Pick up the red ball.
      4. Place the red ball on position 5 of layer 1.

      Correction: step 4 should be "Place the red ball on position 3 of layer 3."

      Hope this helps!
    goals: ["On(object_3, position_34)", "On(object_9, position_33)"]
  - id: cargo_ad_09_chatty
    steps: |
      I'd love to help, but the request mentions "the cylinder" and there are three cylinders on the map (red, blue and yellow), so I need to check first.

      QUESTION: Which cylinder should I move: the red one, the blue one or the yellow one?
    goals: []
  - id: cargo_ad_10_chatty_error
    errors: true
    steps: |
      Alright, here's what the robot should do:

      1. Pick up the red cylinder. (from position 2 on the table)
      2. Place the red cylinder on position 5 of layer 1. (an empty spot)
      3. Pick up the ball. (to keep it ready for the next task)

      That should do it. Let me know if anything else is needed!
    goals: ["On(object_2, position_15)"]
  - id: cargo_ad_11_chatty_error
    errors: true
    steps: |
      Happy to help! Here's a plan:

      1. Pick up the blue cylinder. (it is on layer 2)
      2. Place the blue cylinder on position 3 of layer 3. (an empty spot on the top layer)
      3. Push the yellow block to position 2 of layer 1. (it only needs a small nudge)
      4. Pick up the green ball.
      5. Place the green ball on position 4 of layer 1.

      Done, that's everything.
    goals: ["On(object_6, position_33)", "On(object_7, position_14)"]
  - id: cargo_ad_12_chatty
    steps: |
      Here are the steps you asked for:

      1. Pick up the red block. (position 3 of layer 1)
      2. Place the red block on position 4 of layer 3.
      3. Pick up the green block.
      4. Place the green block on position 3 of layer 1. (the spot the red block just left)

      Correction: step 2 should be "Place the red block on position 3 of layer 2."

      All the blocks will be sorted after this.
    goals: ["On(object_5, position_23)", "On(object_1, position_13)"]
  - id: cargo_ad_13_markdown
    steps: |
      ## Plan

      **Task:** move the balls to layer 3.

      1. **Pick up** the blue ball
         - it is currently at position 3 on the table
      2. **Place** the blue ball on **position 1 of layer 3**
      3. **Pick up** the green ball
         - it is at position 4 of layer 2
      4. **Place** the green ball on **position 3 of layer 3**
    goals: ["On(object_3, position_31)", "On(object_7, position_33)"]
  - id: cargo_ad_14_markdown
    steps: |
      ### Steps

      | Step | Action |
      | --- | --- |
      | 1 | Pick up the yellow cylinder |
      | 2 | Place the yellow cylinder on position 2 of layer 1 |
      | 3 | Pick up the blue block |
      | 4 | Place the blue block on position 3 of layer 2 |
    goals: ["On(object_8, position_12)", "On(object_10, position_23)"]
  - id: cargo_ad_15_markdown
    steps: |
      ```json
      [
        "Pick up object 1.",
        "Place object 1 on position 22.",
        "Pick up object 2.",
        "Place object 2 on position 1."
      ]
      ```
    goals: ["On(object_1, position_22)", "On(object_2, position_1)"]
  - id: cargo_ad_16_markdown_error
    errors: true
    steps: |
      ### Steps
      ```
      1. Pick up the red ball.
      2. Place the red ball on layer 4.
      3. Pick up the yellow block.
      4. Place the yellow block on position 4 of layer 3.
      ```
    goals: ["On(object_4, position_34)"]
  - id: cargo_ad_17_markdown_error
    errors: true
    steps: |
      # Sorting plan

      1. **Pick up** the green block.
      2. **Place** the green block on *position 5 of layer 1*.
      3. **Pick up** the blue ball.
      4. **Place** the blue ball on *an empty position of layer 3*.
    goals: ["On(object_1, position_15)"]
  - id: cargo_ad_18_drifting
    steps: |
      1. grab object_5 and put it on position_14
      2. then take [object_8] -> position_15
    goals: ["On(object_5, position_14)", "On(object_8, position_15)"]
  - id: cargo_ad_19_drifting
    steps: |
      1. move the yelow block from position 1 of layer 1 to position 3 of layer 2
      2. move the blu ball from the table to position 4 of layer 3
    goals: ["On(object_4, position_23)", "On(object_3, position_34)"]
  - id: cargo_ad_20_drifting
    steps: |
      1. Take the green ball.
      2. Set it down on position 2 of layer 2 - no wait, on position 3 of layer 2.
      3. Fetch the cylinder next to the green block on the table (the red one).
      4. Drop it on position 2 of layer 2.
    goals: ["On(object_7, position_23)", "On(object_2, position_22)"]
  - id: cargo_ad_21_drifting_error
    errors: true
    steps: |
      1. pick up the red ball
      2. place it on position 31
      Sorry, let me start over.
      1. pick up the red ball and place it on position 34
      2. shake the blue cylinder to check it is empty
      3. pick up object 10 then put it on position 12
    goals: ["On(object_9, position_34)", "On(object_10, position_12)"]
  - id: cargo_ad_22_drifting_error
    errors: true
    steps: |
      1. grab the block on the table and drop it at position 2 of layer 1
      2. bring the red one to position 5 of layer 1
      3. carry the blue cylinder over to position 3 of layer 3
    goals: ["On(object_1, position_12)", "On(object_6, position_33)"]
  - id: cargo_ad_23_drifting_error
    errors: true
    steps: |
      Step 1: pick up the green ball
      Step 2: put it on position 15
      Step 3: grab object 11 and put it on position 22
      Step 4: pick up object 8
      Step 5: place it on position 31
    goals: ["On(object_7, position_15)", "On(object_8, position_31)"]
  - id: cargo_ad_24_reasoning
    steps: |
      <think>
      The user wants the red objects on layer 3. Red objects: the red cylinder (position 2), the red block (position 3 of layer 1); the red ball is already on layer 3. Free slots on layer 3: position 1, 3 and 4 of layer 3.
      </think>
      1. Pick up the red cylinder.
      2. Place the red cylinder on position 1 of layer 3.
      3. Pick up the red block.
      4. Place the red block on position 3 of layer 3.
    goals: ["On(object_2, position_31)", "On(object_5, position_33)"]
  - id: cargo_ad_25_reasoning
    steps: |
      Analysis: The blue block is on position 5 of layer 3 and should go to position 3 on the table. Position 3 is taken by the blue ball, so the ball has to move first.
      Plan: move the blue ball to layer 1, then put the blue block on position 3.

      Final answer:
      1. Pick up the blue ball.
      2. Place the blue ball on position 2 of layer 1.
      3. Pick up the blue block.
      4. Place the blue block on position 3.
    goals: ["On(object_3, position_12)", "On(object_10, position_3)"]
  - id: cargo_ad_26_reasoning
    steps: |
      <think>
      "Put the ball on the top layer" - there are three balls: the blue one on the table, the green one on layer 2 and the red one, which is already on layer 3. I cannot tell which ball is meant.
      </think>
      QUESTION: Which ball do you mean: the blue one or the green one?
    goals: []
  - id: cargo_ad_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The yellow cylinder should stand on layer 1, turned so its label faces out, and the green ball should be ready in the gripper for the next request.

      Answer:
      1. Pick up the yellow cylinder.
      2. Place the yellow cylinder on position 4 of layer 1.
      3. Rotate the yellow cylinder by 90 degrees.
      4. Pick up the green ball.
    goals: ["On(object_8, position_14)", "Holding(object_7)"]
  - id: cargo_ad_28_reasoning_error
    errors: true
    steps: |
      <think>
      Sort by colour: green things go to layer 1. The green block is on position 1 and the green ball on position 4 of layer 2. The red cylinder should be thrown out.
      </think>
      Final answer:
      1. Pick up the green block.
      2. Place the green block on position 2 of layer 1.
      3. Pick up the green ball.
      4. Place the green ball on position 4 of layer 1.
      5. Pick up the red cylinder.
      6. Place the red cylinder in the bin.
    goals: ["On(object_1, position_12)", "On(object_7, position_14)"]
