scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_f_01_terse
    steps: |
      1. Pick up the blue ball.
      2. Place it on position 4 of layer 1.
    goals: ["On(object_3, position_14)"]

  - id: cargo_f_02_chatty
    steps: |
      Sure! Here's how the robot can gather the red items on layer 3:
      1. Pick up the red cylinder from position 2. (It's on the table.)
      2. Place it on position 1 of layer 3.
      3. Pick up the red block.
      4. Place it on position 3 of layer 3. (This keeps the red items together.)
      That should do it! Let me know if you need anything else.
    goals: ["On(object_2, position_31)", "On(object_5, position_33)"]

  - id: cargo_f_03_markdown
    steps: |
      **Plan**

      | Step | Action |
      |------|--------|
      | 1 | Pick up the yellow cylinder |
      | 2 | Place it on position 3 of layer 2 |
      | 3 | Pick up the green ball |
      | 4 | Place it on position 5 of layer 1 |
    goals: ["On(object_8, position_23)", "On(object_7, position_15)"]

  - id: cargo_f_04_drifting
    steps: |
      <think>
      The user wants the blue cube on the table. All three table positions are full:
      position 3 holds the blue ball. I'll move the ball up to position 4 of layer 3
      first, then the cube can go on position 3.
      </think>
      1. Grab the blue ball (object_3) from position 3 and drop it on position 34.
      2. Then take the blue cube (object_10) and set it down on position 3.
    goals: ["On(object_3, position_34)", "On(object_10, position_3)"]

  - id: cargo_f_05_terse_error
    steps: |
      1. Pick up the red ball.
      2. Place it on position 2 of layer 2.
      3. Push the yellow block to position 2 of layer 1.
    goals: ["On(object_9, position_22)"]
    errors: true

  - id: cargo_f_06_chatty
    steps: |
      Okay, here's the plan to put the green block onto the top layer.
      1. Go to the table. (The arm is fixed, so this just means reaching over to it.)
      2. Pick up the green block on position 1.
      3. Place it on layer 3, please.
      Done - the green block will sit on the top layer.
    goals: ["On(object_1, layer_3)"]

  - id: cargo_f_07_markdown_error
    steps: |
      ### Steps
      - **Pick up** the purple block.
      - **Place** it on position 2 of layer 2.
      - **Pick up** the blue cylinder.
      - **Place** it on position 3 of layer 2.
    goals: ["On(object_6, position_23)"]
    errors: true

  - id: cargo_f_08_drifting_error
    steps: |
      Plan: the user wants the ball moved down to the first layer, and the yellow block next to it.
      1. Grasp the ball and place it on position 15.
      2. Then grab the yellow block (object_4) and put it down on position 12.
    goals: ["On(object_4, position_12)"]
    errors: true

  - id: cargo_f_09_terse
    steps: |
      1. Pick up the yellow block.
      2. Place it on the fourth position of layer 3.
      3. Pick up the red block.
      4. Place it on the first position of layer 1.
    goals: ["On(object_4, position_34)", "On(object_5, position_11)"]

  - id: cargo_f_10_chatty_error
    steps: |
      Here is what the robot should do:
      1. Pick up the green ball from position 4 of layer 2.
      2. Place it on position 3 of layer 3. (That keeps the balls together on the top layer.)
      3. Pick up the blue block.
      4. Place it on position 6 of layer 1.
      Hope this helps!
    goals: ["On(object_7, position_33)"]  # no Holding: a pick whose place fails asks for nothing (data/eval/README.md)
    errors: true

  - id: cargo_f_11_markdown
    steps: |
      ```json
      ["Pick up the red cylinder.", "Place the red cylinder on position 12.", "Pick up the blue cylinder.", "Place the blue cylinder on position 2."]
      ```
    goals: ["On(object_2, position_12)", "On(object_6, position_2)"]

  - id: cargo_f_12_drifting
    steps: |
      1. Fetch the yellow cylinder from position 5 of layer 2.
      2. Drop it off at position 21.
      Wait - position 21 is taken by the blue cylinder. Instead:
      1. Fetch the yellow cylinder from position 5 of layer 2.
      2. Drop it off at position 22.
    goals: ["On(object_8, position_22)"]

  - id: cargo_f_13_terse_error
    steps: |
      1. Pick up the green block.
      2. Place it on position 5 of layer 1.
      3. Stack the red block on top of the green block.
    goals: ["On(object_1, position_15)"]
    errors: true

  - id: cargo_f_14_chatty
    steps: |
      Of course! I'll move the two round items from the table to the middle layer.
      1. Pick up the red cylinder and the blue ball, one after the other.
      2. Place both of them on layer 2. (Layer 2 still has free room.)
      All done - both items end up on layer 2.
    goals: ["On(object_2, layer_2)", "On(object_3, layer_2)"]

  - id: cargo_f_15_markdown_error
    steps: |
      ## Plan
      1. **Pick up** the cylinder.
      2. **Place** it on position 4 of layer 3.
      3. **Pick up** the blue block.
      4. **Place** it on position 1 of layer 3.
    goals: ["On(object_10, position_31)"]
    errors: true

  - id: cargo_f_16_drifting
    steps: |
      Reasoning: the user wants all three balls on layer 1. Free there: positions 12, 14 and 15.
      1. grab the blue ball (object_3) from position 3; put it down on position 12
      2. grab the green ball (object_7); set it down on position 14
      3. grab the red ball (object_9), then deposit the ball on position 15
    goals: ["On(object_3, position_12)", "On(object_7, position_14)", "On(object_9, position_15)"]

  - id: cargo_f_17_terse
    steps: |
      1. Approach the shelf.
      2. Pick up the blue cylinder, please.
      3. Place it on position 2 of layer 1 for me.
    goals: ["On(object_6, position_12)"]

  - id: cargo_f_18_chatty_error
    steps: |
      Alright, here's a plan:
      1. Pick up the red ball.
      2. Shake it gently. (Just to check it isn't hollow.)
      3. Place it on position 3 of layer 2.
      That's it!
    goals: ["On(object_9, position_23)"]
    errors: true

  - id: cargo_f_19_markdown
    steps: |
      **Steps to swap the green and red blocks:**
      1. Pick up the green block on position 1.
      2. Place the block on position 4 of layer 1.
      3. Pick up the red block from position 3 of layer 1.
      4. Place the block on position 1.
    goals: ["On(object_1, position_14)", "On(object_5, position_1)"]

  - id: cargo_f_20_drifting_error
    steps: |
      1. Grab the orange ball and move it to position 3 of layer 2.
      2. Take the blue ball (object_3) from position 3; set it down on position 2 of layer 1.
      Actually, step 2 should go to position 4 of layer 1 instead:
      2. Take the blue ball (object_3) from position 3; set it down on position 4 of layer 1.
    goals: ["On(object_3, position_14)"]
    errors: true

  - id: cargo_f_21_terse
    steps: |
      1. Pick up the red cylinder.
      2. Place it on the top layer.
      3. Pick up the blue ball.
      4. Place it on the second position of layer 2.
    goals: ["On(object_2, layer_3)", "On(object_3, position_22)"]

  - id: cargo_f_22_chatty
    steps: |
      Happy to help! To gather every block on layer 1, only two need to move:
      1. Pick up the green block and the blue block, one at a time.
      2. Place all of them on layer 1. (The yellow and red blocks are already there.)
      Now every block is on layer 1!
    goals: ["On(object_1, layer_1)", "On(object_10, layer_1)"]

  - id: cargo_f_23_markdown_error
    steps: |
      ### Task: clear the table

      | # | Step |
      |---|------|
      | 1 | Pick up the green block |
      | 2 | Place it on position 3 of layer 2 |
      | 3 | Wipe the table |
      | 4 | Pick up the red cylinder |
      | 5 | Place it on position 1 of layer 3 |
    goals: ["On(object_1, position_23)", "On(object_2, position_31)"]
    errors: true

  - id: cargo_f_24_drifting
    steps: |
      Plan: free position 1 of layer 2 first, then put the green ball there.
      1. Go to the shelf.
      2. Move the blue cylinder from position 1 of layer 2 to position 5 of layer 1.
      3. Pick up the green ball and place it on position 1 of layer 2.
    goals: ["On(object_6, position_15)", "On(object_7, position_21)"]

  - id: cargo_f_25_terse_error
    steps: |
      1. Pick up the green one.
      2. Place it on position 3 of layer 3.
      3. Pick up the yellow cylinder.
      4. Place it on position 2 of layer 1.
    goals: ["On(object_8, position_12)"]
    errors: true

  - id: cargo_f_26_chatty
    steps: |
      Got it. The robot will swap things around so the red ball sits on the table:
      1. Pick up object 2 (the red cylinder on position 2).
      2. Place it on position 3 of layer 2.
      3. Pick up object 9.
      4. Place it on position 2.
      The red ball now sits on the table where the cylinder was.
    goals: ["On(object_2, position_23)", "On(object_9, position_2)"]

  - id: cargo_f_27_markdown
    steps: |
      **Answer:**
      ```
      1. Go to the table.
      2. Pick up the blue ball on position 3.
      3. Place it on position 1 of layer 3, please.
      4. Pick up the yellow block.
      5. Place it on position 3.
      ```
    goals: ["On(object_3, position_31)", "On(object_4, position_3)"]

  - id: cargo_f_28_drifting_error
    steps: |
      <think>User wants the red block on layer 2 with its label facing out, and the yellow cylinder lower down.</think>
      1. Relocate the red block (object_5) to position 2 of layer 2.
      2. Rotate the red block so its label faces out.
      3. Grab the yellow cylinder then set it down on position 4 of layer 1.
    goals: ["On(object_5, position_22)", "On(object_8, position_14)"]
    errors: true
