scene: scenes/household_service.xml
lists:
  - id: household_ad_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the table.
      4. Place the coke on position 8 of the table.
    goals: ["On(coke, table_position_8)"]
  - id: household_ad_02_terse
    steps: |
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the living room.
      5. Place the juice on top of the desk.
    goals: ["Open(fridge)", "On(juice, desk_top)"]
  - id: household_ad_03_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 4.
      3. Place object 4 on position 24.
      4. Pick up object 2.
      5. Place object 2 on position 13.
      6. Go to the kitchen.
    goals: ["On(object_4, position_24)", "On(object_2, position_13)", "Near(kitchen)"]
  - id: household_ad_04_terse
    steps: |
      1. Go to the table.
      2. Pick up the potato chips.
    goals: ["Holding(potato_chips)"]
  - id: household_ad_05_terse_error
    errors: true
    steps: |
      1. Go to the bar.
      2. Pick up the beer.
      3. Pick up the milk.
      4. Place the milk on top of the counter.
    goals: ["On(milk, counter_top)"]
  - id: household_ad_06_terse_error
    errors: true
    steps: |
      1. Go to the shelf.
      2. Pick up the yellow block.
      3. Place the yellow block on position 4 of layer 3.
      4. Pick up the red block.
    goals: ["On(object_4, position_34)"]
  - id: household_ad_07_chatty
    steps: |
      Sure thing! Here's how the robot can bring a snack to the desk:

      1. Go to the table. (the snacks are all there)
      2. Pick up the chocolate. (it's at position 1 of the table)
      3. Go to the desk.
      4. Place the chocolate on top of the desk. (so you can reach it while working)

      Enjoy your snack!
    goals: ["On(chocolate, desk_top)"]
  - id: household_ad_08_chatty
    steps: |
      Here you go, the steps to tidy up the drinks:

      1. Go to the bar.
      2. Pick up the water.
      3. Go to the table.
      4. Place the water on position 9 of the table.
      5. Go to the bar.
      6. Pick up the tea.
      7. Place the tea on front of position 2 of the bar. (in front of where the water was)

      Correction: step 4 should be "Place the water on position 10 of the table."

      Cheers!
    goals: ["On(water, table_position_10)", "On(tea, bar_front_2)"]
  - id: household_ad_09_chatty
    steps: |
      Thanks for the request! There are two red blocks on the shelf (one on layer 1 and one on layer 3), so before moving anything I need to know which one you mean.

      QUESTION: Which red block should I bring, the one on layer 1 or the one on layer 3?
    goals: []
  - id: household_ad_10_chatty_error
    errors: true
    steps: |
      Okay! Here is the plan:

      1. Go to the table. (the cookies are there)
      2. Pick up the box of cookies.
      3. Go to the living room.
      4. Place the box of cookies on the sofa. (the user is sitting there)
      5. Go to the table.
      6. Pick up the candy.
      7. Place the candy on top of the desk.

      Hope that works for you.
    goals: ["On(candy, desk_top)"]
  - id: household_ad_11_chatty_error
    errors: true
    steps: |
      Great question! Here's what I'd do:

      1. Go to the kitchen.
      2. Open the fridge. (the juice is inside)
      3. Pick up the juice.
      4. Pour the juice into a glass. (nobody likes drinking from the bottle)
      5. Go to the table.
      6. Place the juice on position 11 of the table.

      Let me know if you want anything else!
    goals: ["Open(fridge)", "On(juice, table_position_11)"]
  - id: household_ad_12_chatty
    steps: |
      No problem! Here are the steps:

      1. Go to the kitchen.
      2. Open the fridge. (so there is room for the milk)
      3. Go to the bar.
      4. Pick up the milk.
      5. Go to the fridge.
      6. Place the milk on position 2 of the fridge.
      7. Go to the living room.

      Correction: step 7 should be "Go to the table."

      That's all, the milk will stay cold now.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)", "Near(table)"]
  - id: household_ad_13_markdown
    steps: |
      # Plan: bring drinks to the table

      ## Steps
      1. **Go to** the bar
      2. **Pick up** the coke
         - the red can at position 1 of the bar
      3. **Go to** the table
      4. **Place** the coke on **position 12 of the table**
      5. **Go to** the bar
      6. **Pick up** the tea
      7. **Go to** the table
      8. **Place** the tea on **position 13 of the table**
    goals: ["On(coke, table_position_12)", "On(tea, table_position_13)"]
  - id: household_ad_14_markdown
    steps: |
      | # | Step |
      |---|------|
      | 1 | Go to the shelf |
      | 2 | Pick up the blue block on layer 2 |
      | 3 | Place the blue block on position 5 of layer 1 |
      | 4 | Go to the desk |
    goals: ["On(object_3, position_15)", "Near(desk)"]
  - id: household_ad_15_markdown
    steps: |
      Here is the plan as a list of steps:

      ```json
      [
        "Go to the table.",
        "Pick up the bread.",
        "Go to the counter.",
        "Place the bread on top of the counter.",
        "Go to the living room."
      ]
      ```
    goals: ["On(bread, counter_top)", "Near(living_room)"]
  - id: household_ad_16_markdown_error
    errors: true
    steps: |
      ```
      1. Go to the table.
      2. Pick up the apple.
      3. Pick up the nut.
      4. Go to the shelf.
      5. Place the nut on position 2 of layer 2.
      ```
    goals: ["On(nut, position_22)"]
  - id: household_ad_17_markdown_error
    errors: true
    steps: |
      ## Steps

      1. **Go to** the table.
      2. **Wipe** the table.
      3. **Pick up** the cookie.
      4. **Go to** the bar.
      5. **Place** the cookie on *front of position 3 of the bar*.
      6. **Pick up** the blue block.
    goals: ["On(cookie, bar_front_3)"]
  - id: household_ad_18_drifting
    steps: |
      1. go to bar, grab the water and bring it to the table, set it down on table_position_14
      2. take [tea] to position 15 of the table
    goals: ["On(water, table_position_14)", "On(tea, table_position_15)"]
  - id: household_ad_19_drifting
    steps: |
      1. move the choclate from the table to the top of teh desk
      2. move the nut from position 4 of the table to position 16 of the table
      3. go to kitchn
    goals: ["On(chocolate, desk_top)", "On(nut, table_position_16)", "Near(kitchen)"]
  - id: household_ad_20_drifting
    steps: |
      1. Go to the shelf
      2. Pick up the green block and put it on position 3 of layer 1... wait no, position 4 of layer 1
      3. Then fetch the yellow one (the block) and drop it on position 5 of layer 2.
    goals: ["On(object_2, position_14)", "On(object_4, position_25)"]
  - id: household_ad_21_drifting_error
    errors: true
    steps: |
      1. goto bar, pick [milk] and place it on bar_front_4
      2. shake the juice
      3. go to shelf; grab cookie_box -> position_33
    goals: ["On(milk, bar_front_4)", "On(cookie_box, position_33)"]
  - id: household_ad_22_drifting_error
    errors: true
    steps: |
      1) go to the table
      2) pick up the candy and the cookie and put them on top of the desk
      3) grab the banana
    goals: ["On(candy, desk_top)", "On(cookie, desk_top)"]
  - id: household_ad_23_drifting_error
    errors: true
    steps: |
      Step 1: go to the kitchen
      Step 2: open fridge
      Step 3: take out the juice and put it on top of the counter
      Step 4: grab the coke and place it in the microwave
      Step 5: go to living room
    goals: ["Open(fridge)", "On(juice, counter_top)", "Near(living_room)"]
  - id: household_ad_24_reasoning
    steps: |
      <think>
      The user wants tea at the desk. Drinks: coke, water, tea and milk are on the bar, the juice is in the closed fridge. The tea is at position 3 of the bar.
      </think>
      1. Go to the bar.
      2. Pick up the tea.
      3. Go to the desk.
      4. Place the tea on top of the desk.
    goals: ["On(tea, desk_top)"]
  - id: household_ad_25_reasoning
    steps: |
      Plan: The red block on layer 3 must go to the table; afterwards the robot waits in the kitchen.
      Reasoning: object 5 is the red block at position 2 of layer 3. Position 18 of the table is free.

      Answer:
      1. Go to the shelf.
      2. Pick up the red block on layer 3.
      3. Go to the table.
      4. Place the red block on position 18 of the table.
      5. Go to the kitchen.
    goals: ["On(object_5, table_position_18)", "Near(kitchen)"]
  - id: household_ad_26_reasoning
    steps: |
      Analysis: The user asked me to "put the snack away". The map has several snacks: the chocolate, the cookie, the nut, the candy, the potato chips and the box of cookies. I cannot tell which one is meant.

      Final answer:
      QUESTION: Which snack do you want me to put away?
    goals: []
  - id: household_ad_27_reasoning_error
    errors: true
    steps: |
      <think>
      Move the blocks off layer 1. Layer 1 holds the red block (position 1 of layer 1) and the green block (position 2 of layer 1). The green block can go to layer 2; the red block goes somewhere else.
      </think>
      Final answer:
      1. Go to the shelf.
      2. Pick up the green block.
      3. Place the green block on position 2 of layer 2.
      4. Pick up the red block on layer 1.
      5. Place the red block on position 4.
    goals: ["On(object_2, position_22)"]
  - id: household_ad_28_reasoning_error
    errors: true
    steps: |
      Reasoning: The user wants breakfast on the table: butter and milk, and the bread cut. Butter is probably in the fridge.

      Answer:
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the butter.
      4. Go to the bar.
      5. Pick up the milk.
      6. Go to the table.
      7. Place the milk on position 17 of the table.
      8. Slice the bread.
    goals: ["Open(fridge)", "On(milk, table_position_17)"]
