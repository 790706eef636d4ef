scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_l_01_terse
    steps: |
      1. Pick up the red ball.
      2. Place it on position 4 of layer 1.
    goals: ["On(object_9, position_14)"]

  - id: cargo_l_02_terse
    steps: |
      1. Pick up object 6.
      2. Place it on position 22.
      3. Pick up object 7.
      4. Place it on position 33.
    goals: ["On(object_6, position_22)", "On(object_7, position_33)"]

  - id: cargo_l_03_terse_error
    errors: true
    steps: |
      1. Pick up the green block.
      2. Place it on position 1 of layer 3.
      3. Pick up the block.
      4. Place it on position 3 of layer 3.
      5. Pick up the yellow block.
      6. Place it on position 4 of layer 3.
    goals: ["On(object_1, position_31)", "On(object_4, position_34)"]

  - id: cargo_l_04_terse
    steps: |
      1. Pick up the green block.
      2. Place it on position 2 of layer 1.
      3. Pick up the red cylinder.
      4. Place it on position 2 of layer 2.
      5. Pick up the blue ball.
      6. Place it on position 3 of layer 2.
    goals: ["On(object_1, position_12)", "On(object_2, position_22)", "On(object_3, position_23)"]

  - id: cargo_l_05_terse_error
    errors: true
    steps: |
      1. Pick up the yellow cylinder.
      2. Place it on layer 3.
      3. Push the red block to the back of layer 1.
    goals: ["On(object_8, layer_3)"]

  - id: cargo_l_06_terse
    steps: |
      QUESTION: Which ball do you want moved to the top: the blue ball, the green ball or the red ball?
    goals: []

  - id: cargo_l_07_chatty
    steps: |
      Sure! Here's a plan for the robot:

      1. Pick up the blue cylinder. (It's currently on position 1 of layer 2.)
      2. Place it on position 1 of layer 3. (That spot is free.)
      3. Pick up the blue ball.
      4. Place it on position 1 of layer 2.

      That frees the spot and puts the ball exactly where you wanted it. Let me know if you need anything else!
    goals: ["On(object_6, position_31)", "On(object_3, position_21)"]

  - id: cargo_l_08_chatty_error
    errors: true
    steps: |
      Happy to help! Here are the steps to gather all the balls on layer 1:

      1. Pick up the blue ball. [from the table]
      2. Place it on position 2 of layer 1.
      3. Pick up the green ball.
      4. Place it on position 4 of layer 1.
      5. Pick up the orange ball.
      6. Place it on position 5 of layer 1.
      7. Pick up the red ball.
      8. Place it on layer 1. [any free position will do]

      All the balls should now be together on layer 1. 😊
    goals: ["On(object_3, position_12)", "On(object_7, position_14)", "On(object_9, layer_1)"]

  - id: cargo_l_09_chatty
    steps: |
      Of course! To put the two yellow items side by side:

      1. Pick up the yellow cylinder (object 8, currently on position 5 of layer 2).
      2. Place it on position 2 of layer 1 (right next to the yellow block).

      Done — the yellow pieces will be neighbours on layer 1!
    goals: ["On(object_8, position_12)"]

  - id: cargo_l_10_chatty_error
    errors: true
    steps: |
      Sure! Here's what the robot should do:

      1. Pick up the blue block. (It's on position 5 of layer 3.)
      2. Place it on position 4 of layer 3. [one spot to the left]
      3. Scan the red ball for damage.

      I hope the red ball is fine! Just tell me if you'd like anything else moved.
    goals: ["On(object_10, position_34)"]

  - id: cargo_l_11_chatty
    steps: |
      Great idea to group the cylinders! Here's the plan:

      1. Pick up the red cylinder. (on the table, position 2)
      2. Place it on position 1 of layer 3.
      3. Pick up the blue cylinder. (position 1 of layer 2)
      4. Place it on position 3 of layer 3.
      5. Pick up the yellow cylinder. (position 5 of layer 2)
      6. Place it on position 4 of layer 3.

      All three cylinders will then sit together on the top layer. Have fun sorting!
    goals: ["On(object_2, position_31)", "On(object_6, position_33)", "On(object_8, position_34)"]

  - id: cargo_l_12_chatty
    steps: |
      Alright! Moving the green block up to the shelf:

      1. Move to the table. (The arm is fixed, so this is just a reach.)
      2. Pick up the green block.
      3. Move to the shelf.
      4. Place it on layer 2.

      That's it — one quick move! 🙂
    goals: ["On(object_1, layer_2)"]

  - id: cargo_l_13_markdown
    steps: |
      ### Plan – red objects on layer 2

      | # | Action  | Object    | Destination           |
      |---|---------|-----------|-----------------------|
      | 1 | Pick up | red block | —                     |
      | 2 | Place   | red block | position 2 of layer 2 |
      | 3 | Pick up | red ball  | —                     |
      | 4 | Place   | red ball  | position 3 of layer 2 |
    goals: ["On(object_5, position_22)", "On(object_9, position_23)"]

  - id: cargo_l_14_markdown_error
    errors: true
    steps: |
      **Steps**

      ```json
      [
        "Pick up the green ball.",
        "Place it on position 5 of layer 1.",
        "Pick up the white block.",
        "Place it on position 4 of layer 1."
      ]
      ```
    goals: ["On(object_7, position_15)"]

  - id: cargo_l_15_markdown
    steps: |
      ## Steps

      1. **Pick up** the blue block
         - it is on position 5 of layer 3
      2. **Place** it on **position 4 of layer 1**
      3. **Pick up** the yellow block
      4. **Place** it on **position 5 of layer 3**
         - the spot the blue block just left
    goals: ["On(object_10, position_14)", "On(object_4, position_35)"]

  - id: cargo_l_16_markdown_error
    errors: true
    steps: |
      ## 1. Table
      1.1 Pick up the red cylinder.
      1.2 Place it on position 2 of layer 2.

      ## 2. Cleaning
      2.1 Wipe position 2.

      ## 3. Final step
      3.1 Pick up the yellow block.
      3.2 Place it on position 2.
    goals: ["On(object_2, position_22)", "On(object_4, position_2)"]

  - id: cargo_l_17_markdown
    steps: |
      Here is the plan:

      ```text
      1. Pick up the green ball.
      2. Place it on position 1 of layer 3.
      3. Pick up the blue ball.
      4. Place it on position 3 of layer 3.
      ```
    goals: ["On(object_7, position_31)", "On(object_3, position_33)"]

  - id: cargo_l_18_drifting
    steps: |
      1. pick object_3 then place it on position_14
      2. pick object_8 -> place on position_22
      3. take object_9 and put it on position_31
      4. pick object_1; place it on position_15
    goals: ["On(object_3, position_14)", "On(object_8, position_22)", "On(object_9, position_31)", "On(object_1, position_15)"]

  - id: cargo_l_19_drifting_error
    errors: true
    steps: |
      1. Grab the yellow block (object_4) and drop it at position 22.
      2. grab the ball, put it on the top layer
      3. move the blue cylinder from position 21 to position 23
    goals: ["On(object_4, position_22)", "On(object_6, position_23)"]

  - id: cargo_l_20_drifting
    steps: |
      1. pick up red cylinder
      2. place it on position 13 -- wait, position 13 has the red block already. place it on position 15 instead
      3. take the blue cylinder and the yellow cylinder and put them both on layer 3
    goals: ["On(object_2, position_15)", "On(object_6, layer_3)", "On(object_8, layer_3)"]

  - id: cargo_l_21_drifting_error
    errors: true
    steps: |
      1. Fetch the green ball [object_7] -> deposit on position 12
      2. Push the red block a bit to the left so it sits straight
      3. carry object 10 over to position 31
    goals: ["On(object_7, position_12)", "On(object_10, position_31)"]

  - id: cargo_l_22_drifting
    steps: |
      1. Pick up the blue ball.
      2. Place it on position 1 of layer 2.

      Oops, position 1 of layer 2 already has the blue cylinder on it. Let me redo the list:

      1. Pick up the blue ball.
      2. Put it on the 2nd slot of layer 2.
      3. Pick up the yellow cylinder.
      4. Put it on the top layer.
    goals: ["On(object_3, position_22)", "On(object_8, layer_3)"]

  - id: cargo_l_23_drifting_error
    errors: true
    steps: |
      1. pick up the yelow cylinder
      2. place it on positon 3 of layer 3
      3. pick up the black cube
      4. put it on position 4 of layer 3
    goals: ["On(object_8, position_33)"]

  - id: cargo_l_24_reasoning
    steps: |
      <think>
      The user wants both green objects on layer 1. The green block is on position 1 of the table and the green ball is on position 4 of layer 2. On layer 1 the free positions are 2, 4 and 5, so I'll use 2 and 4. One object at a time.
      </think>
      1. Pick up the green block.
      2. Place it on position 2 of layer 1.
      3. Pick up the green ball.
      4. Place it on position 4 of layer 1.

      Correction: step 4 should be "Place it on position 5 of layer 1." (keeps a gap between the two green objects).
    goals: ["On(object_1, position_12)", "On(object_7, position_15)"]

  - id: cargo_l_25_reasoning_error
    errors: true
    steps: |
      Reasoning: The green cylinder and the red block should both end up on layer 3. Layer 3 has free positions 1, 3 and 4 (the red ball is on position 2 and the blue block on position 5). I'll put the green cylinder on position 3 and the red block on position 4.

      Answer:
      1. Pick up the green cylinder.
      2. Place it on position 3 of layer 3.
      3. Pick up the red block.
      4. Place it on position 4 of layer 3.
    goals: ["On(object_5, position_34)"]

  - id: cargo_l_26_reasoning
    steps: |
      Plan: The arm cannot drive, so everything is within reach. The yellow block has to go onto the table, but all three table positions are taken. First free position 3 by moving the blue ball onto layer 2 (position 3 of layer 2 is empty), then put the yellow block there.

      1. Move to the shelf.
      2. Pick up the blue ball.
      3. Place it on position 3 of layer 2.
      4. Pick up the yellow block.
      5. Place it on position 3.
      6. Move to the table.
    goals: ["On(object_3, position_23)", "On(object_4, position_3)"]

  - id: cargo_l_27_reasoning_error
    errors: true
    steps: |
      <think>
      Red block to layer 2. I'm not sure which positions of layer 2 are free, so the robot should look first. Position 2 of layer 2 should be free.
      </think>

      1. Scan layer 2 for a free position.
      2. Pick up the red block.
      3. Place it on position 2 of layer 2.
    goals: ["On(object_5, position_22)"]

  - id: cargo_l_28_reasoning
    steps: |
      Reasoning: Layer 2 currently holds three objects: the blue cylinder (position 1), the green ball (position 4) and the yellow cylinder (position 5). To empty it, move them to layer 1, which has free positions 2, 4 and 5.

      Final answer:
      1. Pick up the blue cylinder.
      2. Place it on position 2 of layer 1.
      3. Pick up the green ball.
      4. Place it on position 4 of layer 1.
      5. Pick up the yellow cylinder.
      6. Place it on position 5 of layer 1.
    goals: ["On(object_6, position_12)", "On(object_7, position_14)", "On(object_8, position_15)"]
