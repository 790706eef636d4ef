# Hand-written evaluation set B (written after the parser was frozen): answers of the kind a chat
# model gives to "how should the arm do X?" for the cargo sorting map, with the goal conditions
# they mean. Written independently of set A and of the corpus templates. Never train or tune on it.
scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_b01
    steps: |
      Looking at the semantic map, there are three red objects: the red cylinder at position 2 on the table, the red block at position 3 of layer 1, and the red ball, which already sits at position 2 of layer 3. Layer 3 still has free slots at position 1 of layer 3 and position 3 of layer 3, so only two objects still need a new slot.

      1. **Pick up the red cylinder** from position 2.
      2. **Place it on position 1 of layer 3.**
      3. **Grab the red block** on position 3 of layer 1.
      4. **Put it down on position 3 of layer 3.**

      After this, every red item is on the top layer.
    goals: ["On(object_2, position_31)", "On(object_5, position_33)"]

  - id: cargo_b02
    steps: |
      1. Grasp object 3.
      2. Transfer it to position 2 of layer 2.
    goals: ["On(object_3, position_22)"]

  - id: cargo_b03
    steps: |
      The table currently has three items on it: the green block, the red cylinder and the blue ball. Layer 1 has exactly three empty slots (position 2, 4 and 5 of layer 1), so all of them fit there.

      I'd do it in three trips of the arm. Start by grabbing the green block from position 1 and setting it on position 2 of layer 1. Once that's done, pick up the red cylinder and put it on position 4 of layer 1. For the last trip, lift the blue ball off position 3 and drop it onto position 5 of layer 1. At the end the table is empty and layer 1 is full.
    goals: ["On(object_1, position_12)", "On(object_2, position_14)", "On(object_3, position_15)"]

  - id: cargo_b04
    steps: |
      Sure — there are two separate jobs here.

      **Yellow block → layer 2**
        - Grasp the yellow block (currently at position 1 of layer 1).
        - Place it on position 3 of layer 2.

      **Green ball → layer 3**
        - Take the green ball from position 4 of layer 2.
        - Carry it to position 4 of layer 3.

      Both target slots are empty in the map, so there should be no collisions.
    goals: ["On(object_4, position_23)", "On(object_7, position_34)"]

  - id: cargo_b05
    steps: |
      Layer 2 has two empty slots, position 2 of layer 2 and position 3 of layer 2. The red block and the green block are good candidates for them.

      ### Step 1
      Take the red block from position 3 of layer 1.

      ### Step 2
      Position it at position 2 of layer 2.

      ### Step 3
      Fetch the green cube sitting on position 1.

      ### Step 4
      Set it down at position 3 of layer 2.

      Layer 2 is now completely filled.
    goals: ["On(object_5, position_22)", "On(object_1, position_23)"]

  - id: cargo_b06
    steps: |
      Here's the sequence in table form:

      | # | Instruction |
      |---|-------------|
      | 1 | Pick up the blue cylinder from position 1 of layer 2 |
      | 2 | Put it on position 4 of layer 1 |
      | 3 | Grab the yellow cylinder from position 5 of layer 2 |
      | 4 | Put it on position 1 of layer 2 |

      Row 4 only works after row 1, because position 1 of layer 2 has to be empty first.
    goals: ["On(object_6, position_14)", "On(object_8, position_21)"]

  - id: cargo_b07
    steps: |
      Great question! Grouping by shape means the cylinders end up together on layer 2 and the balls together on layer 3. Two of the cylinders (blue and yellow) are already on layer 2, and the red ball is already on layer 3, so three objects remain:

      1. Pick up the cylinder on position 2.
      2. Place it at position 3 of layer 2.
      3. Next, grab the blue sphere from position 3.
      4. Set it down on position 3 of layer 3.
      5. Then take the green ball.
      6. Leave it on position 4 of layer 3.

      Tip: spheres roll easily, so slower arm speeds near the slot edges are safer.
    goals: ["On(object_2, position_23)", "On(object_3, position_33)", "On(object_7, position_34)"]

  - id: cargo_b08
    steps: |
      Easy one: grab object 10 and put it on layer 1.
    goals: ["On(object_10, layer_1)"]

  - id: cargo_b09
    steps: |
      Plan:
      - Pick up the yellow block and the yellow cylinder.
      - Put them both on layer 3.
      (Both fit, since layer 3 still has three free slots.)
    goals: ["On(object_4, layer_3)", "On(object_8, layer_3)"]

  - id: cargo_b10
    steps: |
      Let me think this through. The goal is to have the green block at position 3 of layer 1, but that slot is occupied by the red block, so the red block needs a new home first. Position 5 of layer 1 is free, so that works.

      Steps:
      1 - Grasp the red block on position 3 of layer 1.
      2 - Move it over to position 5 of layer 1.
      3 - Grasp the block on position 1.
      4 - Move it to position 3 of layer 1.
    goals: ["On(object_5, position_15)", "On(object_1, position_13)"]

  - id: cargo_b11
    steps: |
      Two things are needed: the red ball belongs on position 2 of layer 1, and the blue ball should stay in the gripper at the end.

      • Retrieve the red ball from position 2 of layer 3.
      • Lay it on position 2 of layer 1.
      • Grasp the blue ball at position 3.
      • Lift it and hold it until the next instruction arrives.
    goals: ["On(object_9, position_12)", "Holding(object_3)"]

  - id: cargo_b12
    steps: |
      Using the object ids from the map:

      First step: pick up object 7.
      Second step: drop it onto position 5 of layer 1.
      Third step: pick up object 4.
      Fourth step: drop it onto position 1 of layer 3.
    goals: ["On(object_7, position_15)", "On(object_4, position_31)"]

  - id: cargo_b13
    steps: |
      Here's a plan so that all blue items end up on layer 1.

      1. Blue ball
         1.1 Pick the blue ball up from position 3.
         1.2 Place it on position 2 of layer 1.
      2. Blue cylinder
         2.1 Grab the blue cylinder.
         2.2 Put it on position 4 of layer 1.
      3. Blue block
         3.1 Retrieve the blue block from position 5 of layer 3.
         3.2 Lay it on position 5 of layer 1.

      Afterwards layer 1 contains the yellow block, the red block and all three blue objects.
    goals: ["On(object_3, position_12)", "On(object_6, position_14)", "On(object_10, position_15)"]

  - id: cargo_b14
    steps: |
      I'd start by picking up the green cube at position 1 on the table and moving it over to position 2 of layer 2, which is free. Once that's done, position 1 is empty, so the arm can grab the yellow cylinder from position 5 of layer 2 and set it down on position 1. In the end, the yellow cylinder is on the table and the green block is on the shelf.
    goals: ["On(object_1, position_22)", "On(object_8, position_1)"]

  - id: cargo_b15
    steps: |
      The red ball should be on the table, but all three table slots are occupied, so position 2 has to be emptied first.

      Step 1 of 4: Grab the red cylinder from position 2.
      Step 2 of 4: Put it on position 2 of layer 1.
      Step 3 of 4: Grab the red sphere from position 2 of layer 3.
      Step 4 of 4: Put it on position 2.

      Result: the red ball sits on the table and the red cylinder is on layer 1.
    goals: ["On(object_2, position_12)", "On(object_9, position_2)"]

  - id: cargo_b16
    steps: |
      Sure thing! Fetch the green ball from position 4 of layer 2, then deliver it to position 4 of layer 1. After that, collect the blue ball from position 3 and put it anywhere on the shelf. That's all there is to it.
    goals: ["On(object_7, position_14)", "On(object_3, shelf)"]

  - id: cargo_b17_unknown_object
    steps: |
      Okay, here's what I'd do:

      - Grab the red sphere from position 2 of layer 3 and put it on position 4 of layer 1.
      - Pick up the orange cube.
      - Place it on position 5 of layer 1.

      Let me know if a different slot is better.
    goals: ["On(object_9, position_14)"]
    errors: true

  - id: cargo_b18_unknown_action
    steps: |
      Here's the plan:
      1. Grasp the block on position 5 of layer 3.
      2. Drop it onto position 3 of layer 3.
      3. Swap the green ball and the yellow cylinder.
      Nothing else on the shelf needs to change.
    goals: ["On(object_10, position_33)"]
    errors: true

  - id: cargo_b19_ambiguous
    steps: |
      Sure thing.
      - Begin by taking the yellow block from position 1 of layer 1 and putting it on position 4 of layer 1.
      - Then move the ball onto position 1 of layer 1.
    goals: ["On(object_4, position_14)"]
    errors: true

  - id: cargo_b20_ambiguous
    steps: |
      **Reasoning:** The shelf has free slots on every layer, while the table is full.

      **Plan:**
      1. Get the green block from position 1.
      2. Put it on position 3 of layer 3.
      3. Transfer the cylinder to position 1.
    goals: ["On(object_1, position_33)"]
    errors: true
