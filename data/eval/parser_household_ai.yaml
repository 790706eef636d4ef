scene: scenes/household_service.xml
lists:
  - id: household_ai_01_terse
    steps: |
      1. Go to the kitchen.
      2. Pick up the coke.
      3. Go to the living room.
      4. Place the coke on position 8 of the table.
    goals: ["On(coke, table_position_8)"]
  - id: household_ai_02_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 4.
      3. Place object 4 on position 24.
      4. Pick up object 2.
      5. Place object 2 on position 14.
      6. Go to the kitchen.
    goals: ["On(object_4, position_24)", "On(object_2, position_14)", "Near(kitchen)"]
  - id: household_ai_03_terse
    steps: |
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the living room.
      5. Place the juice on the top of the desk.
    goals: ["Open(fridge)", "On(juice, desk_top)"]
  - id: household_ai_04_terse_error
    errors: true
    steps: |
      1. Go to the table.
      2. Pick up the banana.
      3. Place the banana on the top of the counter.
      4. Pick up the candy.
      5. Go to the kitchen.
      6. Place the candy on the top of the counter.
    goals: ["On(candy, counter_top)"]
  - id: household_ai_05_terse_error
    errors: true
    steps: |
      1. Go to the shelf.
      2. Pick up the green block.
      3. Place the green block on position 4 of layer 1.
      4. Pick up the blue block.
    goals: ["On(object_2, position_14)"]
  - id: household_ai_06_terse
    steps: |
      1. Go to the bar.
      2. Pick up the milk.
      3. Place the milk on front of position 2 of the bar.
      4. Pick up the tea.
      5. Go to the counter.
      6. Place the tea on the top of the counter.
      7. Go to the living room.
    goals: ["On(milk, bar_front_2)", "On(tea, counter_top)", "Near(living_room)"]
  - id: household_ai_07_chatty
    steps: |
      Sure, here is what I'll do:

      1. Go to the table. (The snacks are there.)
      2. Pick up the chocolate.
      3. Place the chocolate on position 9 of the table. (It is free.)
      4. Pick up the potato chips.
      5. Go to the desk.
      6. Place the potato chips on the top of the desk. (Within reach of the chair.)

      Hope this helps!
    goals: ["On(chocolate, table_position_9)", "On(potato_chips, desk_top)"]
  - id: household_ai_08_chatty
    steps: |
      Here are the steps:

      1. Go to the kitchen.
      2. Pick up the water.
      3. Go to the table.
      4. Place the water on position 10 of the table.

      Correction: step 4 should be "Place the water on position 12 of the table."
    goals: ["On(water, table_position_12)"]
  - id: household_ai_09_chatty_error
    errors: true
    steps: |
      Absolutely! Here's the plan:

      1. Go to the kitchen.
      2. Open the fridge.
      3. Pour the milk into a glass. (so it is ready to drink)
      4. Pick up the juice. (It is on position 1 of the fridge.)
      5. Place the juice on front of position 5 of the bar.

      Enjoy your drink!
    goals: ["Open(fridge)", "On(juice, bar_front_5)"]
  - id: household_ai_10_chatty_error
    errors: true
    steps: |
      No problem, here you go:

      1. Go to the living room.
      2. Pick up the cookie. (It is on position 3 of the table.)
      3. Place the cookie on the sofa. (It's comfortable there.)
      4. Pick up the bread.
      5. Place the bread on position 11 of the table.

      Let me know if you want anything else moved!
    goals: ["On(bread, table_position_11)"]
  - id: household_ai_11_chatty
    steps: |
      Happy to help! There are two red blocks on the shelf, one on position 1 of layer 1 and one on position 2 of layer 3, so I'm not sure which one you want.

      QUESTION: Which red block should I bring you, the one on layer 1 or the one on layer 3?
    goals: []
  - id: household_ai_12_markdown
    steps: |
      ### Task: bring the drinks

      1. **Go to** the bar.
      2. **Pick up** the coke.
      3. **Place** the coke on **front of position 1 of the bar**.
      4. **Pick up** the tea.
      5. **Go to** the living room.
      6. **Place** the tea on **position 13 of the table**.
    goals: ["On(coke, bar_front_1)", "On(tea, table_position_13)"]
  - id: household_ai_13_markdown
    steps: |
      | Step | Action |
      |------|--------|
      | 1 | Go to the shelf |
      | 2 | Pick up object 6 |
      | 3 | Place object 6 on position 33 |
      | 4 | Pick up object 1 |
      | 5 | Place object 1 on position 25 |
      | 6 | Go to the kitchen |
    goals: ["On(object_6, position_33)", "On(object_1, position_25)", "Near(kitchen)"]
  - id: household_ai_14_markdown
    steps: |
      ```json
      ["1. Go to the kitchen.", "2. Open the fridge.", "3. Pick up the milk.", "4. Place the milk on position 2 of the fridge.", "5. Go to the living room."]
      ```
    goals: ["Open(fridge)", "On(milk, fridge_position_2)", "Near(living_room)"]
  - id: household_ai_15_markdown
    steps: |
      ## Plan

      - **Step 1**: Go to the table.
        - the nut is on position 4 of the table
      - **Step 2**: Pick up the nut.
      - **Step 3**: Place the nut on position 15 of the table.
      - **Step 4**: Pick up the box of cookies.
        - keep holding it
    goals: ["On(nut, table_position_15)", "Holding(cookie_box)"]
  - id: household_ai_16_markdown_error
    errors: true
    steps: |
      ```
      1. Go to the table.
      2. Pick up the brown snack.
      3. Pick up the candy.
      4. Go to the kitchen.
      5. Place the candy on the top of the counter.
      ```
    goals: ["On(candy, counter_top)"]
  - id: household_ai_17_markdown_error
    errors: true
    steps: |
      **Steps**

      - **1.** Go to the kitchen.
      - **2.** Turn on the kettle.
      - **3.** Pick up the box.
        - the brown one on position 5 of the bar
      - **4.** Go to the living room.
      - **5.** Place the box on position 16 of the table.
    goals: ["On(box, table_position_16)"]
  - id: household_ai_18_drifting
    steps: |
      1. go to table
      2. pick cookie_box
      3. place cookie_box on table_position_17
      4. go to kitchen
    goals: ["On(cookie_box, table_position_17)", "Near(kitchen)"]
  - id: household_ai_19_drifting
    steps: |
      1. Head over to the bar and grab the water.
      2. Bring it to the living room and set it down on the top of the desk.
      3. Then fetch the green block from the shelf and drop it on position 18 of the table.
    goals: ["On(water, desk_top)", "On(object_2, table_position_18)"]
  - id: household_ai_20_drifting
    steps: |
      1. go to kitchen
      2. pick up the tea
      3. put it on position 3 of the bar.. wait, that's where it already is

      Let me start over:
      1. Go to the kitchen.
      2. Take the tea.
      3. Carry it to the living room
      4. put it on position 8 of the table (i mean position 14 of the table)
    goals: ["On(tea, table_position_14)"]
  - id: household_ai_21_drifting_error
    errors: true
    steps: |
      1. go to the shelf
      2. grab the yellow block and move it from position 3 of layer 2 to position 34 (the free one on the top layer)
      3. take the blue one and put it on layer 1 position 5
      4. go back to the kitchen
    goals: ["On(object_4, position_34)", "Near(kitchen)"]
  - id: household_ai_22_drifting_error
    errors: true
    steps: |
      1. go to the kichen
      2. pick up the beer
      3. pick up the milk. set it down on front of position 4 of the bar
      4. grab the coke, go to the living room, place it on position 10 of the table
    goals: ["On(milk, bar_front_4)", "On(coke, table_position_10)"]
  - id: household_ai_23_drifting_error
    errors: true
    steps: |
      1. Go to the table
      2. Wipe the table
      3. pick up [bread]
      4. place [bread] on [desk_top]
      5. close the fridge door
      6. go to [kitchen]
    goals: ["On(bread, desk_top)", "Near(kitchen)"]
  - id: household_ai_24_reasoning
    steps: |
      <think>
      The user wants a snack and a drink on the desk. The chocolate is on position 1 of the table;
      the coke is on the bar in the kitchen. The robot holds one object at a time, so two trips.
      </think>
      1. Go to the table.
      2. Pick up the chocolate.
      3. Go to the desk.
      4. Place the chocolate on the top of the desk.
      5. Go to the bar.
      6. Pick up the coke.
      7. Go to the desk.
      8. Place the coke on the top of the desk.
    goals: ["On(chocolate, desk_top)", "On(coke, desk_top)"]
  - id: household_ai_25_reasoning
    steps: |
      Plan: The juice is in the fridge, which is closed. Open it, take the juice out and leave it on
      the counter, then come back to the user in the living room.
      Reasoning: The counter is next to the fridge, so it is the shortest trip.

      Final answer:
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
      4. Place the juice on the top of the counter.
      5. Go to the living room.
    goals: ["Open(fridge)", "On(juice, counter_top)", "Near(living_room)"]
  - id: household_ai_26_reasoning_error
    errors: true
    steps: |
      Analysis: Object 5 should go to the end of layer 3 and object 3 to layer 2.

      Answer:
      1. Go to the shelf.
      2. Pick up object 5.
      3. Place object 5 on position 6 of layer 3.
      4. Pick up object 3.
      5. Place object 3 on position 22.
      6. Go to the kitchen.
    goals: ["On(object_3, position_22)", "Near(kitchen)"]
  - id: household_ai_27_reasoning_error
    errors: true
    steps: |
      <think>
      First the lemonade for the guest, then the milk goes to the shelf.
      </think>
      Answer:
      1. Go to the kitchen.
      2. Pick up the lemonade.
      3. Place the lemonade on front of position 3 of the bar.
      4. Pick up the milk.
      5. Go to the living room.
      6. Place the milk on position 4 of layer 2.
    goals: ["On(milk, position_24)"]
  - id: household_ai_28_reasoning
    steps: |
      <think>
      "Bring me something sweet." The chocolate, the candy and the cookie on the table all fit, and
      so does the box of cookies. I should not guess.
      </think>
      QUESTION: Would you like the chocolate, the candy or a cookie?
    goals: []
