scene: scenes/household_service.xml
lists:
  # ---------------------------------------------------------------- terse
  - id: household_x_01_terse
    steps: |
      1. Go to the kitchen.
      2. Pick up the coke.
      3. Go to the living room.
      4. Place the coke on position 8 of the table.
    goals: ["On(coke, table_position_8)"]

  - id: household_x_02_terse
    steps: |
      1. Go to the table.
      2. Pick up the chocolate.
      3. Go to the desk.
      4. Place the chocolate on the top of the desk.
      5. Go to the living room.
    goals: ["On(chocolate, desk_top)", "Near(living_room)"]

  - id: household_x_03_terse_error
    errors: true
    steps: |
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the yogurt.
      4. Pick up the milk.
      5. Place the milk on position 2 of the fridge.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_x_04_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 1.
      3. Place object 1 on position 13.
      4. Pick up object 5.
      5. Place object 5 on position 14.
    goals: ["On(object_1, position_13)", "On(object_5, position_14)"]

  - id: household_x_05_terse_error
    errors: true
    steps: |
      1. Go to the kitchen.
      2. Pick up the tea.
      3. Place the tea on the top of the counter.
      4. Wipe the bar.
      5. Go to the living room.
    goals: ["On(tea, counter_top)", "Near(living_room)"]

  - id: household_x_06_terse
    steps: |
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
    goals: ["Open(fridge)", "Holding(juice)"]

  # ---------------------------------------------------------------- chatty
  - id: household_x_07_chatty
    steps: |
      Sure thing! Here's a plan to set out a drink and a snack for you:

      1. Go to the kitchen. (The drinks are on the bar.)
      2. Pick up the water.
      3. Go to the living room.
      4. Place the water on position 9 of the table. (Right next to the snacks.)
      5. Pick up the candy. [it's on position 5 of the table]
      6. Go to the desk.
      7. Place the candy on the top of the desk.

      Enjoy your snack! 😊
    goals: ["On(water, table_position_9)", "On(candy, desk_top)"]

  - id: household_x_08_chatty
    steps: |
      Here you go! These steps rearrange the blocks on the shelf:

      1. Go to the shelf.
      2. Pick up the yellow block.
      3. Place it on position 5 of layer 2.
      4. Pick up the green block.
      5. Place it on position 4 of layer 2.
      6. Go to the living room.

      Correction: step 3 should be "Place it on position 2 of layer 2", so that the two blocks end up side by side.
    goals: ["On(object_4, position_22)", "On(object_2, position_24)", "Near(living_room)"]

  - id: household_x_09_chatty
    steps: |
      I'd be glad to help! However, there are two red blocks in the house, one on layer 1 and one on layer 3 of the shelf, and I don't want to bring the wrong one.

      QUESTION: Which red block should I bring to the table, the one on layer 1 or the one on layer 3?
    goals: []

  - id: household_x_10_chatty_error
    errors: true
    steps: |
      Okay, let me get that done for you.

      1. Go to the shelf. (It's in the living room.)
      2. Pick up the red block.
      3. Place the red block on position 10 of the table.
      4. Pick up the blue block on layer 3.
      5. Place it on position 11 of the table.

      Let me know if you'd like them arranged differently!
    goals: ["On(object_6, table_position_11)"]

  - id: household_x_11_chatty_error
    errors: true
    steps: |
      Of course! Here's what the robot should do:

      1. Go to the kitchen.
      2. Pick up the milk. (from the bar)
      3. Go to the living room.
      4. Place the milk on the coffee table.
      5. Pick up the nut. (It's on the table.)
      6. Place it on position 12 of the table.

      Note: I'm assuming the milk carton is still closed, so it won't spill.
    goals: ["On(nut, table_position_12)"]

  - id: household_x_12_chatty
    steps: |
      Absolutely! To put the juice out on the bar:

      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the bar.
      5. Place the juice on front of position 1 of the bar.
      6. Go to the living room.

      (Remember that the fridge door is still open, you may want to close it later.) Have a nice day!
    goals: ["Open(fridge)", "On(juice, bar_front_1)", "Near(living_room)"]

  # ---------------------------------------------------------------- markdown
  - id: household_x_13_markdown
    steps: |
      ## Steps to tidy the table

      1. **Go to** the table.
      2. **Pick up** the potato chips.
      3. **Go to** the kitchen.
      4. **Place** the potato chips on the **top of the counter**.
      5. **Go to** the living room.
    goals: ["On(potato_chips, counter_top)", "Near(living_room)"]

  - id: household_x_14_markdown
    steps: |
      | #  | Action  | Target                                  |
      |----|---------|-----------------------------------------|
      | 1  | Go to   | kitchen                                 |
      | 2  | Pick up | coke                                    |
      | 3  | Go to   | shelf                                   |
      | 4  | Place   | coke on position 4 of layer 1           |
      | 5  | Pick up | blue block on layer 2                   |
      | 6  | Place   | blue block on position 3 of layer 3     |
    goals: ["On(coke, position_14)", "On(object_3, position_33)"]

  - id: household_x_15_markdown_error
    errors: true
    steps: |
      ```json
      [
        "Go to the kitchen.",
        "Pick up the milk.",
        "Place the milk in the microwave.",
        "Pick up the tea.",
        "Go to the living room.",
        "Place the tea on position 13 of the table."
      ]
      ```
    goals: ["On(tea, table_position_13)"]

  - id: household_x_16_markdown
    steps: |
      ### Task: put the juice on the desk

      - **Kitchen**
        - Go to the fridge.
        - Open the fridge.
        - Pick up the juice.
      - **Living room**
        - Go to the desk.
        - Place the juice on the top of the desk.
    goals: ["Open(fridge)", "On(juice, desk_top)"]

  - id: household_x_17_markdown_error
    errors: true
    steps: |
      **Plan**

      ```
      1. Go to the table.
      2. Pick up the cookie.
      3. Go to the shelf.
      4. Place the cookie on position 3.
      5. Pick up the yellow block.
      6. Place it on position 15.
      ```
    goals: ["On(object_4, position_15)"]

  # ---------------------------------------------------------------- drifting
  - id: household_x_18_drifting
    steps: |
      1. go to kitchen, grab the coke [coke]
      2. bring it to the living room and set it down on table_position_14
      3. then fetch the tea too and put it on table_position_15
    goals: ["On(coke, table_position_14)", "On(tea, table_position_15)"]

  - id: household_x_19_drifting_error
    errors: true
    steps: |
      1. go too the kitchn
      2. opne the fridge
      3. take the milk and put it into the fridge (position 2)
      4. grab the beer too and drop it on the counter
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_x_20_drifting
    steps: |
      1. Move the bread from the table to the top of the desk.
      2. Move the box of cookies from position 7 of the table to the counter.
      3. go back to the living room
    goals: ["On(bread, desk_top)", "On(cookie_box, counter)", "Near(living_room)"]

  - id: household_x_21_drifting_error
    errors: true
    steps: |
      1. go to shelf
      2. pick up the blue one
      wait, restart:
      1. Go to the shelf.
      2. Pick up the blue block [object_3].
      3. Place it on position_24.
      4. pick up the red block and put it on position 25
    goals: ["On(object_3, position_24)"]

  - id: household_x_22_drifting
    steps: |
      1. Go to the kitchen and pick up the tea, then go back to the living room and put it on position 16 of the table.
      2. Now the nut: pick it up and place it on position 1 of layer 3.
      3. go to the table
    goals: ["On(tea, table_position_16)", "On(nut, position_31)", "Near(table)"]

  - id: household_x_23_drifting_error
    errors: true
    steps: |
      1. go to the bar
      2. push the box aside
      3. grab milk, place on bar_front_4
      4. grab water, place on bar_front_2
      5. go to living_room
    goals: ["On(milk, bar_front_4)", "On(water, bar_front_2)", "Near(living_room)"]

  # ---------------------------------------------------------------- reasoning
  - id: household_x_24_reasoning
    steps: |
      <think>
      The user wants something cold to drink at the table. The drinks are the coke, water, tea and milk on the bar and the juice in the fridge. Only the juice is in the fridge, so it is the cold one. The fridge is closed, so I must open it first. Free positions on the table start at position 8.
      </think>
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the table.
      5. Place the juice on position 10 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_10)"]

  - id: household_x_25_reasoning
    steps: |
      <think>
      "Bring me a snack." The snacks are the chocolate, the cookie, the nut, the candy, the potato chips and the box of cookies, all on the table. The user did not say which one, and I should not guess.
      </think>
      QUESTION: Which snack would you like: the chocolate, the cookie, the nut, the candy, the potato chips or the box of cookies?
    goals: []

  - id: household_x_26_reasoning_error
    errors: true
    steps: |
      Plan: The user wants breakfast on the table. The bread is already on the table. The milk is on the bar. The cereal is probably in the kitchen too.
      Reasoning: Both the milk and the cereal are in the kitchen, so I go there once.

      Final answer:
      1. Go to the kitchen.
      2. Pick up the cereal.
      3. Pick up the milk.
      4. Go to the table.
      5. Place the milk on position 17 of the table.
    goals: ["On(milk, table_position_17)"]

  - id: household_x_27_reasoning
    steps: |
      Analysis: The user wants the blocks of layer 3 on the table. Layer 3 holds the red block (position 2 of layer 3) and the blue block (position 5 of layer 3). The other red block and blue block are on layers 1 and 2 and must stay. The table has free positions from 8 to 18.

      Answer:
      1. Go to the shelf.
      2. Pick up the red block on layer 3.
      3. Go to the table.
      4. Place it on position 18 of the table.
      5. Go to the shelf.
      6. Pick up the blue block on layer 3.
      7. Go to the table.
      8. Place it on position 12 of the table.
    goals: ["On(object_5, table_position_18)", "On(object_6, table_position_12)"]

  - id: household_x_28_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants the coke to get cold. It is on position 1 of the bar. The fridge is closed; position 2 of the fridge is free (the juice is on position 1). After putting it in, make the fridge colder.
      </think>
      Answer:
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the fridge.
      4. Open the fridge.
      5. Place the coke on position 2 of the fridge.
      6. Turn the fridge thermostat to the coldest setting.
    goals: ["Open(fridge)", "On(coke, fridge_position_2)"]
