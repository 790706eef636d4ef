# Hand-written evaluation set B (written after the parser was frozen): answers of the kind a chat
# model gives to "how should the robot do X?" for the household service map, with the goal
# conditions they mean. Written independently of set A and of the corpus templates. Never train
# or tune on it.
scene: scenes/household_service.xml
lists:
  - id: household_b01
    steps: |
      Sure! The coke is on the bar in the kitchen, and the robot starts out in the living room.

      1. **Navigate to the kitchen.**
      2. **Approach the bar.**
      3. **Grasp the coke** at position 1 of the bar.
      4. **Return to the living room.**
      5. **Go to the desk.**
      6. **Place the coke on the top of the desk.**

      The coke is now within reach on the desk.
    goals: ["On(coke, desk_top)"]

  - id: household_b02
    steps: |
      Drive to the bar; pick up the water; come back to the table; set it down on position 8 of the table.
    goals: ["On(water, table_position_8)"]

  - id: household_b03
    steps: |
      The juice is inside the fridge, and the fridge door is closed right now, so the plan needs an extra step at the fridge. Here's how I'd sequence it:

      1. Head to the kitchen and approach the fridge.
      2. Open the fridge.
      3. Retrieve the juice from position 1 of the fridge.
      4. Travel back to the living room.
      5. Place the juice on top of the desk.

      That's it — the juice ends up on the desk, ready for the user.
    goals: ["Open(fridge)", "On(juice, desk_top)"]

  - id: household_b04
    steps: |
      The robot is currently in the living room, and no object is involved. Only a single step is needed:

      - Drive to the kitchen.

      It will then be in the kitchen, ready for the next request.
    goals: ["Near(kitchen)"]

  - id: household_b05
    steps: |
      **Task 1: the cookie**
      - Go to the table.
      - Pick up the cookie from position 3 of the table.
      - Walk to the desk.
      - Put it on the top of the desk.

      **Task 2: the candy**
      - Go back to the table.
      - Grab the candy.
      - Head to the desk again.
      - Leave it on the top of the desk as well.
    goals: ["On(cookie, desk_top)", "On(candy, desk_top)"]

  - id: household_b06
    steps: |
      I'd have the robot drive to the kitchen and open the fridge before doing anything else, so there is room ready for the milk. Then the robot takes the milk from position 4 of the bar, goes back to the fridge, and puts it on position 2 of the fridge. The milk then stays cold next to the juice.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_b07
    steps: |
      Okay! Both drinks are on the bar, so one trip is enough.

      1. Move to the bar.
      2. Collect the tea and the milk.
      3. Drive back to the living room and go to the table.
      4. Set them down on the table.
    goals: ["On(tea, table)", "On(milk, table)"]

  - id: household_b08
    steps: |
      The potato chips are at position 6 of the table in the living room, and the counter is in the kitchen.

      a) Approach the table.
      b) Lift the potato chips.
      c) Proceed to the kitchen.
      d) Move over to the counter.
      e) Lay the potato chips on top of the counter.
    goals: ["On(potato_chips, counter_top)"]

  - id: household_b09
    steps: |
      There are three parts to this request.

      ### 1. Water for the desk
      1. Go to the kitchen, then to the bar.
      2. Grasp the blue drink.
      3. Return to the living room and put it on the top of the desk.

      ### 2. Green block onto the table
      1. Navigate to the shelf.
      2. Take the green block from position 2 of layer 1.
      3. Bring it to the table and place it on position 9 of the table.

      ### 3. Back to the kitchen
      1. Drive to the kitchen.
    goals: ["On(water, desk_top)", "On(object_2, table_position_9)", "Near(kitchen)"]

  - id: household_b10
    steps: |
      Here is the action sequence for the juice request:

      1 - Go to the kitchen.
      2 - Navigate to the fridge.
      3 - Open the fridge.
      4 - Grab the juice.
      5 - With the juice in the gripper, drive back to the living room.
      6 - Place the juice on position 10 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_10)"]

  - id: household_b11
    steps: |
      + Go to the shelf.
      + Pick up the yellow block.
      + Go to the desk.
      + Place it on the top of the desk.
      + Go back to the shelf.
      + Grab the red block on position 1 of layer 1.
      + Put it on position 3 of layer 3.
    goals: ["On(object_4, desk_top)", "On(object_1, position_33)"]

  - id: household_b12
    steps: |
      Happy to help with that! A few observations from the map first:
      - The chocolate sits at position 1 of the table.
      - The counter is in the kitchen, and its top is currently empty.

      Plan:
      1. Walk over to the table.
      2. Take the chocolate.
         (It is flat and light, so a gentle grip is enough.)
      3. Travel to the kitchen.
      4. Approach the counter.
      5. Put the chocolate down on top of the counter.

      Let me know if the bar would be a better spot.
    goals: ["On(chocolate, counter_top)"]

  - id: household_b13
    steps: |
      Two separate trips:

      Box of cookies
        1. Walk to the table.
        2. Take the box of cookies from position 7 of the table.
        3. Walk to the shelf.
        4. Place it on layer 2.

      Bread
        1. Walk back to the table.
        2. Pick up the bread.
        3. Move to the desk.
        4. Put the bread on the desk.
    goals: ["On(cookie_box, layer_2)", "On(bread, desk)"]

  - id: household_b14
    steps: |
      Here's one way to handle it:

      Step A: Go to the table.
      Step B: Grab the brown cylinder from position 4 of the table.
      Step C: Walk to the desk.
      Step D: Drop it off on the top of the desk.
      Step E: Finally, navigate to the fridge.

      The brown cylinder is the nut, in case that's unclear.
    goals: ["On(nut, desk_top)", "Near(fridge)"]

  - id: household_b15
    steps: |
      The tea is the green drink at position 3 of the bar. The user is at the desk, so the robot should finish next to the desk with the tea in its gripper.

      1. Drive to the kitchen and approach the bar.
      2. Grasp the drink on position 3 of the bar.
      3. Come back to the living room and move to the desk.

      The tea stays in the gripper for the user.
    goals: ["Holding(tea)", "Near(desk)"]

  - id: household_b16
    steps: |
      Firstly, drive to the kitchen and approach the bar. Secondly, pick up the brown box from position 5 of the bar. Thirdly, carry it over to the counter and set it on top of the counter. Lastly, return to the living room.
    goals: ["On(box, counter_top)", "Near(living_room)"]

  - id: household_b17_unknown_object
    steps: |
      Sure! Here's a plan for a beer and the bread:

      1. Go to the kitchen.
      2. Go to the fridge.
      3. Open the fridge.
      4. Grab a beer from position 2 of the fridge.
      5. Return to the living room and put it on the top of the desk.
      6. Go to the table.
      7. Take the bread.
      8. Bring it to the desk and set it on the top of the desk.
    goals: ["Open(fridge)", "On(bread, desk_top)"]
    errors: true

  - id: household_b18_unknown_action
    steps: |
      Plan for the juice:

      - Drive to the kitchen and approach the fridge.
      - Open the fridge.
      - Take out the juice.
      - Close the fridge.
      - Go to the table.
      - Put the juice on position 11 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_11)"]
    errors: true

  - id: household_b19_ambiguous
    steps: |
      Here's what I'd suggest:

      1. Walk to the shelf.
      2. Pick up the red block.
      3. Go to the desk.
      4. Place it on the top of the desk.
      5. Then go back to the shelf, grab the green block, and put it on position 4 of layer 1.
    goals: ["On(object_2, position_14)"]
    errors: true

  - id: household_b20_unknown_action
    steps: |
      Note that the obstacle at position 5 of the bar sits right beside the milk.

      1. Navigate to the bar.
      2. Push the brown box aside.
      3. Grasp the milk.
      4. Head back to the living room.
      5. Put it on position 13 of the table.
    goals: ["On(milk, table_position_13)"]
    errors: true
