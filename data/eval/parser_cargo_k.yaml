scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_k_01_terse
    steps: |
      1. Pick up the red ball.
      2. Place the red ball on position 2 of layer 1.
    goals: ["On(object_9, position_12)"]

  - id: cargo_k_02_terse
    steps: |
      1. Pick up object 3.
      2. Place object 3 on position 22.
      3. Pick up object 1.
      4. Place object 1 on position 33.
    goals: ["On(object_3, position_22)", "On(object_1, position_33)"]

  - id: cargo_k_03_terse_error
    errors: true
    steps: |
      1. Pick up the ball.
      2. Place the ball on position 4 of layer 1.
      3. Pick up the yellow cylinder.
      4. Place the yellow cylinder on layer 3.
    goals: ["On(object_8, layer_3)"]

  - id: cargo_k_04_terse
    steps: |
      1. Pick up the green ball.
      2. Place the green ball on position 5 of layer 1.
      3. Pick up the blue block.
    goals: ["On(object_7, position_15)", "Holding(object_10)"]

  - id: cargo_k_05_terse
    steps: |
      QUESTION: Which cylinder should go to layer 3: the red one, the blue one or the yellow one?
    goals: []

  - id: cargo_k_06_terse_error
    errors: true
    steps: |
      1. Pick up the red cylinder.
      2. Place the red cylinder on position 4 of layer 3.
      3. Stack the yellow block on the red block.
    goals: ["On(object_2, position_34)"]

  - id: cargo_k_07_chatty
    steps: |
      Sure! Here's how the robot can gather the red items on the top layer:

      1. Pick up the red block (it's currently at position 3 of layer 1).
      2. Place the red block on position 1 of layer 3.
      3. Pick up the red cylinder (on the table, position 2).
      4. Place the red cylinder on position 3 of layer 3.

      That puts all the red items together up top — the red ball is already on layer 3! Let me know if you'd like anything else.
    goals: ["On(object_5, position_31)", "On(object_2, position_33)"]

  - id: cargo_k_08_chatty_error
    errors: true
    steps: |
      Of course! Here's a plan to clear the table onto the bottom layer of the shelf:

      1. Pick up the green block.
      2. Place it on position 4 of layer 1.
      3. Pick up the red cylinder.
      4. Place it on position 2 of layer 1.
      5. Pick up the orange ball.
      6. Place it on position 5 of layer 1.

      After these steps the table will be completely empty. 🙂
    goals: ["On(object_1, position_14)", "On(object_2, position_12)"]

  - id: cargo_k_09_chatty
    steps: |
      Great idea! To make room for the blue ball at position 3 of layer 1, the red block has to move over first:

      1. Move to the shelf.
      2. Pick up the red block.
      3. Place the red block on position 4 of layer 1. (the slot right next to it is free)
      4. Move to the table.
      5. Pick up the blue ball.
      6. Place the blue ball on position 3 of layer 1.

      And that's it — the blue ball now sits where the red block was. Happy sorting!
    goals: ["On(object_5, position_14)", "On(object_3, position_13)"]

  - id: cargo_k_10_chatty_error
    errors: true
    steps: |
      Good question! Here's a simple plan to line the cylinders up on layer 2:

      1. Scan layer 2 to confirm which positions are free.
      2. Pick up the red cylinder.
      3. Place the red cylinder on position 2 of layer 2.
      4. Pick up the yellow cylinder. [it is at position 5 of layer 2]
      5. Place the yellow cylinder on position 3 of layer 2.

      Now all three cylinders stand side by side (the blue one is already at position 1 of layer 2). Hope that helps!
    goals: ["On(object_2, position_22)", "On(object_8, position_23)"]

  - id: cargo_k_11_chatty
    steps: |
      No problem! To get the blue cylinder ready for you:

      1. Pick up the blue cylinder.

      (The arm will keep holding it until you take it from the gripper.) Let me know if you need anything else!
    goals: ["Holding(object_6)"]

  - id: cargo_k_12_markdown
    steps: |
      ### Plan: move all balls to layer 1

      1. **Pick up** the blue ball.
      2. **Place** the blue ball on **position 2 of layer 1**.
      3. **Pick up** the green ball.
      4. **Place** the green ball on **position 4 of layer 1**.
      5. **Pick up** the red ball.
      6. **Place** the red ball on **position 5 of layer 1**.
    goals: ["On(object_3, position_12)", "On(object_7, position_14)", "On(object_9, position_15)"]

  - id: cargo_k_13_markdown
    steps: |
      | Step | Action  | Object       | Destination           |
      |------|---------|--------------|-----------------------|
      | 1    | Pick up | yellow block | –                     |
      | 2    | Place   | yellow block | position 1 of layer 3 |
      | 3    | Pick up | blue block   | –                     |
      | 4    | Place   | blue block   | position 3 of layer 3 |
    goals: ["On(object_4, position_31)", "On(object_10, position_33)"]

  - id: cargo_k_14_markdown_error
    errors: true
    steps: |
      ```json
      [
        "Pick up the cylinder.",
        "Place the cylinder on position 2 of layer 2.",
        "Pick up the green block.",
        "Place the green block on position 3 of layer 2."
      ]
      ```
    goals: ["On(object_1, position_23)"]

  - id: cargo_k_15_markdown
    steps: |
      ## Task: put the yellow items together on layer 1

      - **Yellow cylinder**
        1. Pick up the yellow cylinder.
        2. Place the yellow cylinder on position 2 of layer 1.
      - **Yellow block**
        - Nothing to do: the yellow block is already at position 1 of layer 1.
    goals: ["On(object_8, position_12)"]

  - id: cargo_k_16_markdown
    steps: |
      Here is the plan:

      ```text
      1. Pick up object 2
      2. Place object 2 on position 31
      3. Pick up object 6
      4. Place object 6 on position 34
      ```
    goals: ["On(object_2, position_31)", "On(object_6, position_34)"]

  - id: cargo_k_17_markdown_error
    errors: true
    steps: |
      | Steps |
      |-------|
      | Pick up the red block |
      | Place the red block on position 3 of layer 2 |
      | Push the blue ball to the edge of the table |
      | Pick up the green ball |
      | Place the green ball on position 3 of layer 3 |
    goals: ["On(object_5, position_23)", "On(object_7, position_33)"]

  - id: cargo_k_18_drifting
    steps: |
      1. grab object_9 and put it on position_14
      2. then take object_4 -> position_22
    goals: ["On(object_9, position_14)", "On(object_4, position_22)"]

  - id: cargo_k_19_drifting
    steps: |
      Steps:
      1. move to shelf
      2. pick red ball and blue ball and put them on layer 2
    goals: ["On(object_9, layer_2)", "On(object_3, layer_2)"]

  - id: cargo_k_20_drifting_error
    errors: true
    steps: |
      ok so first pick the yellow cylinder (object_8), drop it on the top layer. then grab the block and set it down on the bottom layer
    goals: ["On(object_8, layer_3)"]

  - id: cargo_k_21_drifting
    steps: |
      1. pick up blue cylinder
      2. put it on layer 1
      3. pick up green block
      4. place it on position 3 of layer 2, wait no - position 4 of layer 3
    goals: ["On(object_6, layer_1)", "On(object_1, position_34)"]

  - id: cargo_k_22_drifting_error
    errors: true
    steps: |
      1. Pick up the red ball.
      2. Place the red ball on position 2 of layer 1.

      Sorry, let me restart:

      1. Move the red ball from position 2 of layer 3 to position 4 of layer 1.
      2. Grab the white cylinder and drop it on position 2 of layer 1.
    goals: ["On(object_9, position_14)"]

  - id: cargo_k_23_drifting_error
    errors: true
    steps: |
      pick object 7 -> place on position 15; then rotate object 10 so it faces the camera; pick object 1 -> place on position 12
    goals: ["On(object_7, position_15)", "On(object_1, position_12)"]

  - id: cargo_k_24_reasoning
    steps: |
      <think>
      The user wants the blocks from layer 1 moved up to layer 2. Layer 1 holds the yellow block (position 1) and the red block (position 3). On layer 2, positions 1, 4 and 5 are taken by the blue cylinder, the green ball and the yellow cylinder, so positions 2 and 3 are free. I'll pick up the yellow block first and put it on position 2, then the red block on position 3.
      </think>
      1. Pick up the yellow block.
      2. Place the yellow block on position 2 of layer 2.
      3. Pick up the red block.
      4. Place the red block on position 3 of layer 2.
    goals: ["On(object_4, position_22)", "On(object_5, position_23)"]

  - id: cargo_k_25_reasoning
    steps: |
      Analysis: The table holds three objects (green block at position 1, red cylinder at position 2, blue ball at position 3). The user wants the table cleared onto layer 3, where positions 1, 3 and 4 are free. The arm carries one object at a time.

      Final answer:
      1. Pick up the green block.
      2. Place the green block on position 1 of layer 3.
      3. Pick up the red cylinder.
      4. Place the red cylinder on position 3 of layer 3.
      5. Pick up the blue ball.
      6. Place the blue ball on position 4 of layer 3.
    goals: ["On(object_1, position_31)", "On(object_2, position_33)", "On(object_3, position_34)"]

  - id: cargo_k_26_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants the red items next to each other on layer 2. There is a red block on layer 1 and another red item higher up on the shelf. Free positions on layer 2 are 2 and 3. Move the red block first, then the other red one.
      </think>
      1. Pick up the red block.
      2. Place the red block on position 2 of layer 2.
      3. Pick up the red one.
      4. Place it on position 3 of layer 2.
    goals: ["On(object_5, position_22)"]

  - id: cargo_k_27_reasoning_error
    errors: true
    steps: |
      Reasoning: Green items should end up together on layer 2. The green ball is already at position 4 of layer 2, so only the green block on the table has to move. The gripper must be open before grasping.

      Plan:
      1. Open the gripper.
      2. Pick up the green block.
      3. Place the green block on position 3 of layer 2.
    goals: ["On(object_1, position_23)"]

  - id: cargo_k_28_reasoning
    steps: |
      <think>
      "Put the ball away" — there are three balls: the blue ball on the table, the green ball on layer 2 and the red ball on layer 3. I can't tell which one is meant, and "away" doesn't say where. I should ask instead of guessing.
      </think>
      QUESTION: Which ball should I put away — the blue, the green or the red one?
    goals: []
