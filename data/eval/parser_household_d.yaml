# Hand-written evaluation set D (sealed) for the household_service scene. See README.md.
scene: scenes/household_service.xml
lists:
  - id: household_d01
    steps: |
      Sure! Here's a plan for serving the coke at the desk:

      1. Navigate to the kitchen.
      2. Pick up the coke from the bar.
      3. Navigate back to the living room.
      4. Place the coke on top of the desk.

      Enjoy your drink!
    goals: ["On(coke, desk_top)"]

  - id: household_d02
    steps: |
      The juice is kept in the fridge at the far end of the kitchen.

      1) Head to the fridge.
      2) Open the fridge.
      3) Take out the juice.
      4) Walk to the table in the living room.
      5) Set the juice down on position 8 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_8)"]

  - id: household_d03
    steps: |
      That's a single navigation task:

      **Drive to the kitchen.**

      The robot will stop once it reaches the kitchen.
    goals: ["Near(kitchen)"]

  - id: household_d04_ambiguous
    steps: |
      Okay! Here's a two-trip plan:

      1. Approach the table and take the brown snack.
      2. Travel to the desk and put the brown snack on top of the desk.
      3. Travel back to the table and take the candy.
      4. Travel to the desk and put the candy on top of the desk.
    goals: ["On(candy, desk_top)"]
    errors: true

  - id: household_d05
    steps: |
      Here's the plan:

      - Walk over to the table.
      - Grab the chocolate and the potato chips.
      - Carry them to the desk.
      - Put them on top of the desk.
    goals: ["On(chocolate, desk_top)", "On(potato_chips, desk_top)"]

  - id: household_d06
    steps: |
      There are two red blocks on the shelf, so I'll use the one on layer 3.

      Step 1: Go to the shelf.
      Step 2: Pick up the red block on position 2 of layer 3.
      Step 3: Go to the table.
      Step 4: Place it on table position 9.
    goals: ["On(object_5, table_position_9)"]

  - id: household_d07
    steps: |
      Plan for storing the milk:

      1. Navigate to the bar in the kitchen — the milk is on position 4 of the bar.
      2. Retrieve the milk.
      3. Navigate to the fridge.
      4. Open the fridge.
      5. Put the milk on position 2 of the fridge.

      Position 2 is the upper shelf of the fridge, which is empty.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_d08_unknown_action
    steps: |
      Here's what the robot should do:

      1. Move to the fridge.
      2. Open the fridge.
      3. Grab the juice.
      4. Close the fridge to keep everything cold.
      5. Move to the living room.
      6. Place the juice on position 11 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_11)"]
    errors: true

  - id: household_d09
    steps: |
      • Proceed to the bar.
      • Fetch the green drink.
      • Proceed to the counter and wait there.

      The green drink is the tea, on position 3 of the bar.
    goals: ["Holding(tea)", "Near(counter)"]

  - id: household_d10
    steps: |
      First, the robot should drive to the kitchen. Then it should pick up the water
      from the bar. Finally, it should come back to the living room and set the water
      down on position 12 of the table.
    goals: ["On(water, table_position_12)"]

  - id: household_d11
    steps: |
      ## Plan

      ### 1. Go to the shelf
      The shelf is in the living room, a short distance away.

      ### 2. Pick up the yellow block
      It sits on position 3 of layer 2.

      ### 3. Place it on position 4 of layer 3
      That slot is empty.
    goals: ["On(object_4, position_34)"]

  - id: household_d12
    steps: |
      1. **Go** to the bar.
      2. **Pick up** both the coke and the tea.
      3. **Go** to the table.
      4. **Put** them down on the table.

      Both drinks will be ready in the living room.
    goals: ["On(coke, table)", "On(tea, table)"]

  - id: household_d13_unknown_object
    steps: |
      Sure, here you go:

      * Go to the table.
      * Pick up the banana.
      * Go to the desk.
      * Put it on top of the desk.
      * Go back to the table.
      * Pick up the cookie.
      * Go to the desk.
      * Put it on top of the desk.
    goals: ["On(cookie, desk_top)"]
    errors: true

  - id: household_d14
    steps: |
      - Go to the table.
      - Get the bread.

      The robot will keep the bread in its gripper. Let me know if you'd like it to
      fetch anything else!
    goals: ["Holding(bread)"]

  - id: household_d15
    steps: |
      Okay, here is the sequence:

      Step 1 → Walk to the table.
      Step 2 → Lift the box of cookies off position 7 of the table.
      Step 3 → Walk to the kitchen.
      Step 4 → Set it on top of the counter.
    goals: ["On(cookie_box, counter_top)"]

  - id: household_d16
    steps: |
      1. Go to the table and pick up the snack on position 4 of the table.
      2. Go to the shelf and place it on position 1 of layer 3.

      The nut will then be stored on the top layer of the shelf.
    goals: ["On(nut, position_31)"]

  - id: household_d17
    steps: |
      The box on position 5 of the bar is an obstacle, so let's clear it first.

      a) Drive to the bar.
      b) Grab the brown box.
      c) Drop it off at the counter.
      d) Drive back to the bar.
      e) Grab the milk.

      The milk is then in the gripper, and the bar has one free slot.
    goals: ["On(box, counter)", "Holding(milk)"]

  - id: household_d18_unknown_action
    steps: |
      **1.** Go to the kitchen.
      **2.** Pick up the water from the bar.
      **3.** Pour it into the glass on the counter.
      **4.** Go back to the living room.
    goals: ["Holding(water)", "Near(living_room)"]
    errors: true

  - id: household_d19
    steps: |
      Based on the map, the robot is currently in the living room, so no long trip is
      needed.

      1. The robot will move to the table.
      2. The robot will grab the potato chips.
      3. The robot will move to the desk.
      4. The robot will put the potato chips on the desk.

      **Note:** the desk is only a few meters from the table.
    goals: ["On(potato_chips, desk)"]

  - id: household_d20
    steps: |
      i. Head to the table.
      ii. Pick up the red candy.
      iii. Head to the kitchen.
      iv. Place it at the front of position 2 of the bar.
    goals: ["On(candy, bar_front_2)"]

  - id: household_d21
    steps: |
      Here's how I'd do it:

      (1) Go to the shelf.
      (2) Take object 2.
      (3) Go to the table.
      (4) Put object 2 on table position 14.
    goals: ["On(object_2, table_position_14)"]

  - id: household_d22
    steps: |
      We should navigate to the kitchen and grab the milk from the bar. Then we head
      over to the desk and leave it on top of the desk. Once that's done, we return to
      the kitchen so the robot is ready for the next order.
    goals: ["On(milk, desk_top)", "Near(kitchen)"]

  - id: household_d23_ambiguous
    steps: |
      Plan:
      1. Go to the shelf.
      2. Move the blue block to position 4 of layer 1.
      3. Pick up the green block.
      4. Go to the table.
      5. Set it on position 10 of the table.
    goals: ["On(object_2, table_position_10)"]
    errors: true

  - id: household_d24
    steps: |
      **Getting the juice to the counter**

      • Travel to the kitchen.
      • Open the fridge.
      • Take the juice out of the fridge.
      • Put it on top of the counter.
      • Travel back to the living room.
    goals: ["Open(fridge)", "On(juice, counter_top)", "Near(living_room)"]

  - id: household_d25
    steps: |
      Here's the plan in table form:

      | Step | Action | Notes |
      |------|--------|-------|
      | 1 | Go to the kitchen | The tea is on the bar |
      | 2 | Pick up the tea | Position 3 of the bar |
      | 3 | Go to the living room | |
      | 4 | Place the tea on position 13 of the table | Free slot |
    goals: ["On(tea, table_position_13)"]

  - id: household_d26
    steps: |
      Two blocks are needed from the shelf:

      1. Walk up to the shelf.
      2. Collect object 1 and the yellow block.
      3. Walk to the desk.
      4. Lay them on top of the desk.
    goals: ["On(object_1, desk_top)", "On(object_4, desk_top)"]

  - id: household_d27
    steps: |
      Absolutely!

      1) Go to the kitchen.
      2) Fetch the blue drink from the bar.
      3) Come back to the living room.

      The robot will be waiting in the living room with the water.
    goals: ["Holding(water)", "Near(living_room)"]

  - id: household_d28
    steps: |
      Chocolate melts easily, so it's best kept in the fridge.

      **Step 1:** Pick up the chocolate.
      **Step 2:** Drive to the fridge.
      **Step 3:** Open the fridge.
      **Step 4:** Place the chocolate on fridge position 2.
    goals: ["Open(fridge)", "On(chocolate, fridge_position_2)"]

  - id: household_d29
    steps: |
      - navigate to the shelf
      - grasp the green block
      - navigate to the kitchen
      - position it on top of the counter
    goals: ["On(object_2, counter_top)"]

  - id: household_d30
    steps: |
      Here's a complete plan to serve both drinks:

      1. Go to the kitchen.
      2. Pick up the coke.
      3. Go to the living room.
      4. Place it on position 16 of the table.
      5. Go back to the kitchen.
      6. Pick up the milk.
      7. Go to the living room.
      8. Place it on position 17 of the table.

      Both drinks end up side by side on the table.
    goals: ["On(coke, table_position_16)", "On(milk, table_position_17)"]
