scene: scenes/household_service.xml
lists:
  - id: household_m_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the desk.
      4. Place the coke on the top of the desk.
    goals: ["On(coke, desk_top)"]

  - id: household_m_02_terse
    steps: |
      1. Go to the table.
      2. Pick up the chocolate.
      3. Go to the kitchen.
      4. Place the chocolate on the top of the counter.
      5. Go to the living room.
    goals: ["On(chocolate, counter_top)", "Near(living_room)"]

  - id: household_m_03_terse_error
    errors: true
    steps: |
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
      4. Place the juice on front of position 2 of the bar.
      5. Pick up the apple.
      6. Place it on the top of the counter.
    goals: ["Open(fridge)", "On(juice, bar_front_2)"]

  - id: household_m_04_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 2.
      3. Place object 2 on position 14.
      4. Pick up object 4.
      5. Place object 4 on position 33.
    goals: ["On(object_2, position_14)", "On(object_4, position_33)"]

  - id: household_m_05_terse_error
    errors: true
    steps: |
      1. Go to the shelf.
      2. Pick up the red block.
      3. Place it on position 3 of layer 3.
      4. Pick up the green block.
      5. Place the green block on position 1 of layer 3.
    goals: ["On(object_2, position_31)"]

  - id: household_m_06_terse
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
    goals: ["Open(fridge)", "Holding(juice)"]

  - id: household_m_07_chatty
    steps: |
      Sure! Here's how the robot can set up a snack corner on the desk:

      1. Go to the table (in the living room).
      2. Pick up the potato chips.
      3. Go to the desk.
      4. Place the potato chips on the top of the desk.
      5. Go to the table.
      6. Pick up the candy [it's at position 5 of the table].
      7. Go to the desk.
      8. Place the candy on the top of the desk.

      Enjoy your snacks! 🍿
    goals: ["On(potato_chips, desk_top)", "On(candy, desk_top)"]

  - id: household_m_08_chatty_error
    errors: true
    steps: |
      Of course! Here's the plan:

      1. Go to the bar.
      2. Pick up the tea.
      3. Go to the counter.
      4. Place the tea on the top of the counter.
      5. Wipe the bar (it might be a bit sticky after the drinks).

      Let me know if you need anything else!
    goals: ["On(tea, counter_top)"]

  - id: household_m_09_chatty
    steps: |
      I'd be happy to help, but there are two blue blocks on the shelf.

      QUESTION: Which blue block do you mean — the one on position 1 of layer 2 or the one on position 5 of layer 3?
    goals: []

  - id: household_m_10_chatty
    steps: |
      Great idea! Here's the plan to chill the milk:

      1. Go to the fridge.
      2. Open the fridge (it's closed right now).
      3. Go to the bar.
      4. Pick up the milk.
      5. Go to the fridge.
      6. Place the milk on position 2 of the fridge.

      The fridge is left open so you can grab something too. Let me know if you'd like me to do anything else!
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_m_11_chatty_error
    errors: true
    steps: |
      Sure thing! 😊 Here's how to put the bread away:

      1. Go to the table.
      2. Pick up the bread.
      3. Go to the pantry (that's where bread usually goes).
      4. Place the bread on the top of the counter.

      All done — the bread will be in the kitchen!
    goals: ["On(bread, counter_top)"]

  - id: household_m_12_chatty
    steps: |
      Here you go!

      1. Go to the shelf.
      2. Pick up the yellow block.
      3. Go to the table.
      4. Place the yellow block on position 10 of the table.

      Actually, position 10 might be in the way of the other snacks — let's use position 12 of the table instead. So step 4 becomes: Place the yellow block on position 12 of the table.
    goals: ["On(object_4, table_position_12)"]

  - id: household_m_13_markdown
    steps: |
      ### Plan: water to the desk

      1. **Go to** the bar.
      2. **Pick up** the water.
      3. **Go to** the desk.
      4. **Place** the water on the **top of the desk**.

      > The robot ends up standing next to the desk.
    goals: ["On(water, desk_top)"]

  - id: household_m_14_markdown_error
    errors: true
    steps: |
      | # | Action  | Target                      |
      |---|---------|-----------------------------|
      | 1 | Go to   | bar                         |
      | 2 | Push    | box                         |
      | 3 | Pick up | milk                        |
      | 4 | Go to   | table                       |
      | 5 | Place   | milk on position 8 of the table |
    goals: ["On(milk, table_position_8)"]

  - id: household_m_15_markdown
    steps: |
      ```json
      ["Go to the table", "Pick up the box of cookies", "Go to the shelf", "Place the box of cookies on position 4 of layer 2"]
      ```
    goals: ["On(cookie_box, position_24)"]

  - id: household_m_16_markdown_error
    errors: true
    steps: |
      ## Tidy the shelf

      - **Part 1 – blue block**
        1. Go to the shelf.
        2. Pick up the blue block.
        3. Place it on position 5 of layer 1.
      - **Part 2 – nut**
        1. Go to the table.
        2. Pick up the nut.
        3. Go to the shelf.
        4. Place the nut on position 4 of layer 3.
    goals: ["On(nut, position_34)"]

  - id: household_m_17_markdown
    steps: |
      Here is the plan:

      ```
      1. Go to the table.
      2. Pick up the cookie.
      3. Go to the kitchen.
      4. Place the cookie on the top of the counter.
      5. Go to the fridge.
      6. Open the fridge.
      7. Go to the living room.
      ```
    goals: ["On(cookie, counter_top)", "Open(fridge)", "Near(living_room)"]

  - id: household_m_18_drifting
    steps: |
      1. go to bar
      2. pick coke -> go to table -> place on table_position_9
      3. back to bar; pick tea; go to table; place tea on table_position_10
    goals: ["On(coke, table_position_9)", "On(tea, table_position_10)"]

  - id: household_m_19_drifting
    steps: |
      1. go to table
      2. grab the bread and the nut
      3. carry them to the desk and set both down on top of the desk
    goals: ["On(bread, desk_top)", "On(nut, desk_top)"]

  - id: household_m_20_drifting
    steps: |
      1. Go to bar
      2. Pick up sprite
      ... wait, there is no sprite, sorry. Let me redo:
      1. Go to bar
      2. pick up coke
      3. go to desk, put coke on desk top
    goals: ["On(coke, desk_top)"]

  - id: household_m_21_drifting_error
    errors: true
    steps: |
      1. go to shelf, take the green block (object_2)
      2. go to table and drop it at position 13 of the table
      3. vacuum the living room after that
    goals: ["On(object_2, table_position_13)"]

  - id: household_m_22_drifting_error
    errors: true
    steps: |
      1. grab a drink from the bar -> put it on position 8 of the table
      2. then candy to desk top
    goals: ["On(candy, desk_top)"]

  - id: household_m_23_drifting_error
    errors: true
    steps: |
      1. go to teh table
      2. pick up the chocolate and bring it to the bar, put it on the spot in front of the milk
      3. pick up banana
      4. put it on the counter top
    goals: ["On(chocolate, bar_front_4)"]

  - id: household_m_24_reasoning
    steps: |
      <think>
      The tea is on position 3 of the bar. The fridge is closed, so it must be opened first. Position 1 of the fridge holds the juice, so position 2 is free. Open the fridge before picking up the tea so the hand is free.
      </think>
      1. Go to the fridge.
      2. Open the fridge.
      3. Go to the bar.
      4. Pick up the tea.
      5. Go to the fridge.
      6. Place the tea on position 2 of the fridge.
    goals: ["Open(fridge)", "On(tea, fridge_position_2)"]

  - id: household_m_25_reasoning
    steps: |
      Plan: The water is on the bar in the kitchen. The user wants it on the table in the living room and the robot to wait by the desk afterwards. Position 10 of the table is free.

      1. Go to the bar.
      2. Pick up the water.
      3. Go to the living room.
      4. Place the water on position 10 of the table.
      5. Go to the desk.
    goals: ["On(water, table_position_10)", "Near(desk)"]

  - id: household_m_26_reasoning_error
    errors: true
    steps: |
      Analysis: The juice is in the fridge, which is closed. The user wants a drink served at the table, so open the fridge, bring the juice to a free position of the table (position 8) and pour a glass.

      Final answer:
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the table.
      5. Place the juice on position 8 of the table.
      6. Pour some water into a glass.
    goals: ["Open(fridge)", "On(juice, table_position_8)"]

  - id: household_m_27_reasoning
    steps: |
      Reasoning: The user asked me to "put away the drinks", but there are five drinks (coke, water, tea, milk, juice) and the request does not say where they should go — the fridge, the shelf or the counter.

      Answer:
      QUESTION: Where should I put the drinks away: in the fridge, on the shelf or on the top of the counter?
    goals: []

  - id: household_m_28_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants the yellow block and object 7 on the top layer of the shelf. Object 4 is the yellow block on position 3 of layer 2. Layer 3 has position 1 and position 3 free.
      </think>
      1. Go to the shelf.
      2. Pick up object 4.
      3. Place object 4 on position 1 of layer 3.
      4. Pick up object 7.
      5. Place it on position 3 of layer 3.
    goals: ["On(object_4, position_31)"]
