scene: scenes/household_service.xml
lists:
  - id: household_q_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the table.
      4. Place the coke on position 8 of the table.
    goals: ["On(coke, table_position_8)"]

  - id: household_q_02_terse_error
    errors: true
    steps: |
      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the counter.
      4. Place the milk on the top of the counter.
      5. Pick up the apple.
    goals: ["On(milk, counter_top)"]

  - id: household_q_03_terse
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the table.
      5. Place the juice on position 9 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_9)"]

  - id: household_q_04_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 4.
      3. Place object 4 on position 24.
      4. Pick up object 2.
      5. Place object 2 on position 31.
      6. Go to the kitchen.
    goals: ["On(object_4, position_24)", "On(object_2, position_31)", "Near(kitchen)"]

  - id: household_q_05_terse_error
    errors: true
    steps: |
      1. Go to the shelf.
      2. Pick up the green block.
      3. Place it on position 4 of layer 3.
      4. Pick up the red block.
    goals: ["On(object_2, position_34)"]

  - id: household_q_06_terse
    steps: |
      1. Go to the table.
      2. Pick up the potato chips.
      3. Go to the counter.
      4. Place the potato chips on the top of the counter.
      5. Go to the bar.
      6. Pick up the tea.
    goals: ["On(potato_chips, counter_top)", "Holding(tea)"]  # no Near: see README_set_q.md

  - id: household_q_07_chatty
    steps: |
      Sure! Here's a plan to bring a snack and a drink to the desk:

      1. Go to the table. (the snacks are there)
      2. Pick up the chocolate.
      3. Go to the desk.
      4. Place the chocolate on the top of the desk.
      5. Go to the bar. (the drinks are on the bar in the kitchen)
      6. Pick up the water.
      7. Go to the desk.
      8. Place the water on the top of the desk.

      Enjoy your break!
    goals: ["On(chocolate, desk_top)", "On(water, desk_top)"]

  - id: household_q_08_chatty_error
    errors: true
    steps: |
      Okay! Here is what the robot will do:

      1. Go to the desk.
      2. Wipe the top of the desk. [it may be dusty]
      3. Go to the table.
      4. Pick up the box of cookies.
      5. Go to the desk.
      6. Place the box of cookies on the top of the desk.
      7. Go to the living room. [to wait for you there]

      That's it, your cookies will be waiting!
    goals: ["On(cookie_box, desk_top)", "Near(living_room)"]

  - id: household_q_09_chatty
    steps: |
      I'd love to help, but there are two red blocks on the shelf (one on layer 1 and one on layer 3), so I'm not sure which one you mean.

      QUESTION: Should I bring the red block from layer 1 or the one from layer 3?
    goals: []

  - id: household_q_10_chatty
    steps: |
      Sure thing! Here are the steps:

      1. Go to the fridge.
      2. Open the fridge. (it's closed right now)
      3. Go to the bar.
      4. Pick up the milk.
      5. Go to the fridge.
      6. Place the milk on position 1 of the fridge. [next to the juice]

      That keeps the milk cold. Let me know if anything else is needed!

      Correction: step 6 should be "Place the milk on position 2 of the fridge", since the juice is on position 1.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_q_11_chatty_error
    errors: true
    steps: |
      Happy to help. The plan:

      1. Go to the shelf.
      2. Pick up the yellow block. (on layer 2)
      3. Place it on position 5 of layer 1.
      4. Go to the bedroom. (to look for the other toys)
      5. Go to the table.
      6. Pick up the nut.
      7. Go to the kitchen.
      8. Place the nut on the top of the counter.

      All done after that!
    goals: ["On(object_4, position_15)", "On(nut, counter_top)"]

  - id: household_q_12_chatty
    steps: |
      No problem! Here's the plan:

      1. Go to the fridge.
      2. Open the fridge.
      3. Go to the bar.
      4. Pick up the tea. (the green bottle)
      5. Go to the fridge.
      6. Place the tea in the fridge.
      7. Go to the living room.

      Your tea will be chilled in no time.
    goals: ["Open(fridge)", "On(tea, fridge)", "Near(living_room)"]

  - id: household_q_13_markdown
    steps: |
      ## Plan: snacks to the bar

      1. **Go to** the table.
      2. **Pick up** the cookie.
      3. **Go to** the bar.
      4. **Place** the cookie on **front of position 1 of the bar**.
      5. **Go to** the table.
      6. **Pick up** the candy.
      7. **Go to** the bar.
      8. **Place** the candy on **front of position 2 of the bar**.
    goals: ["On(cookie, bar_front_1)", "On(candy, bar_front_2)"]

  - id: household_q_14_markdown_error
    errors: true
    steps: |
      | Step | Action |
      | ---- | ------ |
      | 1 | Go to the bar |
      | 2 | Push the brown box aside |
      | 3 | Pick up the coke |
      | 4 | Go to the table |
      | 5 | Place the coke on position 11 of the table |
    goals: ["On(coke, table_position_11)"]

  - id: household_q_15_markdown
    steps: |
      ```json
      ["1. Go to the shelf", "2. Pick up object 5", "3. Place object 5 on position 33", "4. Pick up object 6", "5. Place object 6 on position 34", "6. Go to the kitchen"]
      ```
    goals: ["On(object_5, position_33)", "On(object_6, position_34)", "Near(kitchen)"]

  - id: household_q_16_markdown_error
    errors: true
    steps: |
      ### Kitchen tasks

      - **Fridge**
        - 1. Go to the fridge.
        - 2. Open the fridge.
      - **Bread**
        - 3. Open the cupboard.
        - 4. Go to the table.
        - 5. Pick up the bread.
        - 6. Go to the fridge.
        - 7. Place the bread on position 2 of the fridge.
    goals: ["Open(fridge)", "On(bread, fridge_position_2)"]

  - id: household_q_17_markdown
    steps: |
      ```
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the desk.
      5. Place the juice on the top of the desk.
      6. Go to the shelf.
      7. Pick up the green block.
      8. Place it on position 3 of layer 3.
      ```
    goals: ["Open(fridge)", "On(juice, desk_top)", "On(object_2, position_33)"]

  - id: household_q_18_drifting_error
    errors: true
    steps: |
      1. go to bar, grab coke
      2. bring it to the table and set it down on table_position_12
      3. turn on the lights in the living room
      4. go back to the bar
    goals: ["On(coke, table_position_12)", "Near(bar)"]

  - id: household_q_19_drifting
    steps: |
      1. go to the tabel
      2. take the potato chips
      3. go to the desk and put them on the top of the desk
      4. move the nut from the table to position 13 of the table
    goals: ["On(potato_chips, desk_top)", "On(nut, table_position_13)"]

  - id: household_q_20_drifting_error
    errors: true
    steps: |
      Steps:
      1. Go to the bar
      2. Pick up the coke
      Sorry, I'll start over.
      1. go to the bar
      2. pick up the milk
      3. go to the counter, put the milk on top of the counter
      4. grab the beer
    goals: ["On(milk, counter_top)"]

  - id: household_q_21_drifting
    steps: |
      1. go to shelf
      2. pick up the blue block [object_3]
      3. put it on position 22 - wait no, position 24
      4. then the red one on layer 1 [object_1], put it where object_3 was
    goals: ["On(object_3, position_24)", "On(object_1, position_21)"]

  - id: household_q_22_drifting_error
    errors: true
    steps: |
      ok here's what to do
      1. go to the shelf and pick up object 2
      2. bring it over to the table, position 14
      3. pick up the blue block
    goals: ["On(object_2, table_position_14)"]

  - id: household_q_23_drifting
    steps: |
      1) go to fridge + open it
      2) take out the juice
      3) carry it to the table, set it down on position 15 of the table
      4) go back to the kitchen
    goals: ["Open(fridge)", "On(juice, table_position_15)", "Near(kitchen)"]

  - id: household_q_24_reasoning
    steps: |
      <think>
      The user wants something cold to drink at the desk. The drinks on the bar (coke, water, tea, milk) are at room temperature; the juice is in the fridge, which is closed. So: open the fridge, take the juice, bring it to the desk.
      </think>
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the desk.
      5. Place the juice on the top of the desk.
    goals: ["Open(fridge)", "On(juice, desk_top)"]

  - id: household_q_25_reasoning_error
    errors: true
    steps: |
      Plan: The user wants the living room tidied: the remote control goes back and the candy goes to the kitchen counter, then the robot returns to the living room.

      Answer:
      1. Go to the table.
      2. Pick up the remote control.
      3. Pick up the candy.
      4. Go to the counter.
      5. Place the candy on the top of the counter.
      6. Go to the living room.
    goals: ["On(candy, counter_top)", "Near(living_room)"]

  - id: household_q_26_reasoning
    steps: |
      Reasoning: "Put the drink in the fridge." There are four drinks on the bar (coke, water, tea, milk) and nothing in the request tells me which one is meant.

      Final answer:
      QUESTION: Which drink should I put in the fridge: the coke, the water, the tea or the milk?
    goals: []

  - id: household_q_27_reasoning_error
    errors: true
    steps: |
      <think>
      Draft:
      1. Go to the bar.
      2. Pick up the tea.
      The user asked for milk, not tea. The milk is on position 4 of the bar. Position 16 of the table is free. The user also wants a snack from the table next to it.
      </think>
      Final answer:
      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the table.
      4. Place the milk on position 16 of the table.
      5. Pick up the brown one.
    goals: ["On(milk, table_position_16)"]

  - id: household_q_28_reasoning
    steps: |
      Analysis: Two blocks go from the shelf to the table: the green block (position 2 of layer 1) and the yellow block (position 3 of layer 2). Positions 17 and 18 of the table are free. Afterwards the robot should wait in the kitchen.

      Answer:
      1. Go to the shelf.
      2. Pick up the green block.
      3. Go to the table.
      4. Place it on position 17 of the table.
      5. Go to the shelf.
      6. Pick up the yellow block.
      7. Go to the table.
      8. Place it on position 18 of the table.
      9. Go to the kitchen.
    goals: ["On(object_2, table_position_17)", "On(object_4, table_position_18)", "Near(kitchen)"]
