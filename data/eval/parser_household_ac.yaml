scene: scenes/household_service.xml
lists:
  - id: household_ac_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the table.
      4. Place the coke on position 8 of the table.
    goals: ["On(coke, table_position_8)"]

  - id: household_ac_02_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 3.
      3. Place object 3 on position 22.
      4. Pick up object 6.
      5. Place object 6 on position 24.
      6. Go to the kitchen.
    goals: ["On(object_3, position_22)", "On(object_6, position_24)", "Near(kitchen)"]

  - id: household_ac_03_terse_error
    errors: true
    steps: |
      1. Go to the bar.
      2. Pick up the tea.
      3. Place the tea on front of position 3 of the bar.
      4. Pick up the lemonade.
    goals: ["On(tea, bar_front_3)"]

  - id: household_ac_04_terse
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Go to the bar.
      4. Pick up the milk.
      5. Go to the fridge.
      6. Place the milk on position 2 of the fridge.
      7. Go to the table.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)", "Near(table)"]

  - id: household_ac_05_terse
    steps: |
      1. Go to the table.
      2. Pick up the candy.
      3. Place the candy on position 9 of the table.
      4. Pick up the potato chips.
      5. Go to the desk.
    goals: ["On(candy, table_position_9)", "Holding(potato_chips)", "Near(desk)"]

  - id: household_ac_06_terse_error
    errors: true
    steps: |
      1. Go to the bar.
      2. Push the brown box to the side.
      3. Pick up the milk.
      4. Go to the counter.
      5. Place the milk on top of the counter.
    goals: ["On(milk, counter_top)"]

  - id: household_ac_07_chatty
    steps: |
      Sure thing! Here's how the robot can bring a snack over to the desk:

      1. Go to the table. (The snacks are all on the table in the living room.)
      2. Pick up the cookie. (It's on position 3 of the table.)
      3. Go to the desk.
      4. Place the cookie on the top of the desk.

      Enjoy your cookie!
    goals: ["On(cookie, desk_top)"]

  - id: household_ac_08_chatty_error
    errors: true
    steps: |
      Happy to help tidy up the shelf! Here are the steps:

      1. Go to the shelf.
      2. Pick up the green block. (on position 2 of layer 1)
      3. Place the green block on position 3 of layer 1. (right next to where it was)
      4. Pick up the blue block. (so you can take it with you)

      That's it, the shelf looks much better now!
    goals: ["On(object_2, position_13)"]

  - id: household_ac_09_chatty
    steps: |
      Okay! Let me put the water in the fridge so it gets cold:

      1. Go to the fridge.
      2. Open the fridge. [The fridge is closed at the start.]
      3. Go to the bar.
      4. Pick up the water.
      5. Go to the fridge.
      6. Place the water on position 1 of the fridge.

      Correction: step 6 should be "Place the water on position 2 of the fridge", because position 1 of the fridge already holds the juice.

      That's all, the water will be nice and cold soon!
    goals: ["Open(fridge)", "On(water, fridge_position_2)"]

  - id: household_ac_10_chatty
    steps: |
      Here you go, a little breakfast prep:

      1. Go to the table. (in the living room)
      2. Pick up the bread. (position 2 of the table)
      3. Go to the kitchen.
      4. Go to the counter.
      5. Place the bread on top of the counter. (so it's ready for breakfast)
      6. Go to the living room. (to wait for the next request)

      Let me know if you need anything else!
    goals: ["On(bread, counter_top)", "Near(living_room)"]

  - id: household_ac_11_chatty_error
    errors: true
    steps: |
      No problem! To rearrange the top of the shelf:

      1. Go to the shelf.
      2. Pick up the red block on layer 3. [object 5, position 2 of layer 3]
      3. Place the red block on position 6 of layer 3. [the last spot]
      4. Pick up the yellow block. [position 3 of layer 2]
      5. Place the yellow block on position 4 of layer 2.

      Everything should be sorted now. Cheers!
    goals: ["On(object_4, position_24)"]

  - id: household_ac_12_chatty
    steps: |
      Thanks for the request! I looked at the map, and there are several drinks on the bar (coke, water, tea and milk) plus juice in the fridge, so I'm not sure which one you'd like.

      QUESTION: Which drink should I bring you?
    goals: []

  - id: household_ac_13_markdown
    steps: |
      ## Plan: serve a drink at the table

      1. **Go to** the **bar**
      2. **Pick up** the **tea**
         - it stands on position 3 of the bar
      3. **Go to** the **table**
      4. **Place** the tea on **position 10 of the table**
    goals: ["On(tea, table_position_10)"]

  - id: household_ac_14_markdown_error
    errors: true
    steps: |
      | # | Step |
      |---|------|
      | 1 | Go to the table. |
      | 2 | Pick up the nut. |
      | 3 | Place the nut on position 11 of the table. |
      | 4 | Wipe position 4 of the table. |
      | 5 | Pick up the chocolate. |
      | 6 | Place the chocolate on position 4 of the table. |
    goals: ["On(nut, table_position_11)", "On(chocolate, table_position_4)"]

  - id: household_ac_15_markdown
    steps: |
      **Steps:**

      ```json
      [
        "Go to the fridge.",
        "Open the fridge.",
        "Pick up the juice.",
        "Go to the table.",
        "Place the juice on position 12 of the table."
      ]
      ```
    goals: ["Open(fridge)", "On(juice, table_position_12)"]

  - id: household_ac_16_markdown
    steps: |
      ### Steps

      ```
      1. Go to the shelf.
      2. Pick up object 4.
      3. Go to the desk.
      4. Place object 4 on desk top.
      5. Go to the shelf.
      6. Pick up object 1.
      7. Go to the desk.
      8. Place object 1 on desk top.
      9. Go to the kitchen.
      ```
    goals: ["On(object_4, desk_top)", "On(object_1, desk_top)", "Near(kitchen)"]

  - id: household_ac_17_markdown_error
    errors: true
    steps: |
      # Tidy-up

      - **Snacks**
        1. Go to the table.
        2. Pick up the box of cookies.
        3. Place the box of cookies on position 13 of the table.
      - **Fruit**
        4. Pick up the apple.
    goals: ["On(cookie_box, table_position_13)"]

  - id: household_ac_18_drifting
    steps: |
      1. go to bar, pick up coke, go to table
      2. put coke on table_position_14
      3. then go to bar again and grab milk and place it on table_position_15
    goals: ["On(coke, table_position_14)", "On(milk, table_position_15)"]

  - id: household_ac_19_drifting_error
    errors: true
    steps: |
      1. head over to the shelf
      2. grab the red block (the one on layer 1) and drop it on position 13
      3. take the green block and put it on the empty spot on layer 3
      4. go back to the living room
    goals: ["On(object_1, position_13)", "Near(living_room)"]

  - id: household_ac_20_drifting
    steps: |
      1. Go to teh table
      2. Move the chocolate [chocolate] from position 1 of the table to position 16 of the table
      3. take the cookie (cookie) and set it down on position 17 of teh table
      4. Grab the potatoe chips [potato_chips] and hold it
    goals: ["On(chocolate, table_position_16)", "On(cookie, table_position_17)", "Holding(potato_chips)"]

  - id: household_ac_21_drifting_error
    errors: true
    steps: |
      1. go to fridge and open it
      2. fetch the juice, then carry it to the counter and set it on top of the counter
      3. bring the beer to the table, position 8
    goals: ["Open(fridge)", "On(juice, counter_top)"]

  - id: household_ac_22_drifting
    steps: |
      1. Go to the bar.
      2. Pick up the water.
      hmm wait, the user wanted it at the front of the bar, let me restart.

      1. go to the bar
      2. pick the water and put it on bar front 2, no sorry, on the front of position 1 of the bar
      3. take the tea and drop it right in front of where it is now
    goals: ["On(water, bar_front_1)", "On(tea, bar_front_3)"]

  - id: household_ac_23_drifting_error
    errors: true
    steps: |
      ok here's the plan lol
      1) go to the shelf
      2) grab the red block on layer 1 and then the red one on layer 3, and put them both on the top of the desk
      3) vacuum the living room
    goals: ["On(object_1, desk_top)", "On(object_5, desk_top)"]

  - id: household_ac_24_reasoning
    steps: |
      <think>
      The user wants milk and the box of cookies at the desk. The milk is on position 4 of the bar in the kitchen, the box of cookies on position 7 of the table. The robot carries one object at a time, so two trips. The desk has a top surface, "top of the desk".
      </think>
      Final answer:
      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the desk.
      4. Place the milk on top of the desk.
      5. Go to the table.
      6. Pick up the box of cookies.
      7. Go to the desk.
      8. Place the box of cookies on top of the desk.
    goals: ["On(milk, desk_top)", "On(cookie_box, desk_top)"]

  - id: household_ac_25_reasoning_error
    errors: true
    steps: |
      Analysis: The user wants snacks moved to the desk. The snacks are the chocolate, the cookie, the nut, the candy, the potato chips and the box of cookies, all on the table. The candy first, then one more snack that the robot keeps in its gripper for the user.

      Answer:
      1. Go to the table.
      2. Pick up the candy.
      3. Go to the desk.
      4. Place the candy on top of the desk.
      5. Go to the table.
      6. Pick up the snack.
    goals: ["On(candy, desk_top)"]

  - id: household_ac_26_reasoning
    steps: |
      Plan: The user asked me to "put the block back on the shelf". There are six blocks and all of them already stand on the shelf, on layers 1, 2 and 3, so I can't tell which block is meant or where it should go back to.

      QUESTION: Which block do you want me to move?
    goals: []

  - id: household_ac_27_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants the tea on the coffee table in the living room. The tea is on position 3 of the bar. After that the robot should return to the kitchen.
      </think>
      Answer:
      1. Go to the bar.
      2. Pick up the tea.
      3. Go to the living room.
      4. Place the tea on the coffee table.
      5. Go to the kitchen.
    goals: ["Near(kitchen)"]

  - id: household_ac_28_reasoning
    steps: |
      Reasoning: The user is thirsty and sits in the living room. The water is on position 2 of the bar in the kitchen. The robot should fetch it and bring it to the user, keeping it in the gripper so the user can take it.

      Final answer:
      1. Go to the bar.
      2. Pick up the water.
      3. Go to the living room.
    goals: ["Holding(water)", "Near(living_room)"]
