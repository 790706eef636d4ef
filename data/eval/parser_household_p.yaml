scene: scenes/household_service.xml
lists:
  - id: household_p_01_terse
    steps: |
      1. Go to the kitchen.
      2. Pick up the milk.
      3. Go to the living room.
      4. Place the milk on top of the desk.
    goals: ["On(milk, desk_top)"]

  - id: household_p_02_terse
    steps: |
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
      4. Place the juice on top of the counter.
      5. Go to the living room.
    goals: ["Open(fridge)", "On(juice, counter_top)", "Near(living_room)"]

  - id: household_p_03_terse_error
    errors: true
    steps: |
      1. Go to the kitchen.
      2. Pick up the tea.
      3. Go to the bedroom.
      4. Place the tea on top of the desk.
    goals: ["On(tea, desk_top)"]

  - id: household_p_04_terse
    steps: |
      1. Pick up object 2.
      2. Place object 2 on position 13.
      3. Pick up object 4.
      4. Place object 4 on position 14.
    goals: ["On(object_2, position_13)", "On(object_4, position_14)"]

  - id: household_p_05_terse_error
    errors: true
    steps: |
      1. Pick up the yellow block.
      2. Place the yellow block on position 22.
      3. Pick up the red block.
      4. Place the red block on position 24.
    goals: ["On(object_4, position_22)"]

  - id: household_p_06_terse
    steps: |
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the milk.
      4. Place the milk on position 2 of the fridge.
      5. Pick up the tea.
      6. Go to the living room.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)", "Holding(tea)", "Near(living_room)"]

  - id: household_p_07_chatty
    steps: |
      Sure! Here's how the robot can bring you a snack and a drink:

      1. Pick up the cookie. (It's on position 3 of the table.)
      2. Place the cookie on top of the desk. (So it's within reach of your chair.)
      3. Go to the kitchen.
      4. Pick up the tea. (The green bottle on the bar.)
      5. Go to the living room.
      6. Place the tea on top of the desk.

      Enjoy your break!
    goals: ["On(cookie, desk_top)", "On(tea, desk_top)"]

  - id: household_p_08_chatty
    steps: |
      Happy to help! Here is the plan:

      1. Pick up the candy.
      2. Go to the kitchen.
      3. Place the candy on top of the counter.
      4. Go to the living room.
      5. Pick up the nut.
      6. Go to the kitchen.
      7. Place the nut on top of the counter.

      Correction: step 7 should be "Place the nut on front of position 4 of the bar."
      That's all, both snacks will end up in the kitchen.
    goals: ["On(candy, counter_top)", "On(nut, bar_front_4)"]

  - id: household_p_09_chatty_error
    errors: true
    steps: |
      Of course! Here's what to do:

      1. Go to the kitchen.
      2. Open the fridge. (The juice is inside.)
      3. Pick up the juice.
      4. Shake the juice well. (It tends to settle in the fridge.)
      5. Go to the living room.
      6. Place the juice on position 9 of the table.

      I hope that helps!
    goals: ["Open(fridge)", "On(juice, table_position_9)"]

  - id: household_p_10_chatty
    steps: |
      Thanks for the request! I can see two red blocks on the shelf, one on position 1 of layer 1 and one on position 2 of layer 3, so I'd rather check before moving anything.

      QUESTION: Which red block should I bring to the table, the one on layer 1 or the one on layer 3?
    goals: []

  - id: household_p_11_chatty_error
    errors: true
    steps: |
      Sure, here is the plan for your movie night:

      1. Pick up the potato chips. (They're on position 6 of the table.)
      2. Place the potato chips on top of the desk.
      3. Go to the kitchen.
      4. Pick up the coke. (From position 1 of the bar.)
      5. Go to the living room.
      6. Place the coke on top of the desk.
      7. Pick up the popcorn.

      Enjoy the movie!
    goals: ["On(potato_chips, desk_top)", "On(coke, desk_top)"]

  - id: household_p_12_chatty
    steps: |
      No problem! Here's how to line up the blue blocks on layer 2:

      1. Pick up the blue block on position 5 of layer 3. (That's object 6.)
      2. Place the blue block on position 2 of layer 2. (Next to the other blue block, object 3.)
      3. Go to the table.

      That's it!
      Correction: step 3 should be "Go to the kitchen." so the robot is ready for the next order.
    goals: ["On(object_6, position_22)", "Near(kitchen)"]

  - id: household_p_13_markdown
    steps: |
      ### Plan: bread to the kitchen, chocolate to the back of the table

      **Steps**

      1. **Pick up** the bread
         - it is on *position 2 of the table*
      2. **Go to** the kitchen
      3. **Place** the bread on **top of the counter**
      4. **Go to** the living room
      5. **Pick up** the chocolate
      6. **Place** the chocolate on **position 10 of the table**
    goals: ["On(bread, counter_top)", "On(chocolate, table_position_10)"]

  - id: household_p_14_markdown
    steps: |
      | # | Step |
      |---|------|
      | 1 | Go to the kitchen |
      | 2 | Pick up the milk |
      | 3 | Place the milk on front of position 4 of the bar |
      | 4 | Pick up the water |
      | 5 | Place the water on front of position 2 of the bar |
      | 6 | Go to the living room |
    goals: ["On(milk, bar_front_4)", "On(water, bar_front_2)", "Near(living_room)"]

  - id: household_p_15_markdown_error
    errors: true
    steps: |
      **Steps (JSON):**

      ```json
      [
        "Go to the kitchen.",
        "Pick up the tea.",
        "Go to the living room.",
        "Place the tea on position 11 of the table.",
        "Go to position 3."
      ]
      ```
    goals: ["On(tea, table_position_11)"]

  - id: household_p_16_markdown_error
    errors: true
    steps: |
      #### Robot steps

      ```
      1. Go to the kitchen.
      2. Pick up the coke.
      3. Place the coke on top of the counter.
      4. Push the box to the back of the bar.
      5. Go to the living room.
      ```
    goals: ["On(coke, counter_top)", "Near(living_room)"]

  - id: household_p_17_markdown
    steps: |
      ## Steps

      - **1.** Pick up the box of cookies.
      - **2.** Place the box of cookies on position 3 of layer 3.
      - **3.** Pick up object 1.
      - **4.** Place object 1 on position 4 of layer 3.

      ## Result

      The cookies and the red block from layer 1 are on the top layer.
    goals: ["On(cookie_box, position_33)", "On(object_1, position_34)"]

  - id: household_p_18_drifting
    steps: |
      1. go to kitchen
      2. grab the milk
      3. carry it to the living room and set it down on the table position 8
      4. then fetch object_4 [yellow block] and drop it on position_31
    goals: ["On(milk, table_position_8)", "On(object_4, position_31)"]

  - id: household_p_19_drifting_error
    errors: true
    steps: |
      1. Go to the kitchn
      2. Take the watter from the bar
      3. bring it to the livng room, put it on the desk top
      4. grab the apple and put the apple on the table, position 13
    goals: ["On(water, desk_top)"]

  - id: household_p_20_drifting
    steps: |
      ok so here's what the robot does
      1. pick up the red block from layer 3 and put it on position 15
      2. take the blue block on layer 2 and put it on position 24, sorry, position 22
      3. head to the kitchen
    goals: ["On(object_5, position_15)", "On(object_3, position_22)", "Near(kitchen)"]

  - id: household_p_21_drifting_error
    errors: true
    steps: |
      1. go to the kitchen, open the fridge, grab the juice
      2. go to living room and put the juice on table position 14
      3. cut the bread in half
    goals: ["Open(fridge)", "On(juice, table_position_14)"]

  - id: household_p_22_drifting
    steps: |
      1. Pick up [chocolate]
      2. Place on [desk_top]
      Hmm wait, the user wanted it in the kitchen. Let me redo:
      1. Pick up [chocolate]
      2. Go to [kitchen]
      3. Place [chocolate] on [counter_top]
      4. Pick up [tea]
      5. Place [tea] on [counter_top]
    goals: ["On(chocolate, counter_top)", "On(tea, counter_top)"]

  - id: household_p_23_drifting_error
    errors: true
    steps: |
      Step 1 - go to the kitchen
      Step 2 - fetch the coke, set it down on the counter top
      Step 3 - grab the tea and put it next to the coke on the counter top
      Step 4 - pick up the brown snack
    goals: ["On(coke, counter_top)", "On(tea, counter_top)"]

  - id: household_p_24_reasoning
    steps: |
      <think>
      The user wants milk and some nuts on the desk. The nut is on position 4 of the table in the living room, where the robot is. The milk is on position 4 of the bar in the kitchen. The robot holds one thing at a time, so: nut to the desk first, then go to the kitchen for the milk, come back and put it on the desk too.
      </think>

      1. Pick up the nut.
      2. Place the nut on top of the desk.
      3. Go to the kitchen.
      4. Pick up the milk.
      5. Go to the living room.
      6. Place the milk on top of the desk.
    goals: ["On(nut, desk_top)", "On(milk, desk_top)"]

  - id: household_p_25_reasoning_error
    errors: true
    steps: |
      Analysis: The user asked for the juice next to the sofa. The juice is in the closed fridge, on position 1 of the fridge. The robot must open the fridge first, take the juice and bring it to the living room. The table is the surface nearest the sofa, and position 15 of the table is free.

      Plan: open the fridge, take the juice, go to the sofa, put the juice on the table.

      Final answer:
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the sofa.
      5. Place the juice on position 15 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_15)"]

  - id: household_p_26_reasoning
    steps: |
      <think>
      "Put the blocks of the same color together." Red: object 1 (position 11) and object 5 (position 32). Blue: object 3 (position 21) and object 6 (position 35). Position 12 is taken by the green block, so I'll move object 1 next to object 5 instead: position 31 or position 33, both free. Draft:
      1. Pick up object 1.
      2. Place object 1 on position 33.
      Either works; position 31 keeps layer 3 tidier. For blue, position 22 is free next to object 3.
      </think>

      Final answer:
      1. Pick up object 1.
      2. Place object 1 on position 31.
      3. Pick up object 6.
      4. Place object 6 on position 22.
    goals: ["On(object_1, position_31)", "On(object_6, position_22)"]

  - id: household_p_27_reasoning
    steps: |
      <think>
      "Bring me something to drink." There are several drinks: the coke, the water, the tea and the milk on the bar, and the juice in the fridge. The user did not say which one, and I should not guess.
      </think>

      QUESTION: Which drink would you like: the coke, the water, the tea, the milk or the juice?
    goals: []

  - id: household_p_28_reasoning_error
    errors: true
    steps: |
      Reasoning: The user wants milk with the cookies at the desk. The box of cookies is on position 7 of the table, in the living room like the desk. The milk is on position 4 of the bar in the kitchen. Cookies first, then the milk, then nudge the cookies towards the milk so both are in reach.

      Answer:
      1. Pick up the box of cookies.
      2. Place the box of cookies on top of the desk.
      3. Go to the kitchen.
      4. Pick up the milk.
      5. Go to the living room.
      6. Place the milk on top of the desk.
      7. Push the box of cookies closer to the milk.
    goals: ["On(cookie_box, desk_top)", "On(milk, desk_top)"]
