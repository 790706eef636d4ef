# Hand-written evaluation set D (sealed) for the cargo_sorting scene. See README.md.
scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_d01
    steps: |
      Great question! Based on the semantic map, the red ball is currently sitting on
      position 2 of layer 3, and position 4 of layer 1 is free.

      Here's a simple plan:

      1. Grasp the red ball.
      2. Set it down on position 4 of layer 1.

      Once released, the ball should rest securely in its new slot.
    goals: ["On(object_9, position_14)"]

  - id: cargo_d02
    steps: |
      To get the yellow block onto layer 2, the robot arm needs just two actions:

      1) Pick up object 4 from position 1 of layer 1
      2) Put it on position 23

      After step 2 the yellow block will sit in the middle of the second layer.
    goals: ["On(object_4, position_23)"]

  - id: cargo_d03
    steps: |
      I'll handle one item at a time, since the gripper has room for a single object.

      Step 1: Grab the blue ball from position 3.
      Step 2: Place it on position 5 of layer 1.
      Step 3: Grab the green cube.
      Step 4: Place it on position 4 of layer 1.

      Both pieces will then share layer 1 with the blocks that are already there.
    goals: ["On(object_3, position_15)", "On(object_1, position_14)"]

  - id: cargo_d04
    steps: |
      We should first pick the yellow cylinder off position 5 of layer 2, then put it
      down on position 3 of layer 3. That frees up the end of layer 2, so finally we can
      move the green ball over to position 5 of layer 2.
    goals: ["On(object_8, position_33)", "On(object_7, position_25)"]

  - id: cargo_d05_unknown_object
    steps: |
      Sure! Here's the sequence the arm would follow:

      1. Pick up the purple pyramid.
      2. Place it on position 3 of layer 2.
      3. Pick up the green block.
      4. Place it on position 4 of layer 3.

      Let me know if the order should be different.
    goals: ["On(object_1, position_34)"]
    errors: true

  - id: cargo_d06
    steps: |
      Here's how I would approach it:

      - Pick up the green ball and the yellow block.
      - Place them on layer 3.

      Note: layer 3 still has free slots at positions 1, 3 and 4.
    goals: ["On(object_7, layer_3)", "On(object_4, layer_3)"]

  - id: cargo_d07
    steps: |
      Just one step is needed here:

      1. Grab the ball on position 3.

      The blue ball will stay in the gripper until you tell me its destination.
    goals: ["Holding(object_3)"]

  - id: cargo_d08
    steps: |
      Alright, let's gather the cylinders on layer 1.

      • Grasp object 2 from the table.
      • Place it at position 12.
      • Grasp object 6.
      • Place it at position 14.
      • Grasp object 8.
      • Place it at position 15.

      Layer 1 will then contain all three cylinders next to the two blocks.
    goals: ["On(object_2, position_12)", "On(object_6, position_14)", "On(object_8, position_15)"]

  - id: cargo_d09
    steps: |
      The robot will grab the red cylinder from position 2 and transfer it to position 2
      of layer 2. Since the gripper is free afterwards, the robot will also grab the blue
      block on position 5 of layer 3 and transfer it to position 2.
    goals: ["On(object_2, position_22)", "On(object_10, position_2)"]

  - id: cargo_d10
    steps: |
      ### Plan for the arm

      **1.** Take the blue cylinder.
      **2.** Drop it at position 1 of layer 3.
      **3.** Take the red block.
      **4.** Drop it at position 1 of layer 2.

      Nothing else on the shelf needs to change.
    goals: ["On(object_6, position_31)", "On(object_5, position_21)"]

  - id: cargo_d11_unknown_action
    steps: |
      Here's how the arm can build a small tower:

      1. Pick up the red cube.
      2. Stack it on top of the blue block.

      Keep the motion slow so the tower stays balanced.
    goals: ["Holding(object_5)"]
    errors: true

  - id: cargo_d12
    steps: |
      No problem! The green block sits on position 1, and the blue ball is two slots
      further along, on position 3.

      Step one: Retrieve the blue ball.
      Step two: Lay it on position 4 of layer 3.
    goals: ["On(object_3, position_34)"]

  - id: cargo_d13
    steps: |
      Sure, this can be done in a single pass:

      1. Collect the red ball and the blue cylinder.
      2. Set them on the table.

      Both items will end up on the table next to the green block.
    goals: ["On(object_9, table)", "On(object_6, table)"]

  - id: cargo_d14
    steps: |
      My approach would be to lift the green cube off position 1 and carry it over to
      position 3 of layer 2. That keeps it in the middle of the layer, away from the
      blue cylinder at the left end.
    goals: ["On(object_1, position_23)"]

  - id: cargo_d15
    steps: |
      **Step 1.** Grasp the yellow cylinder on position 5 of layer 2 — it's at the far
      end of the layer.
      **Step 2.** Position it at position 5 of layer 1.

      This way the yellow items are both on the lowest layer.
    goals: ["On(object_8, position_15)"]

  - id: cargo_d16_ambiguous
    steps: |
      Okay, here is what I suggest:

      1. Pick up the yellow block.
      2. Place it on position 4 of layer 1.
      3. Move the cylinder to position 3 of layer 3.

      The shelf will look a lot tidier afterwards.
    goals: ["On(object_4, position_14)"]
    errors: true

  - id: cargo_d17
    steps: |
      Okay! Steps for the robot:

      (1) Pick the cube on position 3 of layer 1.
      (2) Bring it to position 2 of layer 2.
    goals: ["On(object_5, position_22)"]

  - id: cargo_d18
    steps: |
      Plan:
      i. Fetch the red cylinder from the table.
         (It's the only red cylinder in the scene.)
      ii. Leave it on position 1 of layer 3.
      iii. Fetch the blue ball.
      iv. Leave it on position 3 of layer 3.

      With that, the top layer is almost full.
    goals: ["On(object_2, position_31)", "On(object_3, position_33)"]

  - id: cargo_d19
    steps: |
      The two blocks on layer 1 are in the way. Move the yellow block and the red block
      to layer 3 — positions 1 and 3 there are still empty. After that, layer 1 is
      completely clear.
    goals: ["On(object_4, layer_3)", "On(object_5, layer_3)"]

  - id: cargo_d20_unknown_action
    steps: |
      Here's a plan that includes a quick cleaning step:

      1. Pick up the green ball.
      2. Polish it gently.
      3. Place it on position 1 of layer 3.
    goals: ["On(object_7, position_31)"]
    errors: true

  - id: cargo_d21
    steps: |
      This only needs a single motion:

      - Move object 10 to position 14.

      Done — object 10 ends up on layer 1.
    goals: ["On(object_10, position_14)"]

  - id: cargo_d22
    steps: |
      Got it. Here's what I'll do:

      a) I'll pick up the green ball from position 4 of layer 2.
      b) I'll put it down on position 4 of layer 3.

      If you'd rather keep the green ball on layer 2, I can choose another slot.
    goals: ["On(object_7, position_34)"]

  - id: cargo_d23
    steps: |
      1. Grasp the blue cube from layer 3.
      2. Set it on position 4 of layer 1.
      3. Grasp the yellow cube.

      The yellow cube stays in the gripper for now; we can decide where it belongs later.
    goals: ["On(object_10, position_14)", "Holding(object_4)"]

  - id: cargo_d24
    steps: |
      Sure — here's a plan:

      1. Take the red cylinder.
      2. Put it on position 2 of layer 1.
      3. Pick the red cylinder up again.
      4. Put it on position 4 of layer 1 instead, which gives it more clearance.
    goals: ["On(object_2, position_14)"]

  - id: cargo_d25
    steps: |
      - grab object 1 and object 7
      - place them on the shelf
    goals: ["On(object_1, shelf)", "On(object_7, shelf)"]

  - id: cargo_d26
    steps: |
      I'd be happy to help! Let me first summarize the relevant part of the scene:

      * The green cube is at position 1 on the table.
      * The red ball is at position 2 of layer 3.

      Here is the plan:

      1. Pick up the red ball.
      2. Place it on the table, next to the green cube.

      The red ball is then within easy reach on the table.
    goals: ["On(object_9, table)"]

  - id: cargo_d27_unknown_object
    steps: |
      Here are the steps:

      1. Grab the blue cylinder.
      2. Put it on position 3 of layer 3.
      3. Grab the orange cube.
      4. Put it on position 4 of layer 3.
    goals: ["On(object_6, position_33)"]
    errors: true

  - id: cargo_d28
    steps: |
      To clear the table, the robot should first move the green block and the red
      cylinder onto layer 2, and then move the blue ball onto layer 2 as well. The
      table will be empty afterwards.
    goals: ["On(object_1, layer_2)", "On(object_2, layer_2)", "On(object_3, layer_2)"]

  - id: cargo_d29
    steps: |
      1. **Grab the blue cylinder** on position 1 of layer 2.
         *Why:* that frees the left end of layer 2.
      2. **Deliver it to position 3 of layer 3.**
         *Why:* that slot is empty and easy to reach.
    goals: ["On(object_6, position_33)"]

  - id: cargo_d30
    steps: |
      Here's a full sort that groups the reds and the greens:

      1. Pick up the red cylinder.
      2. Place it on position 2 of layer 1.
      3. Pick up the red ball from layer 3.
      4. Place it on position 4 of layer 1.
      5. Pick up the green cube.
      6. Place it on position 2 of layer 2.
      7. Pick up the green ball.
      8. Place it on position 3 of layer 2.

      After this, layer 1 has all the red items (plus the yellow block), and the green
      items are together on layer 2.
    goals: ["On(object_2, position_12)", "On(object_9, position_14)", "On(object_1, position_22)", "On(object_7, position_23)"]
