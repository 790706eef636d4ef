# Hand-written evaluation set C (sealed) for the cargo sorting scene.
# Written without seeing the other evaluation sets or the parser's code. See README.md:
# run only to report a final figure, never to develop or tune against.
scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_c01
    steps: |
      To move the green block onto the shelf, the robot can follow these steps:

      1. Pick up the green block from position 1.
      2. Place the green block at position 2 of layer 1.

      After that, the green block will be on the first layer of the shelf.
    goals: ["On(object_1, position_12)"]

  - id: cargo_c02
    steps: |
      Looking at the semantic map, the red cylinder (object 2) is at position 2 on the table, and layer 3 still has free slots at positions 1, 3 and 4.

      Here's the plan:

      1. Grasp the red cylinder at position 2.
      2. Move it to position 3 of layer 3.

      The red cylinder should stay upright the whole time so it doesn't roll off the shelf.
    goals: ["On(object_2, position_33)"]

  - id: cargo_c03
    steps: |
      Here's how the robot arm can handle this:

      **1. Pick up the blue ball:** The blue ball is at position 3 on the table. Grasp it gently, since it is round and may roll.

      **2. Place it on the shelf:** Set it down at position 1 of layer 3.

      **Note:** The red ball is right next to that slot, at position 2 of layer 3.
    goals: ["On(object_3, position_31)"]

  - id: cargo_c04
    steps: |
      1. Get object 4.
      2. Put it on position 22.
    goals: ["On(object_4, position_22)"]

  - id: cargo_c05
    steps: |
      Here is a sequence the arm can execute:

      1. Grab the yellow cylinder (position 5 of layer 2).
      2. Put it down at position 4 of layer 1.
      3. Grab the red block from position 3 of layer 1.
      4. Put it down at position 3 of layer 2.

      Both destination slots are empty in the current map, so there are no conflicts.
    goals: ["On(object_8, position_14)", "On(object_5, position_23)"]

  - id: cargo_c06
    steps: |
      Since the arm is fixed and both slots are within reach, this is a short task. The robot should first pick up the green ball at position 4 of layer 2, then place it on position 4 of layer 3. No other objects need to be disturbed.
    goals: ["On(object_7, position_34)"]

  - id: cargo_c07
    steps: |
      ### Plan

      1. **Red ball**
         - Pick up the red ball from position 2 of layer 3.
         - Place it at position 5 of layer 1.
      2. **Blue block**
         - Pick up the blue block from position 5 of layer 3.
         - Place it at position 2 of layer 2.

      ### Notes
      - Both target slots are empty according to the map.
    goals: ["On(object_9, position_15)", "On(object_10, position_22)"]

  - id: cargo_c08
    steps: |
      Step 1: Take the yellow block from position 1 of layer 1.
      Step 2: Put it on layer 2.
    goals: ["On(object_4, layer_2)"]

  - id: cargo_c09
    steps: |
      Sure. This clears both cylinders off layer 2:

      1. Grab the blue cylinder and the yellow cylinder from layer 2.
      2. Put them on layer 3.

      If the gripper is too small for both, repeat the steps for each cylinder separately.
    goals: ["On(object_6, layer_3)", "On(object_8, layer_3)"]

  - id: cargo_c10
    steps: |
      Object 1 (green block) and object 2 (red cylinder) are both on the table. To free up positions 1 and 2:

      1. Move object 1 and object 2 onto layer 1.

      Positions 1 and 2 on the table will then be empty.
    goals: ["On(object_1, layer_1)", "On(object_2, layer_1)"]

  - id: cargo_c11
    steps: |
      The red ball is already on layer 3, so only the red cylinder and the red block are left.

      1. Pick up the red cylinder from position 2.
      2. Place it at position 1 of layer 3.
      3. Pick up the red block from position 3 of layer 1.
      4. Place it at position 3 of layer 3.

      Now all three red objects are on layer 3.
    goals: ["On(object_2, position_31)", "On(object_5, position_33)"]

  - id: cargo_c12
    steps: |
      To accomplish this, the robot arm should grasp the green ball on position 4 of layer 2 and then put it at position 2 of layer 1. After that, it should take the blue ball from position 3 and set it at position 4 of layer 1. This way both balls end up on the bottom layer.
    goals: ["On(object_7, position_12)", "On(object_3, position_14)"]

  - id: cargo_c13
    steps: |
      Absolutely. Using the ids from the semantic map:

      1. Grasp object 10 at position 35.
      2. Transfer object 10 to position 23.
      3. Grasp object 9 at position 32.
      4. Transfer object 9 to position 15.
      5. Grasp object 6 at position 21.
      6. Transfer object 6 to position 12.
    goals: ["On(object_10, position_23)", "On(object_9, position_15)", "On(object_6, position_12)"]

  - id: cargo_c14
    steps: |
      I'm assuming "the yellow block" means object 4, since it's the only yellow block in the map.

      1. Pick up the yellow block from position 1 of layer 1
      2. Place it at position 4 of layer 3

      The slot at position 4 of layer 3 is currently empty, so there's nothing in the way.
    goals: ["On(object_4, position_34)"]

  - id: cargo_c15
    steps: |
      1. Grasp the red ball at position 2 of layer 3.
      2. Lift it up and away from the shelf.

      The red ball then stays in the gripper until the next instruction.
    goals: ["Holding(object_9)"]

  - id: cargo_c16
    steps: |
      Here are the steps to relocate the blue cylinder to the bottom layer:

      1. Grab the blue cylinder from position 1 of layer 2.
      2. Carry it down to layer 1.
      3. Place it at position 4 of layer 1.
    goals: ["On(object_6, position_14)"]

  - id: cargo_c17
    steps: |
      1. Pick object 3 and place it on position 15.
      2. Pick object 7 and place it on position 22.
      3. Pick object 1 and place it on position 31.
    goals: ["On(object_3, position_15)", "On(object_7, position_22)", "On(object_1, position_31)"]

  - id: cargo_c18
    steps: |
      Plan:
      - Grasp the green block at position 1
      - Drop it into position 3 of layer 2
    goals: ["On(object_1, position_23)"]

  - id: cargo_c19
    steps: |
      1. **Grasp the red block** at position 3 of layer 1.
      2. **Position it** at position 2 of layer 2.

      **Explanation:** The red block is object 5, and position 2 of layer 2 is free, so nothing is in the way.
    goals: ["On(object_5, position_22)"]

  - id: cargo_c20
    steps: |
      Two objects need rearranging. First, pick up the blue ball from position 3 and put it at position 5 of layer 1. Next, pick up the yellow cylinder from position 5 of layer 2 and place it on position 3, which is now free.
    goals: ["On(object_3, position_15)", "On(object_8, position_3)"]

  - id: cargo_c21
    steps: |
      Plan:
      1) Retrieve the green ball from layer 2.
      2) Deliver it to position 1 of layer 3.
      3) Then grab the yellow block so it is ready for the next task.
    goals: ["On(object_7, position_31)", "Holding(object_4)"]

  - id: cargo_c22_unknown_object
    steps: |
      Here's a plan for both blocks:

      1. Pick up the green block from position 1.
      2. Place it at position 3 of layer 2.
      3. Pick up the purple block.
      4. Place it at position 4 of layer 2.
    goals: ["On(object_1, position_23)"]
    errors: true

  - id: cargo_c23_unknown_action
    steps: |
      1. Pick up the yellow block from position 1 of layer 1.
      2. Stack it on top of the blue block at position 5 of layer 3.
    goals: ["Holding(object_4)"]
    errors: true

  - id: cargo_c24_ambiguous
    steps: |
      1. Pick up the green block from position 1.
      2. Place it at position 2 of layer 1.
      3. Move the ball to position 4 of layer 1.
    goals: ["On(object_1, position_12)"]
    errors: true

  - id: cargo_c25_unknown_action
    steps: |
      The red block only needs to shift one slot to the left.

      1. Slide the red block from position 3 of layer 1 to position 2 of layer 1.
      2. Then pick up the blue cylinder and place it at position 5 of layer 1.
    goals: ["On(object_6, position_15)"]
    errors: true
