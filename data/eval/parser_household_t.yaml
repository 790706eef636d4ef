scene: scenes/household_service.xml
lists:
  - id: household_t_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the table.
      4. Place the coke on position 8 of the table.
      5. Go to the desk.
    goals: ["On(coke, table_position_8)", "Near(desk)"]
  - id: household_t_02_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 4.
      3. Place object 4 on position 31.
      4. Pick up object 2.
      5. Place object 2 on position 33.
      6. Go to the table.
      7. Pick up the bread.
      8. Go to the kitchen.
      9. Place the bread on the top of the counter.
    goals: ["On(object_4, position_31)", "On(object_2, position_33)", "On(bread, counter_top)"]
  - id: household_t_03_terse
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the table.
      5. Place the juice on position 9 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_9)"]
  - id: household_t_04_terse_error
    errors: true
    steps: |
      1. Go to the garage.
      2. Go to the table.
      3. Pick up the candy.
      4. Go to the desk.
      5. Place the candy on the top of the desk.
      6. Go to the living room.
    goals: ["On(candy, desk_top)", "Near(living_room)"]
  - id: household_t_05_terse_error
    errors: true
    steps: |
      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the fridge.
      4. Open the fridge.
      5. Place the milk on position 2 of the fridge.
      6. Wipe the top of the counter.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]
  - id: household_t_06_terse
    steps: |
      1. Go to the table.
      2. Pick up the box of cookies.
      3. Go to the desk.
      4. Place the box of cookies on the top of the desk.
      5. Go to the bar.
      6. Pick up the water.
    goals: ["On(cookie_box, desk_top)", "Holding(water)"]  # no Near: see README_set_t.md
  - id: household_t_07_chatty
    steps: |
      Sure! Here's a plan to bring a snack to the desk:

      1. Go to the table. (All the snacks are on the table.)
      2. Pick up the potato chips.
      3. Go to the desk.
      4. Place the potato chips on the top of the desk. (There's plenty of free space there.)

      Enjoy your snack!
    goals: ["On(potato_chips, desk_top)"]
  - id: household_t_08_chatty
    steps: |
      Happy to help! Here are the steps:

      1. Go to the bar.
      2. Pick up the tea.
      3. Go to the table.
      4. Place the tea on position 10 of the table.

      Correction: step 4 should be "Place the tea on position 12 of the table".

      Let me know if you need anything else!
    goals: ["On(tea, table_position_12)"]
  - id: household_t_09_chatty
    steps: |
      I'd love to help, but there are two red blocks on the shelf (one on layer 1 and one on layer 3), so I'm not sure which one you mean.

      QUESTION: Which red block do you want on the table, the one on layer 1 or the one on layer 3?
    goals: []
  - id: household_t_10_chatty_error
    errors: true
    steps: |
      Alright, here's what I'd do:

      1. Go to the shelf.
      2. Pick up the green block. (It's on layer 1.)
      3. Place the green block on position 4 of layer 1.
      4. Pick up the blue block. [the one on the shelf]
      5. Place the blue block on position 5 of layer 1.

      That should organize the shelf nicely!
    goals: ["On(object_2, position_14)"]
  - id: household_t_11_chatty_error
    errors: true
    steps: |
      Of course! Here's the plan for the drinks:

      1. Go to the bar.
      2. Pick up the milk.
      3. Place the milk on the front of position 4 of the bar.
      4. Pick up the lemonade. [it should be right next to the milk]
      5. Place the lemonade on the front of position 2 of the bar.
      6. Go to the living room.

      All done, the drinks are lined up at the front of the bar and the robot is back with you.
    goals: ["On(milk, bar_front_4)", "Near(living_room)"]
  - id: household_t_12_chatty
    steps: |
      Sure, here is how the robot can tidy up the table:

      1. Go to the table.
      2. Pick up the nut. [position 4 of the table]
      3. Go to the shelf.
      4. Place the nut on position 4 of layer 2.
      5. Go to the table.
      6. Pick up the cookie.
      7. Go to the shelf.
      8. Place the cookie on position 5 of layer 2.
      9. Go to the kitchen.

      Correction: step 8 should be "Place the cookie on position 3 of layer 1".

      I hope that helps!
    goals: ["On(nut, position_24)", "On(cookie, position_13)", "Near(kitchen)"]
  - id: household_t_13_markdown
    steps: |
      ## Plan: bring a drink to the desk

      1. **Go to** the bar.
      2. **Pick up** the water.
         - *the water* stands on position 2 of the bar
      3. **Go to** the desk.
      4. **Place** the water on the **top of the desk**.
         - any free spot will do
    goals: ["On(water, desk_top)"]
  - id: household_t_14_markdown
    steps: |
      | # | Action | Target |
      |---|--------|--------|
      | 1 | Go to | shelf |
      | 2 | Pick up | yellow block |
      | 3 | Go to | table |
      | 4 | Place | yellow block on position 14 of the table |
      | 5 | Go to | shelf |
      | 6 | Pick up | green block |
      | 7 | Go to | table |
      | 8 | Place | green block on position 15 of the table |
    goals: ["On(object_4, table_position_14)", "On(object_2, table_position_15)"]
  - id: household_t_15_markdown
    steps: |
      ```json
      [
        {"step": 1, "action": "go to", "target": "fridge"},
        {"step": 2, "action": "open", "target": "fridge"},
        {"step": 3, "action": "pick up", "object": "juice"},
        {"step": 4, "action": "go to", "target": "counter"},
        {"step": 5, "action": "place", "object": "juice", "target": "top of the counter"},
        {"step": 6, "action": "go to", "target": "living room"}
      ]
      ```
    goals: ["Open(fridge)", "On(juice, counter_top)", "Near(living_room)"]
  - id: household_t_16_markdown_error
    errors: true
    steps: |
      **Steps:**

      ```
      1. Go to the table.
      2. Pick up the sandwich.
      3. Place the sandwich on position 16 of the table.
      4. Pick up the candy.
      5. Place the candy on position 17 of the table.
      ```
    goals: ["On(candy, table_position_17)"]
  - id: household_t_17_markdown_error
    errors: true
    steps: |
      ### Steps

      - **1.** Go to the bar.
      - **2.** Push the box to the side.
      - **3.** Pick up the coke.
      - **4.** Place the coke on the **front of position 1 of the bar**.
      - **5.** Go to the table.
    goals: ["On(coke, bar_front_1)", "Near(table)"]
  - id: household_t_18_drifting
    steps: |
      1. go to [bar]
      2. pick up milk
      3. go to [table]
      4. place milk on table_position_11
      5. go_to(living_room)
    goals: ["On(milk, table_position_11)", "Near(living_room)"]
  - id: household_t_19_drifting
    steps: |
      1. head to the table n grab the chocolate
      2. bring it to the desk and set it down on the top of the desk
      3. then fetch the candy too and drop it next to the chocolate
      4. now the shelf: both blocks on layer 1 go on the table, first the red one onto position 8 of the table, then the green one onto position 9 of the table
    goals: ["On(chocolate, desk_top)", "On(candy, desk_top)", "On(object_1, table_position_8)", "On(object_2, table_position_9)"]
  - id: household_t_20_drifting_error
    errors: true
    steps: |
      1. Go to the shelf and pick up the red block on layer 3
      2. go to the table, place it on position 13 of the table
      3. back to the shelf, take the blue one and put it on position 14 of the table
      4. go to the kichen
    goals: ["On(object_5, table_position_13)", "Near(kitchen)"]
  - id: household_t_21_drifting
    steps: |
      1. Go to the bar
      2. Pick up the
      Let me start again:
      1. Go to the bar.
      2. Pick up the drink between the water and the milk.
      3. Go to the shelf.
      4. Put it on the first position of the top layer.
      5. Go to the fridge and open it.
    goals: ["On(tea, position_31)", "Open(fridge)"]  # no Near: see README_set_t.md
  - id: household_t_22_drifting_error
    errors: true
    steps: |
      1. go to the pantry
      2. go to the tabel
      3. pick up the chocolte
      4. go to the shelf, put it on position 4 of layer 3
    goals: ["On(chocolate, position_34)"]
  - id: household_t_23_drifting_error
    errors: true
    steps: |
      1. Go to the bar.
      2. Take the coke and bring it to the table, put it on position 18 of the table.
      3. switch on the TV
      4. go back to the bar, grab the water and carry it to the counter, set it on the top of the counter
      5. pick up the banana and put it next to the water
    goals: ["On(coke, table_position_18)", "On(water, counter_top)"]
  - id: household_t_24_reasoning
    steps: |
      <think>
      The user wants something cold to drink at the desk. The juice is in the fridge, which is closed, so I need to open it first. Then I take the juice to the desk.
      </think>
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the desk.
      5. Place the juice on the top of the desk.
    goals: ["Open(fridge)", "On(juice, desk_top)"]
  - id: household_t_25_reasoning
    steps: |
      Analysis: The user asks to put the box of cookies in the fridge and then to come back to the living room. Position 1 of the fridge holds the juice; position 2 of the fridge is free.
      Plan: go to the table, take the box of cookies, go to the fridge, open it, place the box on position 2 of the fridge, return to the living room.

      Final answer:
      1. Go to the table.
      2. Pick up the box of cookies.
      3. Go to the fridge.
      4. Open the fridge.
      5. Place the box of cookies on position 2 of the fridge.
      6. Go to the living room.
    goals: ["Open(fridge)", "On(cookie_box, fridge_position_2)", "Near(living_room)"]
  - id: household_t_26_reasoning
    steps: |
      <think>
      "Bring me the block." There are six blocks on the shelf: two red, one green, two blue and one yellow. I can't tell which one is meant, so I have to ask.
      </think>
      QUESTION: Which block should I bring you: a red, the green, a blue or the yellow one, and from which layer?
    goals: []
  - id: household_t_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The user wants the bread put away in the kitchen and then a drink from the bar.

      Answer:
      1. Go to the table.
      2. Pick up the bread.
      3. Go to the kitchen.
      4. Place the bread on the top of the counter.
      5. Go to the bar.
      6. Pick up the drink.
    goals: ["On(bread, counter_top)", "Near(bar)"]
  - id: household_t_28_reasoning_error
    errors: true
    steps: |
      <think>
      The yellow block should go to the table. Afterwards the robot should check the balcony and then wait in the kitchen.
      </think>
      Final answer:
      1. Go to the shelf.
      2. Pick up the yellow block.
      3. Go to the table.
      4. Place the yellow block on position 13 of the table.
      5. Go to the balcony.
      6. Go to the kitchen.
    goals: ["On(object_4, table_position_13)", "Near(kitchen)"]
