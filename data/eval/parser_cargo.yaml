# Hand-written evaluation answers for the cargo sorting scene (fixed arm): descriptive steps as a
# chat model would write them, with the goal conditions they mean. Never used for training.
scene: scenes/cargo_sorting.xml
lists:
  - id: cargo_01
    steps: |
      Sure, here's how I'd do it:
      **Step 1:** Grasp the green block on position 1.
      **Step 2:** Set it down gently on position 2 of layer 1.
      That's all, the green block ends up on the shelf.
    goals: ["On(object_1, position_12)"]

  - id: cargo_02
    steps: |
      There are three red objects: the red cylinder, the red block and the red ball. The red ball is already on layer 3, so only the other two have to change places.

      First, take the red cylinder from position 2. Then set it on position 1 of layer 3. After that, grab the red block from layer 1. Finally, place it on position 3 of layer 3.
    goals: ["On(object_2, position_31)", "On(object_5, position_33)"]

  - id: cargo_03
    steps: |
      Layer 1 still has three empty slots (positions 12, 14 and 15), so the arm can fill it with the three objects from the table:
      Step one - lift object 1 off the table.
      Step two - set it at position 12.
      Step three - grab object 2 next.
      Step four - position it at position 14.
      Step five - fetch object 3, the last one on the table.
      Step six - lay it at position 15 to complete the layer.
      After this, every slot of layer 1 is occupied.
    goals: ["On(object_1, position_12)", "On(object_2, position_14)", "On(object_3, position_15)"]

  - id: cargo_04
    steps: |
      Okay! I'll do this with two simple moves.
      First, I'll grab object 9 from layer 3.
      Next, I'll lay it on position 3 of layer 2.
      Object 9 will then sit on the middle layer.
    goals: ["On(object_9, position_23)"]

  - id: cargo_05
    steps: |
      Position 2 is taken by the red cylinder, so clearing it only means finding the cylinder a new spot. The shelf has room:
      a. Collect the object on position 2 (that's the red cylinder).
      b. Transfer it to position 4 of layer 3.
      Position 2 on the table is free afterwards.
    goals: ["On(object_2, position_34)"]

  - id: cargo_06
    steps: |
      The blue objects are the blue ball, the blue cylinder and the blue block. The blue cylinder is already on layer 2, so:
      • The robot should first pick up the blue ball.
      • The robot should then put it on position 2 of layer 2.
      • Next, the robot should grasp the blue block.
      • Finally, the robot should move the blue block onto position 3 of layer 2.
      With that, all blue objects share layer 2.
    goals: ["On(object_3, position_22)", "On(object_10, position_23)"]

  - id: cargo_07_them
    steps: |
      Here's what I'd suggest for the yellow pieces:
      1. Collect the yellow block and the yellow cylinder one after the other, and drop them on layer 3.
      That groups the yellow objects on the top layer.
    goals: ["On(object_4, layer_3)", "On(object_8, layer_3)"]

  - id: cargo_08
    steps: |
      Swapping the green block and the blue ball needs a parking spot, since all three table positions are occupied. Position 2 of layer 1 is free, so I'll use that one.

      To begin, pick up the green block. Put it on position 2 of layer 1 for now. Next, grasp the blue ball. Place it on position 1, where the green block used to be. Then take the green block again. Finally, set it down on position 3.
    goals: ["On(object_3, position_1)", "On(object_1, position_3)"]

  - id: cargo_09
    steps: |
      To clear position 3 of layer 1:
      (i) grasp the block on position 13.
      (ii) leave it on layer 2.
      Position 13 should now be empty.
    goals: ["On(object_5, layer_2)"]

  - id: cargo_10
    steps: |
      Of course. Assuming the map is current, here is the sequence:
      **1.** Retrieve object 7 from position 24.
      **2.** Deliver it to position 14.
      Let me know if you'd like it somewhere else.
    goals: ["On(object_7, position_14)"]

  - id: cargo_11
    steps: |
      Emptying layer 3 takes two transfers:
      Step 1 — Take the red ball off layer 3.
      Step 2 — Place it on position 5 of layer 1, which is free.
      Step 3 — Take the blue block off position 35 as well.
      Step 4 — Put it on position 4 of layer 1, right beside the red ball.
      Layer 3 is then empty.
    goals: ["On(object_9, position_15)", "On(object_10, position_14)"]

  - id: cargo_12
    steps: |
      Here's a plan for the robot:
      1 - Pick the blue ball up from position 3.
      2 - Drop it off on position 1 of layer 3.
      3 - Grab the green ball.
      4 - Set it on position 3.
      This way the green ball takes over the blue ball's spot on the table.
    goals: ["On(object_3, position_31)", "On(object_7, position_3)"]

  - id: cargo_13
    steps: |
      Only one object changes place, and the ball stays in the gripper afterwards.
      → Move the yellow cylinder down to layer 1.
      → Then hold the green ball above the table until told otherwise.
    goals: ["On(object_8, layer_1)", "Holding(object_7)"]

  - id: cargo_14
    steps: |
      Let's sort the green objects onto layer 1.
      First: grab the green cube off position 1.
      Second: place it on position 2 of layer 1, the first free slot there.
      Third: lift the green sphere off layer 2.
      Fourth: put the green sphere down on position 4 of layer 1.
      Both green objects are now on layer 1.
    goals: ["On(object_1, position_12)", "On(object_7, position_14)"]

  - id: cargo_15_them
    steps: |
      Sure thing.
      #1 Pick up object 2 and object 3 one after the other.
      #2 Put them down on layer 1.
    goals: ["On(object_2, layer_1)", "On(object_3, layer_1)"]

  - id: cargo_16
    steps: |
      The table has no free position left, so the blue cylinder should stay on the shelf. Lift the blue cylinder (it sits at the left end of layer 2). Then bring it up to position 3 of layer 3, which is empty.
    goals: ["On(object_6, position_33)"]

  - id: cargo_17
    steps: |
      Here's one way to do it.
      1: Take the yellow block off position 1 of layer 1.
      2: Put it over at position 2 of layer 2.
      3: Next, grab the red block.
      4: Set it down at position 1 of layer 1, where the yellow block was.
      5: Get the green ball from position 24.
      6: Place it onto position 3 of layer 3.
      Everything is sorted after that.
    goals: ["On(object_4, position_22)", "On(object_5, position_11)", "On(object_7, position_33)"]

  - id: cargo_18_them
    steps: |
      Fetch the red ball and the blue block one after the other and set them on layer 2. (Layer 2 has two free slots, positions 22 and 23, so both fit.)
    goals: ["On(object_9, layer_2)", "On(object_10, layer_2)"]

  - id: cargo_19_them
    steps: |
      Good idea to keep those two together. The arm should:
      - grab the green block and the red cylinder one after the other,
      - then move them up to layer 1.
      Layer 1 has three free slots, so there is enough room.
    goals: ["On(object_1, layer_1)", "On(object_2, layer_1)"]

  - id: cargo_20
    steps: |
      To make room on position 1 of layer 2, the blue cylinder standing there needs a new spot first.
      First off, grasp the cylinder on position 21.
      Move it aside to position 4 of layer 1.
      Next, pick up the blue ball.
      Lay it down on position 1 of layer 2.
      Now the blue ball sits where the cylinder was.
    goals: ["On(object_6, position_14)", "On(object_3, position_21)"]

  - id: cargo_21
    steps: |
      Certainly — here's the sequence I'd give the arm:
      (a) Grasp the yellow cube on position 11.
      (b) Place it on position 4 of layer 3, which is still empty.
    goals: ["On(object_4, position_34)"]

  - id: cargo_22
    steps: |
      Great, let's group all the cylinders on layer 1. There are three cylinders, one on the table and two on layer 2.
      1. To start, pick up the red cylinder from position 2.
      2. Place it on position 2 of layer 1, the first free slot.
      3. Next, I'll take the blue cylinder.
      4. I'll place it on position 4 of layer 1.
      5. After that, I'll grasp the yellow cylinder.
      6. Then I'll put it on position 5 of layer 1.
      Now all cylinders are on layer 1.
    goals: ["On(object_2, position_12)", "On(object_6, position_14)", "On(object_8, position_15)"]

  - id: cargo_23
    steps: |
      Alright, here's the breakdown:
      Step 1 -> Retrieve the blue sphere from position 3.
      Step 2 -> Leave it on position 5 of layer 1.
      Step 3 -> Grasp the yellow cylinder on layer 2.
      Step 4 -> Bring it to the table.
      The yellow cylinder will end up on the spot the ball freed.
    goals: ["On(object_3, position_15)", "On(object_8, table)"]

  - id: cargo_24
    steps: |
      The arm should first grab the red ball. Once it is holding the ball, it should carry it to position 2 of layer 2. After that, the arm can pick up the yellow block. Finally it should set it down on position 3 of layer 2.
    goals: ["On(object_9, position_22)", "On(object_4, position_23)"]

  - id: cargo_25
    steps: |
      Here is my suggestion for clearing the table completely.
      One: lift the green block off the table.
      Two: set it on the shelf.
      Three: grasp the red cylinder the same way.
      Four: deliver it to the shelf.
      Five: collect the blue ball.
      Six: leave it on the shelf as well.
      The table will be empty afterwards.
    goals: ["On(object_1, shelf)", "On(object_2, shelf)", "On(object_3, shelf)"]

  - id: cargo_26_unknown_object
    steps: |
      Here's the plan:
      1. Grasp the purple pyramid standing on position 2 of layer 3.
      2. Put it down on position 4 of layer 3, next to the blue block.
      That's it!
    goals: []
    errors: true

  - id: cargo_27_unknown_action
    steps: |
      Sure. The blue ball goes up to the shelf and gets a polish there:
      - Pick the blue ball up from position 3.
      - Set it on position 1 of layer 3.
      - Polish it with the soft brush.
    goals: ["On(object_3, position_31)"]
    errors: true

  - id: cargo_28_unknown_object_mixed
    steps: |
      First, grab the green ball. Next, move it to position 2 of layer 1. After that, take the orange cone. Then place it on position 3 of layer 3.
    goals: ["On(object_7, position_12)"]
    errors: true

  - id: cargo_29_unknown_action
    steps: |
      To build a small tower:
      Step 1 — Take the red block off layer 1.
      Step 2 — Stack it on top of the yellow block.
    goals: ["Holding(object_5)"]
    errors: true

  - id: cargo_30_ambiguous
    steps: |
      Okay, three quick steps:
      1. Pick up the ball with the gripper.
      2. Place it somewhere on layer 1.
      3. Paint the red block green.
    goals: []
    errors: true
