# Hand-written evaluation set E (sealed) for the cargo_sorting scene. See README.md.
scene: scenes/cargo_sorting.xml      # relative to data/
lists:
  - id: cargo_e01
    steps: |
      Sure! Here's a simple plan for the robot arm:

      1. Pick up the green block from position 1.
      2. Place it on position 2 of layer 1.

      After these two steps, the green block is on the shelf.
    goals: ["On(object_1, position_12)"]

  - id: cargo_e02
    steps: |
      Here is a possible sequence:

      Step 1: Grasp the red cylinder.
      Step 2: Put it in position 4 of layer 1.
      Step 3: Grasp the blue ball.
      Step 4: Put it in position 5 of layer 1.

      Both items will then be on the first layer of the shelf.
    goals: ["On(object_2, position_14)", "On(object_3, position_15)"]

  - id: cargo_e03
    steps: |
      The yellow cylinder is at position 5 of layer 2, the right end of the middle layer.

      - Lift the yellow cylinder off position 5 of layer 2.
      - Hold it steady until the next instruction.
    goals: ["Holding(object_8)"]

  - id: cargo_e04
    steps: |
      Here's how I'd clear the table. First, the robot grabs the blue ball from position 3 and moves it to position 3 of layer 3. Then it grabs the red cylinder from position 2 and puts it on position 1 of layer 3. After that, only the green block remains on the table.
    goals: ["On(object_3, position_33)", "On(object_2, position_31)"]

  - id: cargo_e05
    steps: |
      **Sorting plan for layer 1**

      **1.** Pick up the red block on position 3 of layer 1.
      **2.** Place it on position 2 of layer 2 — that slot is empty.
      **3.** Pick up the yellow block.
      **4.** Place it on position 12.

      After this, both cubes are in free slots on the shelf.
    goals: ["On(object_5, position_22)", "On(object_4, position_12)"]

  - id: cargo_e06
    steps: |
      If the gripper is wide enough for both spheres, this is the quickest way:

      1) Grab the green ball and the red ball.
      2) Put them on the table.

      Otherwise, two separate trips are safer.
    goals: ["On(object_7, table)", "On(object_9, table)"]

  - id: cargo_e07_unknown_object
    steps: |
      Here are the steps:

      1. Pick up the purple pyramid.
      2. Place it on position 3 of layer 2.
      3. Pick up the blue block.
      4. Place it on position 4 of layer 3.
    goals: ["On(object_10, position_34)"]
    errors: true

  - id: cargo_e08_unknown_action
    steps: |
      To build a small tower on layer 1:

      Step 1: Take the red block from position 3 of layer 1.
      Step 2: Stack it on the yellow block at position 1 of layer 1.

      The red cube will then be on top of the yellow one.
    goals: ["Holding(object_5)"]
    errors: true

  - id: cargo_e09_ambiguous
    steps: |
      Here's a quick plan:
      1. Pick up the green ball from position 4 of layer 2.
      2. Place it on position 2 of layer 2.
      3. Move the red object to position 3 of layer 3.
    goals: ["On(object_7, position_22)"]
    errors: true

  - id: cargo_e10
    steps: |
      ### Grouping the cylinders

      1. **Pick up the red cylinder** from position 2.
      2. **Place it on position 2 of layer 2**, right next to the blue cylinder.
      3. **Pick up the yellow cylinder** from position 5 of layer 2.
      4. **Place it on position 3 of layer 2**.

      All three cylinders are now side by side on layer 2.
    goals: ["On(object_2, position_22)", "On(object_8, position_23)"]

  - id: cargo_e11
    steps: |
      The blue ball is at position 3 on the table, within easy reach of the arm.

      1. Grab the blue sphere.

      Note: the ball is round, so a gentle but firm grip is best.
    goals: ["Holding(object_3)"]

  - id: cargo_e12
    steps: |
      Based on the semantic map, here is the action sequence:

      1. Pick up object 4 from position 11.
      2. Place object 4 at position 34.
      3. Pick up object 9 from position 32.
      4. Place it at position 15.
    goals: ["On(object_4, position_34)", "On(object_9, position_15)"]

  - id: cargo_e13_unknown_action
    steps: |
      Sure, here you go:

      1. Grasp the yellow block.
      2. Rotate it 90 degrees.
      3. Place it on position 5 of layer 1.
    goals: ["On(object_4, position_15)"]
    errors: true

  - id: cargo_e14
    steps: |
      Here's what I'll do with the red ball:

      1. I'll pick up the red ball from position 2 of layer 3.
      2. Then I'll put it down in position 3 of layer 3.

      It stays on the top layer, just one slot over.
    goals: ["On(object_9, position_33)"]

  - id: cargo_e15
    steps: |
      To gather both green items on layer 1:

      • Pick up the green cube from position 1.
      • Place it on position 4 of layer 1.
      • Pick up the green sphere from position 4 of layer 2.
      • Place it on position 5 of layer 1.
    goals: ["On(object_1, position_14)", "On(object_7, position_15)"]

  - id: cargo_e16
    steps: |
      (1) Lift the yellow block and the red block.
      (2) Lay them on the table.

      Both cubes are on layer 1, so this is a short reach.
    goals: ["On(object_4, table)", "On(object_5, table)"]

  - id: cargo_e17_unknown_object
    steps: |
      First, grab the white ball on the table and put it on position 4 of layer 3. Then pick up the blue cylinder and set it on position 3 of layer 2. That completes the task.
    goals: ["On(object_6, position_23)"]
    errors: true

  - id: cargo_e18
    steps: |
      ## Color sorting

      Target: red items on layer 3, blue items on layer 2.

      1. Grasp the red cylinder.
      2. Place it on position 1 of layer 3.
      3. Grasp the red block.
      4. Place it on position 3 of layer 3.
      5. Retrieve the blue ball from position 3.
      6. Set it on position 2 of layer 2.
      7. Fetch the blue block from position 5 of layer 3.
      8. Deliver it to position 3 of layer 2.

      The red ball is already on layer 3 and the blue cylinder is already on layer 2, so they stay where they are.
    goals: ["On(object_2, position_31)", "On(object_5, position_33)", "On(object_3, position_22)", "On(object_10, position_23)"]

  - id: cargo_e19
    steps: |
      Only two steps are needed:

      - Move the blue block to position 4 of layer 3.
      - Move the yellow cylinder to position 5 of layer 1.
    goals: ["On(object_10, position_34)", "On(object_8, position_15)"]

  - id: cargo_e20
    steps: |
      To swap the red cylinder and the blue ball, the arm needs a free slot as a buffer. Position 2 of layer 1 is empty, so:

      1. Pick up the red cylinder.
      2. Place it on position 2 of layer 1 for now.
      3. Pick up the blue ball.
      4. Place it on position 2.
      5. Pick up the red cylinder again.
      6. Place it on position 3.

      The two objects are now swapped on the table.
    goals: ["On(object_3, position_2)", "On(object_2, position_3)"]

  - id: cargo_e21
    steps: |
      Okay! Here's the plan:

      1. Grab object 10 (the blue block).
      2. Lay it on position 1 of layer 3.
    goals: ["On(object_10, position_31)"]

  - id: cargo_e22
    steps: |
      The robot simply needs to put the yellow cylinder on position 3 of layer 3. There is no need for any other step, since that slot is empty.
    goals: ["On(object_8, position_33)"]

  - id: cargo_e23_unknown_action
    steps: |
      Here's a plan that also cleans the slot:

      1. Pick up the blue ball from position 3.
      2. Place it on position 4 of layer 1.
      3. Wipe down position 3.
      4. Pick up the green block.
      5. Place it on position 3.
    goals: ["On(object_3, position_14)", "On(object_1, position_3)"]
    errors: true

  - id: cargo_e24
    steps: |
      Step 1 – Pick up the yellow block.
      Step 2 – Place it on position 3 of layer 2.
      Step 3 – Lift the red block and hold it.

      The red block stays in the gripper for the next task.
    goals: ["On(object_4, position_23)", "Holding(object_5)"]

  - id: cargo_e25
    steps: |
      Here is the plan:

      1. Pick up the cube on position 5 of layer 3.
      2. Place it on position 5 of layer 1.
      3. Pick up the sphere on position 3.
      4. Place it on position 3 of layer 3.
    goals: ["On(object_10, position_15)", "On(object_3, position_33)"]

  - id: cargo_e26
    steps: |
      **Goal:** the yellow block should end up in position 4 of layer 1.

      **Steps:**
      1. Grasp the yellow block (object 4) at position 1 of layer 1.
      2. Lift it slightly to clear the neighbouring slots.
      3. Set it down on position 4 of layer 1.

      **Result:** position 1 of layer 1 is free and the yellow block is in position 4 of layer 1.
    goals: ["On(object_4, position_14)"]

  - id: cargo_e27
    steps: |
      Grab the blue cylinder from position 1 of layer 2, then put it on position 4 of layer 3. The slot is empty, so there's no conflict.
    goals: ["On(object_6, position_34)"]

  - id: cargo_e28
    steps: |
      Here are the steps for the robot:

      * The robot picks up the green ball.
      * The robot places the green ball on position 2 of layer 1.
      * The robot picks up the red ball.
      * The robot places it on position 5 of layer 1.

      I hope this helps!
    goals: ["On(object_7, position_12)", "On(object_9, position_15)"]

  - id: cargo_e29
    steps: |
      1. We should first pick up the blue block from position 5 of layer 3.
      2. Next, we should drop it on position 2 of layer 1.
      3. We should then take the yellow cylinder.
    goals: ["On(object_10, position_12)", "Holding(object_8)"]

  - id: cargo_e30
    steps: |
      Step 1: Retrieve the red block.
      Step 2: Transfer it to position 5 of layer 1.
      Step 3: Collect the blue ball and deliver it to position 1 of layer 3.

      Let me know if you'd like a different arrangement!
    goals: ["On(object_5, position_15)", "On(object_3, position_31)"]
