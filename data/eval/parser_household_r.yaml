scene: scenes/household_service.xml
lists:
  - id: household_r_01_terse
    steps: |
      1. Go to the kitchen.
      2. Pick up the coke.
      3. Go to the living room.
      4. Place it on position 8 of the table.
    goals: ["On(coke, table_position_8)"]

  - id: household_r_02_terse_error
    errors: true
    steps: |
      1. Go to the table.
      2. Pick up the bread.
      3. Go to the kitchen.
      4. Place it on top of the counter.
      5. Pick up the apple.
      6. Place the apple on front of position 1 of the bar.
      7. Go to the living room.
    goals: ["On(bread, counter_top)", "Near(living_room)"]

  - id: household_r_03_chatty
    steps: |
      Sure! I'll get some snacks ready on the desk for you.

      1. Go to the table. (All the snacks are there.)
      2. Pick up the chocolate. (position 1 of the table)
      3. Go to the desk.
      4. Place it on top of the desk.
      5. Go to the table.
      6. Pick up the cookie. (Not the box of cookies, just the single cookie.)
      7. Go to the desk.
      8. Place it on top of the desk.

      Enjoy your snacks! Let me know if you want a drink too.
    goals: ["On(chocolate, desk_top)", "On(cookie, desk_top)"]

  - id: household_r_04_markdown
    steps: |
      ### Plan: clear the bar

      1. **Go to** the bar.
      2. **Pick up** the box *(on position 5 of the bar)*.
      3. **Place** it on **front of position 5 of the bar**.
      4. **Go to** the living room.
    goals: ["On(box, bar_front_5)", "Near(living_room)"]

  - id: household_r_05_drifting
    steps: |
      1. go to kitchen, grab coke from bar_position_1
      2. bring it to the living room and put it on table_position_12
      3. then go back to the kitchen
    goals: ["On(coke, table_position_12)", "Near(kitchen)"]

  - id: household_r_06_reasoning
    steps: |
      <think>
      User: put the coke and the candy on the desk.
      The coke is on position 1 of the bar in the kitchen. The candy is on position 5 of the table in the living room. The robot is in the living room, so start with the candy.
      1. go to table 2. pick candy 3. go to desk 4. place 5. go to kitchen 6. pick coke 7. go to desk 8. place
      </think>
      Final answer:
      1. Go to the table.
      2. Pick up the candy.
      3. Go to the desk.
      4. Place it on top of the desk.
      5. Go to the kitchen.
      6. Pick up the coke.
      7. Go to the desk.
      8. Place it on top of the desk.
    goals: ["On(candy, desk_top)", "On(coke, desk_top)"]

  - id: household_r_07_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 3.
      3. Place it on position 22.
      4. Pick up object 5.
      5. Place it on position 13.
    goals: ["On(object_3, position_22)", "On(object_5, position_13)"]

  - id: household_r_08_chatty_error
    errors: true
    steps: |
      Happy to help! Here's what the robot will do:

      1. Go to the kitchen.
      2. Pick up the water. (It's on position 2 of the bar.)
      3. Go to the living room.
      4. Place it on position 9 of the table.
      5. Go to the bedroom. (to check for empty glasses)
      6. Go to the kitchen.

      Let me know if there's anything else!
    goals: ["On(water, table_position_9)", "Near(kitchen)"]

  - id: household_r_09_markdown_error
    errors: true
    steps: |
      ### Steps

      | # | Action  | Object | Place              |
      |---|---------|--------|--------------------|
      | 1 | Go to   |        | kitchen            |
      | 2 | Open    | fridge |                    |
      | 3 | Pick up | beer   |                    |
      | 4 | Place   | beer   | top of the counter |
      | 5 | Pick up | juice  |                    |
      | 6 | Place   | juice  | top of the counter |
      | 7 | Go to   |        | living room        |
    goals: ["Open(fridge)", "On(juice, counter_top)", "Near(living_room)"]

  - id: household_r_10_drifting_error
    errors: true
    steps: |
      1. go to the shelf
      2. pick up the gren block and put it on positon 33
      3. take the red block and drop it on the top of the desk
      4. go to the kitchn
    goals: ["On(object_2, position_33)", "Near(kitchen)"]

  - id: household_r_11_reasoning
    steps: |
      Reasoning: The user asks for "the cookies" to be put in the fridge. The map has a cookie (position 3 of the table) and a box of cookies (position 7 of the table). Either could be meant, so I should ask instead of guessing.

      Answer:
      QUESTION: Do you mean the cookie on position 3 of the table or the box of cookies on position 7 of the table?
    goals: []

  - id: household_r_12_terse
    steps: |
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the living room.
    goals: ["Open(fridge)", "Holding(juice)", "Near(living_room)"]

  - id: household_r_13_chatty
    steps: |
      Thanks for the request! I can see two red blocks on the shelf, one on position 1 of layer 1 and one on position 2 of layer 3, so I don't want to guess.

      QUESTION: Which red block should I bring to the desk, the one on layer 1 or the one on layer 3?
    goals: []

  - id: household_r_14_markdown
    steps: |
      Here is the plan as JSON:

      ```json
      [
        {"step": 1, "action": "go to", "place": "shelf"},
        {"step": 2, "action": "pick up", "object": "yellow block"},
        {"step": 3, "action": "go to", "place": "desk"},
        {"step": 4, "action": "place", "object": "yellow block", "place": "top of the desk"}
      ]
      ```
    goals: ["On(object_4, desk_top)"]

  - id: household_r_15_drifting
    steps: |
      1. go to the bar
      2. take the coke to the table, put it on position 14 of the table - no, position 16 of the table
      3. back to the bar, take the water, put it on position 15 of the table
      4. both drinks on the table now, go to the desk
    goals: ["On(coke, table_position_16)", "On(water, table_position_15)", "Near(desk)"]

  - id: household_r_16_reasoning_error
    errors: true
    steps: |
      Plan: The user wants lunch on position 13 and position 14 of the table: the bread and a sandwich.
      Analysis: The bread is on position 2 of the table; the sandwich should be in the kitchen.

      Answer:
      1. Go to the table.
      2. Pick up the bread.
      3. Place it on position 13 of the table.
      4. Pick up the sandwich.
      5. Place the sandwich on position 14 of the table.
      6. Go to the kitchen.
    goals: ["On(bread, table_position_13)", "Near(kitchen)"]

  - id: household_r_17_terse_error
    errors: true
    steps: |
      1. Go to the desk.
      2. Wipe the top of the desk.
      3. Go to the table.
      4. Pick up the potato chips.
      5. Go to the desk.
      6. Place them on top of the desk.
    goals: ["On(potato_chips, desk_top)"]

  - id: household_r_18_chatty
    steps: |
      Of course! Here is the plan to put the milk in the fridge:

      1. Go to the kitchen.
      2. Open the fridge.
      3. Go to the bar.
      4. Pick up the milk. [position 4 of the bar]
      5. Go to the fridge.
      6. Place it on position 1 of the fridge.

      That's everything, the milk will stay cold.
      Correction: step 6 should be "Place it on position 2 of the fridge.", because position 1 of the fridge already holds the juice.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_r_19_markdown
    steps: |
      # Robot plan

      - **Kitchen**
        - Go to the kitchen.
        - Pick up the tea.
      - **Living room**
        - Go to the living room.
        - Place it on position 10 of the table.
        - Pick up the candy.
        - Place it on position 11 of the table.
    goals: ["On(tea, table_position_10)", "On(candy, table_position_11)"]

  - id: household_r_20_drifting_error
    errors: true
    steps: |
      ok here:
      - grab [cookie] from [table_position_3] -> put on [desk_top]
      - grab [blue block] -> put on [desk_top]
      - grab [object_4] -> put on [position_34]
    goals: ["On(cookie, desk_top)", "On(object_4, position_34)"]

  - id: household_r_21_reasoning
    steps: |
      <think>
      Request: put the yellow block in the fridge.
      The fridge is closed, so it must be opened first. The yellow block is object 4 on position 3 of layer 2. Position 1 of the fridge holds the juice, so use position 2 of the fridge.
      Draft:
      1. Go to the shelf. 2. Pick up object 4. 3. Go to the fridge. 4. Place it on position 1 of the fridge.
      Wrong: the fridge is closed and position 1 is taken. Open the fridge before picking up the block.
      </think>
      Answer:
      1. Go to the kitchen.
      2. Open the fridge.
      3. Go to the shelf.
      4. Pick up the yellow block.
      5. Go to the fridge.
      6. Place it on position 2 of the fridge.
    goals: ["Open(fridge)", "On(object_4, fridge_position_2)"]

  - id: household_r_22_terse
    steps: |
      1. Go to the bar.
      2. Pick up the milk.
      3. Place it on front of position 4 of the bar.
      4. Pick up the tea.
      5. Place it on front of position 3 of the bar.
      6. Go to the living room.
    goals: ["On(milk, bar_front_4)", "On(tea, bar_front_3)", "Near(living_room)"]

  - id: household_r_23_chatty_error
    errors: true
    steps: |
      Alright, here's a plan!

      1. Go to the shelf.
      2. Pick up the green block. (layer 1)
      3. Place it on position 4 of layer 2.
      4. Pick up the blue block and place it on position 3 of layer 3. (to keep the colors together)
      5. Go to the kitchen.

      Let me know how it goes!
    goals: ["On(object_2, position_24)", "Near(kitchen)"]

  - id: household_r_24_markdown_error
    errors: true
    steps: |
      Here is the plan:

      ```
      1. Go to the table.
      2. Pick up the bread.
      3. Go to the kitchen.
      4. Place it on top of the counter.
      5. Turn on the toaster.
      6. Go to the living room.
      ```
    goals: ["On(bread, counter_top)", "Near(living_room)"]

  - id: household_r_25_drifting
    steps: |
      1. go to the kitchen
      2. pick up the tea
      hmm wait, the user wanted the cookie, not the tea. let me redo:
      1. go to the table
      2. pick up the cookie
      3. go to the kitchen
      4. put the cookie on bar front 2
      5. go to the living room
    goals: ["On(cookie, bar_front_2)", "Near(living_room)"]

  - id: household_r_26_drifting_error
    errors: true
    steps: |
      1) go to the table
      2) take the potato chips and move them from position 6 of the table to position 18 of the table
      3) throw the candy in the trash can
      4) pick up the chocolate, carry it to the desk and set it down on top of the desk
      5) go to the sofa
      6) go to the kitchen
    goals: ["On(potato_chips, table_position_18)", "On(chocolate, desk_top)", "Near(kitchen)"]

  - id: household_r_27_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants the tea on the table and the milk on the windowsill.
      Tea: position 3 of the bar. Milk: position 4 of the bar. Free table spots: positions 8 to 18.
      </think>
      Final answer:
      1. Go to the kitchen.
      2. Pick up the tea.
      3. Go to the living room.
      4. Place it on position 17 of the table.
      5. Put the milk on the windowsill.
      6. Go to the kitchen.
    goals: ["On(tea, table_position_17)", "Near(kitchen)"]

  - id: household_r_28_chatty
    steps: |
      No problem! To tidy the table I'll move the box of cookies and the nut to the counter:

      1. Go to the table.
      2. Pick up the box of cookies. (position 7 of the table)
      3. Go to the kitchen.
      4. Place it on top of the counter.
      5. Go to the table.
      6. Pick up the nut. (position 4 of the table)
      7. Go to the counter.
      8. Place it on top of the counter.
      9. Go to the living room.

      Done! The table should look much tidier now. 😊
    goals: ["On(cookie_box, counter_top)", "On(nut, counter_top)", "Near(living_room)"]
