# Hand-written evaluation set C (sealed) for the household service scene.
# Written without seeing the other evaluation sets or the parser's code. See README.md:
# run only to report a final figure, never to develop or tune against.
scene: scenes/household_service.xml
lists:
  - id: household_c01
    steps: |
      To bring the coke to the table, the robot should:

      1. Navigate to the kitchen.
      2. Go to the bar.
      3. Pick up the coke from position 1 of the bar.
      4. Navigate back to the living room.
      5. Place the coke at position 8 of the table.
    goals: ["On(coke, table_position_8)"]

  - id: household_c02
    steps: |
      The juice is inside the fridge, which is currently closed. Here's the sequence:

      1. Go to the kitchen and approach the fridge.
      2. Open the fridge.
      3. Take the juice from position 1 of the fridge.
      4. Return to the living room.
      5. Put the juice on the top of the desk.

      You may want the fridge closed afterwards, but that isn't part of this request.
    goals: ["Open(fridge)", "On(juice, desk_top)"]

  - id: household_c03
    steps: |
      1. Go to the table.
      2. Grab the chocolate.
      3. Go to the desk.
      4. Put it on the desk.
    goals: ["On(chocolate, desk)"]

  - id: household_c04
    steps: |
      Sure thing. The robot is currently in the living room, so there is only one step:

      1. Navigate to the kitchen.
    goals: ["Near(kitchen)"]

  - id: household_c05
    steps: |
      Both snacks are on the table in the living room.

      1. Go to the table.
      2. Pick up the cookie and the candy.
      3. Head over to the desk.
      4. Place them on top of the desk.
    goals: ["On(cookie, desk_top)", "On(candy, desk_top)"]

  - id: household_c06
    steps: |
      Here's a plan for the robot to fetch the milk for you:

      **1. Navigate to the kitchen.** The milk is on the bar in the kitchen.
      **2. Pick up the milk** from position 4 of the bar.
      **3. Return to the living room.**
      **4. Place the milk at position 9 of the table.**

      Enjoy your milk!
    goals: ["On(milk, table_position_9)"]

  - id: household_c07
    steps: |
      The robot should first head to the shelf and pick up the green block from position 2 of layer 1. Then it should carry it to the table and set it down at position 10 of the table.
    goals: ["On(object_2, table_position_10)"]

  - id: household_c08
    steps: |
      Here's a plan to tidy things up:

      1. Go to the table.
      2. Pick up the potato chips.
      3. Go to the shelf.
      4. Place the potato chips at position 1 of layer 3.
      5. Go back to the table.
      6. Pick up the nut.
      7. Go to the shelf.
      8. Place the nut at position 3 of layer 3.
      9. Go back to the table.
      10. Grab the bread.
      11. Go to the kitchen.
      12. Put the bread on the top of the counter.
    goals: ["On(potato_chips, position_31)", "On(nut, position_33)", "On(bread, counter_top)"]

  - id: household_c09
    steps: |
      1) Go to the bar.
      2) Grasp the water.
      3) Go to the desk.
      4) Place the water on top of the desk.
    goals: ["On(water, desk_top)"]

  - id: household_c10
    steps: |
      Based on the map, the target is object 3, the blue block on position 1 of layer 2.

      1. Navigate to the shelf.
      2. Pick up object 3 from position 21.
      3. Move to the table.
      4. Put object 3 down at table position 11.
    goals: ["On(object_3, table_position_11)"]

  - id: household_c11
    steps: |
      1. Go to the table.
      2. Grab the candy.
      3. Navigate to the kitchen.

      The robot will then be in the kitchen with the candy in its gripper.
    goals: ["Holding(candy)", "Near(kitchen)"]

  - id: household_c12
    steps: |
      The juice is stored in the fridge in the kitchen.

      1. Go to the kitchen.
      2. Approach the fridge.
      3. Open the fridge.
      4. Retrieve the juice.
    goals: ["Open(fridge)", "Holding(juice)"]

  - id: household_c13
    steps: |
      The milk is at position 4 of the bar, and the fridge is closed.

      1. Go to the fridge.
      2. Open the fridge.
      3. Go to the bar.
      4. Pick up the milk.
      5. Return to the fridge.
      6. Place the milk at position 2 of the fridge.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_c14
    steps: |
      Sure thing! The robot is in the living room and the box of cookies is right there on the table. It should simply grab the box of cookies from position 7 of the table, drive over to the kitchen, and put it on the counter.
    goals: ["On(cookie_box, counter)"]

  - id: household_c15
    steps: |
      Both drinks are on the bar in the kitchen, while the desk is in the living room, so I'd do them one after the other:

      1. Navigate to the kitchen.
      2. Pick up the tea from position 3 of the bar.
      3. Navigate to the living room.
      4. Put the tea on the top of the desk.
      5. Navigate back to the kitchen.
      6. Pick up the water from position 2 of the bar.
      7. Navigate to the living room.
      8. Put the water on the top of the desk.

      A couple of notes:
      - The tea and the water are both fairly tall bottles, so a firm grip helps.
      - The top of the desk has plenty of room for both.
    goals: ["On(tea, desk_top)", "On(water, desk_top)"]

  - id: household_c16
    steps: |
      Step 1: Walk to the shelf.
      Step 2: Pick up the red block on position 2 of layer 3.
      Step 3: Walk to the table.
      Step 4: Place it at position 14 of the table.
    goals: ["On(object_5, table_position_14)"]

  - id: household_c17
    steps: |
      The box is an obstacle on position 5 of the bar. To clear it:

      1. Drive to the bar.
      2. Lift the box from position 5 of the bar.
      3. Put it down on the top of the counter.
    goals: ["On(box, counter_top)"]

  - id: household_c18
    steps: |
      1. Navigate to the kitchen.
      2. Go to the bar.
      3. Grab the coke from position 1 of the bar.
      4. Place it at the front of position 1 of the bar so the guest can reach it easily.
    goals: ["On(coke, bar_front_1)"]

  - id: household_c19
    steps: |
      * Go to the table
      * Collect the chocolate and the nut
      * Go to the desk
      * Lay them on top of the desk
    goals: ["On(chocolate, desk_top)", "On(nut, desk_top)"]

  - id: household_c20
    steps: |
      ### Plan

      1. **Go to the shelf**
         - The yellow block is at position 3 of layer 2.
      2. **Pick up the yellow block**
      3. **Navigate to the kitchen**
      4. **Place the yellow block on the top of the counter**
    goals: ["On(object_4, counter_top)"]

  - id: household_c21
    steps: |
      1. Go to the table.
      2. Pick up the cookie.
      3. Head to the kitchen.
      4. Put it on the counter.
      5. Return to the living room.
    goals: ["On(cookie, counter)", "Near(living_room)"]

  - id: household_c22_unknown_object
    steps: |
      Here's how the robot can serve a beer:

      1. Go to the kitchen.
      2. Pick up the beer from the bar.
      3. Go back to the living room.
      4. Put it on the table.
    goals: []
    errors: true

  - id: household_c23_ambiguous
    steps: |
      1. Go to the shelf.
      2. Pick up the green block from position 2 of layer 1.
      3. Place it at position 4 of layer 1.
      4. Then move the blue block to position 5 of layer 1.
    goals: ["On(object_2, position_14)"]
    errors: true

  - id: household_c24_unknown_action
    steps: |
      1. Navigate to the kitchen.
      2. Open the fridge.
      3. Take out the juice.
      4. Close the fridge.
      5. Go back to the living room.
      6. Place the juice at position 13 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_13)"]
    errors: true

  - id: household_c25_unknown_action
    steps: |
      1. Navigate to the kitchen.
      2. Clean the top of the counter.
      3. Pick up the tea from the bar.
      4. Place it on the top of the counter.
    goals: ["On(tea, counter_top)"]
    errors: true
