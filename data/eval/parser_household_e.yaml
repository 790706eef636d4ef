# Hand-written evaluation set E (sealed) for the household_service scene. See README.md.
scene: scenes/household_service.xml      # relative to data/
lists:
  - id: household_e01
    steps: |
      Sure! Here's a step-by-step plan:

      1. Navigate to the kitchen.
      2. Pick up the milk from position 4 of the bar.
      3. Navigate to the living room.
      4. Place the milk on top of the desk.
    goals: ["On(milk, desk_top)"]

  - id: household_e02
    steps: |
      The juice is inside the fridge, which is closed at the moment.

      Step 1: Go to the kitchen.
      Step 2: Open the fridge.
      Step 3: Grab the juice.
      Step 4: Go to the living room.
      Step 5: Put the juice on position 8 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_8)"]

  - id: household_e03_unknown_action
    steps: |
      1. Move to the kitchen.
      2. Open the fridge.
      3. Take out the juice.
      4. Close the fridge.
      5. Bring the juice to the counter.

      Closing the door right away keeps the cold air in.
    goals: ["Open(fridge)", "On(juice, counter)"]
    errors: true

  - id: household_e04
    steps: |
      Here's the plan for both drinks:

      - Head to the bar.
      - Grab the coke and the water.
      - Return to the living room.
      - Place them on the table.
    goals: ["On(coke, table)", "On(water, table)"]

  - id: household_e05
    steps: |
      From the semantic map, object 2 is the green block on position 12.

      1. Go to the shelf.
      2. Pick up object 2 from position 2 of layer 1.
      3. Go to the table.
      4. Place object 2 on table position 9.
    goals: ["On(object_2, table_position_9)"]

  - id: household_e06_ambiguous
    steps: |
      Here's the plan:

      1. Navigate to the shelf.
      2. Move the red block to position 3 of layer 3.
      3. Pick up the green block and place it on position 4 of layer 3.
    goals: ["On(object_2, position_34)"]
    errors: true

  - id: household_e07
    steps: |
      First, go to the table and pick up the chocolate. Then carry it to the desk. The chocolate is a flat bar, so a top-down grasp is best.
    goals: ["On(chocolate, desk)"]

  - id: household_e08
    steps: |
      To serve the tea at the bar:

      1. Go to the bar.
      2. Pick up the tea.
      3. Place it in front of position 3 of the bar.
    goals: ["On(tea, bar_front_3)"]

  - id: household_e09_unknown_object
    steps: |
      1. Go to the counter.
      2. Pick up the banana.
      3. Put it on position 10 of the table.
      4. Grab the cookie from position 3 of the table.
      5. Put it on top of the desk.
    goals: ["On(cookie, desk_top)"]
    errors: true

  - id: household_e10_unknown_action
    steps: |
      ### Hot milk plan

      1. Navigate to the bar.
      2. Grab the milk.
      3. Heat it up.
      4. Navigate to the desk.
      5. Set it on top of the desk.
    goals: ["On(milk, desk_top)"]
    errors: true

  - id: household_e11
    steps: |
      1. Pick up the box of cookies.
      2. Walk to the kitchen.
      3. Put it on top of the counter.
      4. Return to the living room.
    goals: ["On(cookie_box, counter_top)", "Near(living_room)"]

  - id: household_e12
    steps: |
      (1) Go to the table.
      (2) Grab the candy and the cookie.
      (3) Go to the desk.
      (4) Put them on the desk.
    goals: ["On(candy, desk)", "On(cookie, desk)"]

  - id: household_e13
    steps: |
      Here's a plan for the two drinks:

      1. Go to the bar.
      2. Fetch the green drink.
      3. Fetch the red drink.
      4. Go to the table.
      5. Place the green drink on position 11 of the table.
      6. Place the red drink on position 12 of the table.
    goals: ["On(tea, table_position_11)", "On(coke, table_position_12)"]

  - id: household_e14_ambiguous
    steps: |
      Sure! Here's what the robot should do:

      - Go to the table.
      - Bring the brown snack to the desk.
      - Grab the yellow snack and put it on top of the desk.
    goals: ["On(potato_chips, desk_top)"]
    errors: true

  - id: household_e15
    steps: |
      1) Drive to the bar.
      2) Get the water.
      3) Drive to the living room.
      4) Place the water on position 14 of the table.

      Note: the water bottle is tall (25 cm), so a grasp near the middle is safest.
    goals: ["On(water, table_position_14)"]

  - id: household_e16
    steps: |
      ## Tidying up

      1. Go to the table.
      2. Pick up the bread.
      3. Travel to the kitchen.
      4. Put the bread on top of the counter.
      5. Open the fridge.
      6. Go to the bar.
      7. Grab the milk.
      8. Put it in the fridge.
    goals: ["On(bread, counter_top)", "Open(fridge)", "On(milk, fridge)"]

  - id: household_e17
    steps: |
      I'll go to the shelf, pick up the yellow block, and place it on position 5 of layer 1. Finally, I'll head to the kitchen.
    goals: ["On(object_4, position_15)", "Near(kitchen)"]

  - id: household_e18
    steps: |
      **Step 1:** Pick up the potato chips from position 6 of the table.
      **Step 2:** Proceed to the desk.
      **Step 3:** Place the potato chips on the desk.

      The bag is light, so no special care is required.
    goals: ["On(potato_chips, desk)"]

  - id: household_e19_unknown_action
    steps: |
      1. Go to the counter.
      2. Wipe the top of the counter.
      3. Go to the table.
      4. Pick up the box of cookies.
      5. Go back to the counter.
      6. Put it on top of the counter.
    goals: ["On(cookie_box, counter_top)"]
    errors: true

  - id: household_e20
    steps: |
      **1. Navigate to the bar.** The tea is at position 3 of the bar.
      **2. Grasp the tea.**
      **3. Navigate to the table.**
      **4. Place the tea on position 13 of the table.** That slot is free.
    goals: ["On(tea, table_position_13)"]

  - id: household_e21
    steps: |
      • Go to the bar.
      • Pick up the coke.
      • Approach the fridge.
      • Open the fridge.
      • Place the coke on position 2 of the fridge.
    goals: ["Open(fridge)", "On(coke, fridge_position_2)"]

  - id: household_e22
    steps: |
      The robot is in the living room right now, so a single step is enough:

      1. Navigate to the kitchen.
    goals: ["Near(kitchen)"]

  - id: household_e23
    steps: |
      The brown box is blocking position 5 of the bar. Two steps are enough:

      1. Go to the bar.
      2. Move the brown box to the top of the counter.
    goals: ["On(box, counter_top)"]

  - id: household_e24
    steps: |
      Here's my plan:

      1. I'll go to the shelf.
      2. I'll take the yellow block and place it in position 3 of layer 1.
      3. I'll grab the blue block on position 5 of layer 3.
      4. I'll put it in position 2 of layer 2.
    goals: ["On(object_4, position_13)", "On(object_6, position_22)"]

  - id: household_e25
    steps: |
      Okay, here's a short plan:

      - Grab the cookie.
      - Go to the kitchen.
    goals: ["Holding(cookie)", "Near(kitchen)"]

  - id: household_e26
    steps: |
      Step 1: Go to the fridge.
      Step 2: Open the fridge.
      Step 3: Retrieve the orange drink.
      Step 4: Come back to the living room.
    goals: ["Open(fridge)", "Holding(juice)", "Near(living_room)"]

  - id: household_e27
    steps: |
      Step 1 - Go to the shelf.
      Step 2 - Retrieve the block from position 1 of layer 2.
      Step 3 - Put it in position 4 of layer 3.

      Let me know if you'd like any changes!
    goals: ["On(object_3, position_34)"]

  - id: household_e28
    steps: |
      Okay, here's the plan. The robot should navigate to the table, grab the nut, then navigate to the kitchen and leave it on the counter.

      **Explanation:**
      * The nut is on position 4 of the table.
      * The counter is in the kitchen, next to the fridge.
    goals: ["On(nut, counter)"]

  - id: household_e29
    steps: |
      1. Go to the kitchen.
      2. Open the fridge.
      3. Go to the bar.
      4. Pick up the milk and the tea.
      5. Go to the fridge.
      6. Put them in the fridge.
    goals: ["Open(fridge)", "On(milk, fridge)", "On(tea, fridge)"]

  - id: household_e30
    steps: |
      ## Plan

      1. Take the chocolate from position 1 of the table.
      2. Go to the shelf.
      3. Set it on position 2 of layer 2.

      **Note:** position 2 of layer 2 is empty in the current map.
    goals: ["On(chocolate, position_22)"]
