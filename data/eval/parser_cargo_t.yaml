scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_t_01_terse
    steps: |
      1. Pick up the red block.
      2. Place the red block on position 3 of layer 3.
      3. Pick up the blue ball.
      4. Place the blue ball on position 4 of layer 1.
    goals: ["On(object_5, position_33)", "On(object_3, position_14)"]
  - id: cargo_t_02_terse
    steps: |
      1. Pick up object 4.
      2. Place object 4 on position 22.
      3. Pick up object 8.
      4. Place object 8 on position 31.
      5. Pick up object 1.
      6. Place object 1 on position 11.
    goals: ["On(object_4, position_22)", "On(object_8, position_31)", "On(object_1, position_11)"]
  - id: cargo_t_03_terse
    steps: |
      1. Pick up the green ball.
      2. Place it on position 5 of layer 1.
      3. Pick up the yellow cylinder.
      4. Place it on position 4 of layer 2.
      5. Pick up the green ball.
      6. Place it on position 3 of layer 2.
      7. Pick up the blue block.
    goals: ["On(object_8, position_24)", "On(object_7, position_23)", "Holding(object_10)"]
  - id: cargo_t_04_terse_error
    errors: true
    steps: |
      1. Pick up the green cylinder.
      2. Place the green cylinder on position 3 of layer 2.
      3. Pick up the red ball.
      4. Place the red ball on position 1 of layer 3.
    goals: ["On(object_9, position_31)"]
  - id: cargo_t_05_terse_error
    errors: true
    steps: |
      1. Pick up the yellow block.
      2. Place the yellow block on position 2 of layer 1.
      3. Push the red cylinder to the back of the table.
      4. Pick up the blue cylinder.
      5. Place the blue cylinder on position 4 of layer 3.
    goals: ["On(object_4, position_12)", "On(object_6, position_34)"]
  - id: cargo_t_06_terse
    steps: |
      1. Pick up the blue block.
      2. Place the blue block on position 33.
      3. Pick up object 2.
      4. Place object 2 on position 5 of layer 3.
    goals: ["On(object_10, position_33)", "On(object_2, position_35)"]
  - id: cargo_t_07_chatty
    steps: |
      Sure! Here's how the robot can sort the balls onto the top layer:

      1. Pick up the blue ball. (It's on position 3 of the table.)
      2. Place the blue ball on position 1 of layer 3. (This slot is free.)
      3. Pick up the green ball. (It's currently on layer 2.)
      4. Place the green ball on position 3 of layer 3.

      Let me know if you'd like the red ball moved too!
    goals: ["On(object_3, position_31)", "On(object_7, position_33)"]
  - id: cargo_t_08_chatty
    steps: |
      Of course, here is the plan:

      1. Pick up the yellow cylinder.
      2. Place the yellow cylinder on position 1 of layer 3.
      3. Pick up the yellow block.
      4. Place the yellow block on position 2 of layer 3.

      Correction: step 4 should be "Place the yellow block on position 4 of layer 3", since position 2 of layer 3 is already taken by the red ball.

      Hope this helps!
    goals: ["On(object_8, position_31)", "On(object_4, position_34)"]
  - id: cargo_t_09_chatty
    steps: |
      I'd be happy to help, but there are four blocks in the scene and the request doesn't say which one should go to layer 3.

      QUESTION: Which block should I move to layer 3: the green, the yellow, the red or the blue one?
    goals: []
  - id: cargo_t_10_chatty_error
    errors: true
    steps: |
      Alright, here are the steps:

      1. Pick up the red ball. [top layer]
      2. Place the red ball on position 5 of layer 1.
      3. Pick up the cylinder.
      4. Place the cylinder on position 3 of layer 3. (It fits there nicely.)

      That's it, the shelf should look tidier now!
    goals: ["On(object_9, position_15)"]
  - id: cargo_t_11_chatty_error
    errors: true
    steps: |
      Sure thing! Here's what the arm should do (it can reach everything from where it stands):

      1. Pick up the green block. (It's at position 1 of the table.)
      2. Place the green block on position 2 of layer 1. (free slot)
      3. Move the red cylinder to position 6 of layer 2. (right next to the yellow cylinder)
      4. Pick up the blue ball.
      5. Place the blue ball on position 1. [the green block's old spot]

      Everything should be sorted after that!
    goals: ["On(object_1, position_12)", "On(object_3, position_1)"]
  - id: cargo_t_12_chatty
    steps: |
      Okay! Below is the sequence. [All places are named as in the map.]

      1. Pick up the red ball.
      2. Place the red ball on position 4 of layer 1.
      3. Pick up the red block.
      4. Place the red block on position 3 of layer 3.
      5. Pick up the red cylinder.
      6. Place the red cylinder on position 5 of layer 1.

      Correction: step 6 should be "Place the red cylinder on position 2 of layer 2", so that it stays on the middle layer.

      That groups all the red cargo on the shelf. Let me know if anything else is needed.
    goals: ["On(object_9, position_14)", "On(object_5, position_33)", "On(object_2, position_22)"]
  - id: cargo_t_13_markdown
    steps: |
      ## Steps

      1. **Pick up** the yellow block.
         - currently on position 1 of layer 1
      2. **Place** it on **position 3 of layer 2**.
      3. **Pick up** the blue cylinder.
         - currently on position 1 of layer 2
           - the arm approaches from the front
      4. **Place** it on **position 1 of layer 3**.
    goals: ["On(object_4, position_23)", "On(object_6, position_31)"]
  - id: cargo_t_14_markdown
    steps: |
      ### Plan

      | Step | Action | Object | Place |
      |------|--------|--------|-------|
      | 1 | Pick up | green ball | — |
      | 2 | Place | green ball | position 5 of layer 1 |
      | 3 | Pick up | red block | — |
      | 4 | Place | red block | position 4 of layer 2 |
      | 5 | Pick up | object 3 | — |
      | 6 | Place | object 3 | position 3 of layer 1 |
    goals: ["On(object_7, position_15)", "On(object_5, position_24)", "On(object_3, position_13)"]
  - id: cargo_t_15_markdown
    steps: |
      Here is the plan as JSON:

      ```json
      [
        "Pick up the yellow cylinder.",
        "Place the yellow cylinder on position 2 of layer 1.",
        "Pick up the blue block.",
        "Place the blue block on position 4 of layer 1."
      ]
      ```
    goals: ["On(object_8, position_12)", "On(object_10, position_14)"]
  - id: cargo_t_16_markdown_error
    errors: true
    steps: |
      **Plan**

      ```
      1. Pick up the purple block.
      2. Place the purple block on position 4 of layer 3.
      3. Pick up the blue ball.
      4. Place the blue ball on position 2 of layer 2.
      ```
    goals: ["On(object_3, position_22)"]
  - id: cargo_t_17_markdown_error
    errors: true
    steps: |
      ## Sorting plan

      - **1.** Pick up the red cylinder.
      - **2.** Place the red cylinder on position 4 of layer 1.
      - **3.** Rotate the blue block by 90 degrees.
      - **4.** Pick up the ball on layer 2.
      - **5.** Place it on position 1 of layer 3.
    goals: ["On(object_2, position_14)", "On(object_7, position_31)"]
  - id: cargo_t_18_drifting
    steps: |
      1. pick up object_5
      2. place object_5 on position_23
      3. pick [object_9]
      4. place on [position_12]
      5. same for object_7 -> position_13
    goals: ["On(object_5, position_23)", "On(object_9, position_12)", "On(object_7, position_13)"]
  - id: cargo_t_19_drifting
    steps: |
      1. grab the yelow block and put it on position 4 of layer 3
      2. take the blu ball, drop it at position 2 of layer 2
      3. then fetch the green block and set it down on position 1 of layer 1 (the yellow block's old spot)
      4. both yellow things go to layer 3, the block is done already so put the cylinder on position 1 of layer 3
    goals: ["On(object_4, position_34)", "On(object_3, position_22)", "On(object_1, position_11)", "On(object_8, position_31)"]
  - id: cargo_t_20_drifting_error
    errors: true
    steps: |
      1. Move the red block from layer 1 to position 3 of layer 3
      2. Pick up the green ball, no wait, the green block, and put it on position 2 of layer 1
      3. carry the blue one to position 5 of layer 1
    goals: ["On(object_5, position_33)", "On(object_1, position_12)"]
  - id: cargo_t_21_drifting
    steps: |
      1. Pick up the red ball
      2. Place it on the middle
      Sorry, let me start over.
      1. Pick up the red ball.
      2. Place it on the middle position of the top layer.
      3. Pick up the blue block from the end of the top layer.
      4. Place it on the last position of the bottom layer.
    goals: ["On(object_9, position_33)", "On(object_10, position_15)"]
  - id: cargo_t_22_drifting_error
    errors: true
    steps: |
      1. move object 8 to layer 4
      2. grab the green ball n put it on position 1 of layer 3
      3. then the red cylinder -> position 22
    goals: ["On(object_7, position_31)", "On(object_2, position_22)"]
  - id: cargo_t_23_drifting_error
    errors: true
    steps: |
      1) Pick up the blue cylinder
      2) Put it in position 4 of layer 3
      3) Stack the red ball on top of the blue cylinder
      4) pick up object 11 and place it on position 2 of layer 1
      5) Pick up the yellow block and then place it on position 2 of layer 1.
    goals: ["On(object_6, position_34)", "On(object_4, position_12)"]
  - id: cargo_t_24_reasoning
    steps: |
      <think>
      The user wants all blocks on layer 3. The blue block is already on position 5 of layer 3, and the red ball is on position 2 of layer 3. Free positions on layer 3 are 1, 3 and 4. So the green block goes to position 1, the yellow block to position 3 and the red block to position 4.
      </think>
      1. Pick up the green block.
      2. Place the green block on position 1 of layer 3.
      3. Pick up the yellow block.
      4. Place the yellow block on position 3 of layer 3.
      5. Pick up the red block.
      6. Place the red block on position 4 of layer 3.
    goals: ["On(object_1, position_31)", "On(object_4, position_33)", "On(object_5, position_34)"]
  - id: cargo_t_25_reasoning
    steps: |
      Analysis: The user wants the three cylinders on layer 1. Layer 1 has free positions 2, 4 and 5 (the yellow block is on position 1 and the red block on position 3).
      Plan: move the red cylinder to position 2 of layer 1, the blue cylinder to position 4 of layer 1 and the yellow cylinder to position 5 of layer 1.

      Final answer:
      1. Pick up the red cylinder.
      2. Place the red cylinder on position 12.
      3. Pick up the blue cylinder.
      4. Place the blue cylinder on position 14.
      5. Pick up the yellow cylinder.
      6. Place the yellow cylinder on position 15.
    goals: ["On(object_2, position_12)", "On(object_6, position_14)", "On(object_8, position_15)"]
  - id: cargo_t_26_reasoning
    steps: |
      <think>
      "Put the red one on the top layer." There are three red objects: the red cylinder, the red block and the red ball. The red ball is already on layer 3, so it is either the cylinder or the block. I should not guess.
      </think>
      QUESTION: Which red object do you want on the top layer, the red cylinder or the red block?
    goals: []
  - id: cargo_t_27_reasoning_error
    errors: true
    steps: |
      Reasoning: Position 2 and position 3 of layer 2 are free. I'll move the blue ball from the table there, and a block to the other free position.

      Answer:
      1. Pick up the blue ball.
      2. Place the blue ball on position 3 of layer 2.
      3. Pick up the block.
      4. Place the block on position 2 of layer 2.
    goals: ["On(object_3, position_23)"]
  - id: cargo_t_28_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants the yellow cylinder and the green ball put away. I'd use position 2 of layer 3 for the cylinder, but that is taken by the red ball, so position 1 of layer 3. The green ball goes to the tray.
      </think>
      Final answer:
      1. Pick up the yellow cylinder.
      2. Place the yellow cylinder on position 1 of layer 3.
      3. Move the green ball to the tray.
    goals: ["On(object_8, position_31)"]
