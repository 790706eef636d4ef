scene: scenes/household_service.xml
lists:
  - id: household_y_01_terse
    steps: |
      1. Go to the table.
      2. Pick up the chocolate.
      3. Go to the kitchen.
      4. Place it on top of the counter.
    goals: ["On(chocolate, counter_top)"]
  - id: household_y_02_terse
    steps: |
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the living room.
      5. Place it on position 8 of the table.
      6. Go to the desk.
    goals: ["Open(fridge)", "On(juice, table_position_8)", "Near(desk)"]
  - id: household_y_03_terse_error
    errors: true
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Place it on front of position 1 of the bar.
      4. Pick up the beer.
    goals: ["On(coke, bar_front_1)"]
  - id: household_y_04_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 2.
      3. Place it on position 13.
      4. Pick up object 4.
      5. Place it on position 24.
    goals: ["On(object_2, position_13)", "On(object_4, position_24)"]
  - id: household_y_05_terse_error
    errors: true
    steps: |
      1. Go to the table.
      2. Pick up the cookie.
      3. Go to the desk.
      4. Place it on top of the desk.
      5. Go to the table.
      6. Pick up the potato chips.
      7. Place them on the sofa.
    goals: ["On(cookie, desk_top)"]
  - id: household_y_06_terse
    steps: |
      1. Go to the bar.
      2. Pick up the milk.
      3. Place it on front of position 4 of the bar.
      4. Pick up the water.
      5. Go to the living room.
      6. Place it on position 9 of the table.
      7. Go to the kitchen.
    goals: ["On(milk, bar_front_4)", "On(water, table_position_9)", "Near(kitchen)"]
  - id: household_y_07_chatty
    steps: |
      Sure! Here's how the robot can bring a snack over to the desk:

      1. Go to the table. (All the snacks are there.)
      2. Pick up the candy.
      3. Go to the desk.
      4. Place it on top of the desk. (Right in front of you.)

      Enjoy your snack!
    goals: ["On(candy, desk_top)"]
  - id: household_y_08_chatty
    steps: |
      Of course! Here is the plan to chill the tea:

      1. Go to the fridge.
      2. Open the fridge.
      3. Go to the bar.
      4. Pick up the tea.
      5. Go to the fridge.
      6. Place it on position 1 of the fridge.

      Correction: step 6 should be "Place it on position 2 of the fridge", because the juice already stands on position 1.
    goals: ["Open(fridge)", "On(tea, fridge_position_2)"]
  - id: household_y_09_chatty_error
    errors: true
    steps: |
      No problem, I'll tidy up the shelf a bit:

      1. Go to the shelf. [it's in the living room]
      2. Pick up the yellow block. [from layer 2]
      3. Place it on position 3 of layer 1.
      4. Pick up the blue block. [the robot keeps it in hand for you]

      Let me know if anything else needs moving!
    goals: ["On(object_4, position_13)"]
  - id: household_y_10_chatty_error
    errors: true
    steps: |
      Happy to help! Here's the plan for your drink:

      1. Go to the bar.
      2. Pick up the coke. (It's the red can.)
      3. Go to the living room.
      4. Place it on position 10 of the table.
      5. Turn on the TV. (So you can relax.)
      6. Go to the desk.

      Cheers!
    goals: ["On(coke, table_position_10)", "Near(desk)"]
  - id: household_y_11_chatty
    steps: |
      I want to make sure I get this right. You asked for "the block", but there are six blocks on the shelf in different colors.

      QUESTION: Which block would you like me to bring to the table?
    goals: []
  - id: household_y_12_markdown
    steps: |
      ## Plan: cookies to the kitchen

      1. **Go to** the table.
      2. **Pick up** the box of cookies.
      3. **Go to** the kitchen.
      4. **Place** it on **top of the counter**.
      5. **Go to** the living room.
    goals: ["On(cookie_box, counter_top)", "Near(living_room)"]
  - id: household_y_13_markdown
    steps: |
      | # | Step |
      |---|------|
      | 1 | Go to the shelf |
      | 2 | Pick up the red block on layer 3 |
      | 3 | Place it on position 4 of layer 3 |
      | 4 | Pick up the blue block on layer 2 |
      | 5 | Place it on position 5 of layer 1 |
    goals: ["On(object_5, position_34)", "On(object_3, position_15)"]
  - id: household_y_14_markdown
    steps: |
      Steps:

      ```json
      [
        "Go to the kitchen",
        "Open the fridge",
        "Pick up the juice",
        "Go to the desk",
        "Place the juice on top of the desk"
      ]
      ```
    goals: ["Open(fridge)", "On(juice, desk_top)"]
  - id: household_y_15_markdown_error
    errors: true
    steps: |
      ### Steps

      - **1. Go to the table**
        - the table is in the living room
      - **2. Pick up the nut**
      - **3. Go to the bar**
      - **4. Place it on front of position 2 of the bar**
      - **5. Pick up the apple**
    goals: ["On(nut, bar_front_2)"]
  - id: household_y_16_markdown
    steps: |
      ```
      1. Go to the bar.
      2. Pick up the box.
      3. Go to the living room.
      4. Place it on position 18 of the table.
      5. Go to the kitchen.
      ```
    goals: ["On(box, table_position_18)", "Near(kitchen)"]
  - id: household_y_17_markdown_error
    errors: true
    steps: |
      **Goal:** bread onto the shelf, then hold a block.

      1. Go to the table.
      2. Pick up **the bread**.
      3. Go to the shelf.
      4. Place it on **position 4 of layer 2**.
      5. Pick up **the red block**.
    goals: ["On(bread, position_24)"]
  - id: household_y_18_drifting
    steps: |
      Step 1: go to kitchen
      Step 2: grab milk from bar_position_4
      Step 3: go to living_room and drop it on table_position_11
      Step 4: go to desk
    goals: ["On(milk, table_position_11)", "Near(desk)"]
  - id: household_y_19_drifting
    steps: |
      1. Go to the table, pick up the cookie and bring it to the kitchen.
      2. set it down on the countr top
      3. then go back to the living room
    goals: ["On(cookie, counter_top)", "Near(living_room)"]
  - id: household_y_20_drifting_error
    errors: true
    steps: |
      1. grab the blue block on the top layer of the shelf
      2. put it in position 34 (the free one right beside it)
      3. fetch the water from the bar
      4. take it to the dining room and put it down there
    goals: ["On(object_6, position_34)"]
  - id: household_y_21_drifting
    steps: |
      1. Go to the kitchen.
      2. Pick up the tea.
      oops, let me restart.
      1. go to the bar
      2. pick up the tea
      3. go to the table and place it on table position 12 - no wait, table position 13
      4. go to the kitchen
    goals: ["On(tea, table_position_13)", "Near(kitchen)"]
  - id: household_y_22_drifting_error
    errors: true
    steps: |
      ok moving both red blocks to the table:
      1. go to shelf
      2. take object_1 and put it on table_position_14
      3. take object_5 and put it on table_position_15
      4. wipe the table
      5. go to the kitchen
    goals: ["On(object_1, table_position_14)", "On(object_5, table_position_15)", "Near(kitchen)"]
  - id: household_y_23_drifting_error
    errors: true
    steps: |
      1. Go to the table [table].
      2. Pick up the chocolate [chocolate] and move it from table position 1 to bar front 3 [bar_front_3].
      3. grab the blue one from the shelf
    goals: ["On(chocolate, bar_front_3)"]
  - id: household_y_24_reasoning
    steps: |
      <think>
      The user is thirsty and wants a drink at the desk. The coke is on position 1 of the bar in the
      kitchen and the robot is in the living room. I'll fetch it and put it on the top of the desk.
      </think>
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the desk.
      4. Place it on top of the desk.
    goals: ["On(coke, desk_top)"]
  - id: household_y_25_reasoning
    steps: |
      Analysis: The milk should be kept cold, and afterwards the user wants the robot to hold the
      potato chips. The fridge is closed and its position 2 is free.

      Plan: open the fridge, put the milk on position 2 of the fridge, then pick up the potato chips.

      Answer:
      1. Go to the fridge.
      2. Open the fridge.
      3. Go to the bar.
      4. Pick up the milk.
      5. Go to the fridge.
      6. Place it on position 2 of the fridge.
      7. Go to the table.
      8. Pick up the potato chips.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)", "Holding(potato_chips)"]
  - id: household_y_26_reasoning_error
    errors: true
    steps: |
      Reasoning: The user wants the candy on the kitchen counter and something warmed up. The candy is
      on the table in the living room. The microwave is in the kitchen.

      Final answer:
      1. Go to the table.
      2. Pick up the candy.
      3. Go to the kitchen.
      4. Place it on top of the counter.
      5. Open the microwave.
    goals: ["On(candy, counter_top)"]
  - id: household_y_27_reasoning_error
    errors: true
    steps: |
      <think>
      Juice is in the fridge, which is closed. Take it to the table, position 16 is free.
      The desk looks dusty, clean it. Then wait by the shelf.
      </think>
      Final answer:
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the living room.
      5. Place it on position 16 of the table.
      6. Clean the desk.
      7. Go to the shelf.
    goals: ["Open(fridge)", "On(juice, table_position_16)", "Near(shelf)"]
  - id: household_y_28_reasoning
    steps: |
      <think>
      The user says "put the drink in the fridge". Drinks: coke, water, tea, milk and juice, and the
      juice is already in the fridge. Four drinks still fit, so I cannot tell which one is meant.
      </think>
      QUESTION: Which drink should I put in the fridge: the coke, the water, the tea or the milk?
    goals: []
