scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_i_01_terse
    steps: |
      1. Pick up the green block.
      2. Place the green block on position 2 of layer 1.
    goals: ["On(object_1, position_12)"]

  - id: cargo_i_02_chatty
    steps: |
      Sure! Here's how I'll move both balls up to the top layer:

      1. Pick up the blue ball (it's currently sitting on position 3 of the table).
      2. Place the blue ball on position 1 of layer 3.
      3. Pick up the green ball (from position 4 of layer 2).
      4. Place the green ball on position 3 of layer 3.

      That leaves the red ball where it already is, so all three balls end up together on layer 3. Let me know if you'd like anything else!
    goals: ["On(object_3, position_31)", "On(object_7, position_33)"]

  - id: cargo_i_03_markdown
    steps: |
      Here is the plan:

      | Step | Action |
      |------|--------|
      | 1 | Pick up the red cylinder |
      | 2 | Place the red cylinder on position 2 of layer 2 |
      | 3 | Pick up the blue ball |
      | 4 | Place the blue ball on position 4 of layer 1 |
    goals: ["On(object_2, position_22)", "On(object_3, position_14)"]

  - id: cargo_i_04_drifting
    steps: |
      ok here goes
      1. grab the yellow cylinder [object_8] and drop it in the free spot between the yellow block and the red block on layer 1
      2. then grab the yellow block -> set it down on position 14
    goals: ["On(object_8, position_12)", "On(object_4, position_14)"]

  - id: cargo_i_05_reasoning
    steps: |
      <think>
      The user wants the red ball on the table. The red ball is object 9, on position 2 of layer 3. The table has three positions and all of them are taken: the green block on position 1, the red cylinder on position 2, the blue ball on position 3. So one has to be cleared first. The blue ball is the simplest to move; position 3 of layer 2 is free. Then the red ball can go on position 3.
      </think>

      1. Pick up the blue ball.
      2. Place the blue ball on position 3 of layer 2.
      3. Pick up the red ball.
      4. Place the red ball on position 3.
    goals: ["On(object_3, position_23)", "On(object_9, position_3)"]

  - id: cargo_i_06_terse_error
    steps: |
      1. Pick up the red block.
      2. Place the red block on position 3 of layer 2.
      3. Pick up the white block.
      4. Place the white block on position 4 of layer 3.
    goals: ["On(object_5, position_23)"]
    errors: true

  - id: cargo_i_07_chatty_error
    steps: |
      Of course! I'll clear position 1, clean it, and then put the red cylinder there.

      1. Pick up the green block.
      2. Place the green block on position 4 of layer 3. (There's plenty of room on the top layer.)
      3. Wipe position 1 with the cloth.
      4. Pick up the red cylinder.
      5. Place the red cylinder on position 1.

      All done - the red cylinder will be sitting on a clean spot!
    goals: ["On(object_1, position_34)", "On(object_2, position_1)"]
    errors: true

  - id: cargo_i_08_markdown
    steps: |
      ```json
      [
        "Pick up the blue cylinder",
        "Place the blue cylinder on position 4 of layer 3",
        "Pick up the red block",
        "Place the red block on position 2 of layer 2"
      ]
      ```
    goals: ["On(object_6, position_34)", "On(object_5, position_22)"]

  - id: cargo_i_09_drifting_error
    steps: |
      1. move to the shelf
      2. grab the ball and drop it on position 12
      3. grab object_8 -> put it on position 31
    goals: ["On(object_8, position_31)"]
    errors: true

  - id: cargo_i_10_reasoning
    steps: |
      Plan: The user wants every red object on layer 3. The red objects are the red cylinder (on the table), the red block (position 3 of layer 1) and the red ball, which is already on position 2 of layer 3. Layer 3 has positions 1, 3 and 4 free, so the cylinder goes to position 1 and the block to position 3, on either side of the ball.

      Final answer:
      1. Pick up the red cylinder.
      2. Place the red cylinder on position 1 of layer 3.
      3. Pick up the red block.
      4. Place the red block on position 3 of layer 3.
    goals: ["On(object_2, position_31)", "On(object_5, position_33)"]

  - id: cargo_i_11_terse
    steps: |
      1. Go to the table.
      2. Pick up the blue ball.
      3. Approach the shelf.
      4. Place the blue ball on position 5 of layer 1.
    goals: ["On(object_3, position_15)"]

  - id: cargo_i_12_chatty
    steps: |
      Happy to help! Every position on the table is taken, so I'll make room first.

      1. Pick up the green block. [It's on position 1, the spot you want.]
      2. Place the green block on position 4 of layer 1. [Layer 1 still has free spots.]
      3. Pick up the yellow block.
      4. Place the yellow block on position 1.

      The yellow block will then be on the table. Just say the word if you'd like the green block moved somewhere else!
    goals: ["On(object_1, position_14)", "On(object_4, position_1)"]

  - id: cargo_i_13_markdown_error
    steps: |
      ### Plan

      - **Step 1:** Pick up the blue block.
      - **Step 2:** Place the blue block on position 3 of layer 2.
      - **Step 3:** Push the yellow cylinder to the back of position 5 of layer 2.
      - **Step 4:** Pick up the red ball.
      - **Step 5:** Place the red ball on position 5 of layer 3.
    goals: ["On(object_10, position_23)", "On(object_9, position_35)"]
    errors: true

  - id: cargo_i_14_drifting
    steps: |
      1. grab object_5 (red block)
      2. put it on position 2 -- wait, position 2 already has the red cylinder on it. drop it on position 2 of layer 2 instead.
      3. then grab the yellow block and set it down where the red block was, position 13
    goals: ["On(object_5, position_22)", "On(object_4, position_13)"]

  - id: cargo_i_15_reasoning_error
    steps: |
      Reasoning: The request mentions two things, the orange ball and the red block, both to go on layer 2. The red block is on position 3 of layer 1. Layer 2 has free spots at positions 2 and 3. I'll move the red block first and then put the orange ball next to it.

      Answer:
      1. Pick up the red block.
      2. Place the red block on position 2 of layer 2.
      3. Pick up the orange ball.
      4. Place the orange ball on position 3 of layer 2.
    goals: ["On(object_5, position_22)"]
    errors: true

  - id: cargo_i_16_terse
    steps: |
      1. Pick up the green ball.
      2. Place the green ball on position 1 of layer 3.
      3. Pick up the blue cylinder.
      4. Place the blue cylinder on position 3 of layer 3.
      5. Pick up the yellow cylinder.
      6. Place the yellow cylinder on position 4 of layer 3.
    goals: ["On(object_7, position_31)", "On(object_6, position_33)", "On(object_8, position_34)"]

  - id: cargo_i_17_chatty_error
    steps: |
      Sure thing! Here's the sequence:

      1. Pick up the blue ball.
      2. Place the blue ball on position 2 of layer 1 (the gap next to the yellow block).
      3. Pick up the block on layer 1.
      4. Place it on position 4 of layer 2.

      That should do it. Let me know if you want anything else rearranged.
    goals: ["On(object_3, position_12)"]
    errors: true

  - id: cargo_i_18_markdown
    steps: |
      **Plan: green objects side by side on layer 1**

      ```
      1. Pick up the green block
      2. Place the green block on position 4 of layer 1
      3. Pick up the green ball
      4. Place the green ball on position 5 of layer 1
      ```
    goals: ["On(object_1, position_14)", "On(object_7, position_15)"]

  - id: cargo_i_19_drifting_error
    steps: |
      1) pick up red cylinder -> turn it upside down -> put it down on position 23
      2) transfer object 3 onto position 2
    goals: ["On(object_2, position_23)", "On(object_3, position_2)"]
    errors: true

  - id: cargo_i_20_reasoning
    steps: |
      <think>
      Yellow things: the yellow block (object 4) on position 1 of layer 1 and the yellow cylinder (object 8) on position 5 of layer 2. "Together on layer 2": the cylinder is already there. The spot next to it is position 4 of layer 2, but the green ball sits there. I could use position 3 of layer 2, but then they wouldn't be side by side. Better: move the green ball up to layer 3 (position 1 of layer 3 is free), then put the yellow block on position 4 of layer 2.
      </think>
      1. Pick up the green ball.
      2. Place the green ball on position 1 of layer 3.
      3. Pick up the yellow block.
      4. Place the yellow block on position 4 of layer 2.
    goals: ["On(object_7, position_31)", "On(object_4, position_24)"]

  - id: cargo_i_21_terse_error
    steps: |
      1. Pick up the red ball.
      2. Place the red ball on position 4 of layer 1.
      3. Stack the blue block on the red ball.
      4. Pick up the green block.
      5. Place the green block on position 3 of layer 3.
    goals: ["On(object_9, position_14)", "On(object_1, position_33)"]
    errors: true

  - id: cargo_i_22_chatty
    steps: |
      Of course! Here's what the arm will do:

      1. Pick up the red block.
      2. Place the red block on position 3 of layer 3. (That's the middle of the top layer.)
      3. Move back to the table. (Returning to the rest position.)

      Let me know when you need the next move!
    goals: ["On(object_5, position_33)"]

  - id: cargo_i_23_markdown_error
    steps: |
      ## Tidying the table

      - **Clear the table**
        - Pick up the green block
        - Place the green block on position 1 of layer 3
        - Pick up the red cylinder
        - Place the red cylinder on position 3 of layer 3
      - **Clean**
        - Dust off position 1 and position 2
      - **Set up**
        - Pick up the blue ball
        - Place the blue ball on position 1
    goals: ["On(object_1, position_31)", "On(object_2, position_33)", "On(object_3, position_1)"]
    errors: true

  - id: cargo_i_24_drifting
    steps: |
      1. grab the blue block from the table
      2. put it on layer 1
      hmm no, the blue block isn't on the table, that's the blue ball. starting over:
      1. pick up object_10
      2. set it on position 12
      3. pick up object_4 and drop it on position 35
    goals: ["On(object_10, position_12)", "On(object_4, position_35)"]

  - id: cargo_i_25_reasoning_error
    steps: |
      Reasoning: There's a cylinder on layer 2 that the user wants brought down to layer 1, and the red ball should take a free spot on layer 2. Layer 1 has position 2 free and layer 2 has position 3 free, so both moves fit without touching anything else.

      Final answer:
      1. Pick up the cylinder on layer 2.
      2. Place it on position 2 of layer 1.
      3. Pick up the red ball.
      4. Place the red ball on position 3 of layer 2.
    goals: ["On(object_9, position_23)"]
    errors: true

  - id: cargo_i_26_terse
    steps: |
      1. Pick up object 9.
      2. Place object 9 on position 22.
      3. Pick up object 2.
      4. Place object 2 on position 32.
    goals: ["On(object_9, position_22)", "On(object_2, position_32)"]

  - id: cargo_i_27_chatty_error
    steps: |
      Alright, here's what the arm should do:

      1. Go to the shelf.
      2. Pick up the yellow block (position 1 of layer 1).
      3. Place the yellow block on position 2 of layer 2.
      4. Open the gripper and back away from the shelf. [So it doesn't knock anything over.]
      5. Pick up the green ball.
      6. Place the green ball on position 3 of layer 2, next to the yellow block.

      Hope that works for you!
    goals: ["On(object_4, position_22)", "On(object_7, position_23)"]
    errors: true

  - id: cargo_i_28_markdown
    steps: |
      All blue objects to layer 1:

      | Step | Action | Object | Destination |
      |------|--------|--------|-------------|
      | 1 | Pick up | blue ball | - |
      | 2 | Place | blue ball | position 2 of layer 1 |
      | 3 | Pick up | blue cylinder | - |
      | 4 | Place | blue cylinder | position 4 of layer 1 |
      | 5 | Pick up | blue block | - |
      | 6 | Place | blue block | position 5 of layer 1 |
    goals: ["On(object_3, position_12)", "On(object_6, position_14)", "On(object_10, position_15)"]
