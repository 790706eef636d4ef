scene: scenes/household_service.xml
lists:
  - id: household_ah_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the table.
      4. Place the coke on position 8 of the table.
    goals: ["On(coke, table_position_8)"]
  - id: household_ah_02_terse
    steps: |
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
      4. Place the juice on top of the counter.
      5. Go to the living room.
    goals: ["Open(fridge)", "On(juice, counter_top)", "Near(living_room)"]
  - id: household_ah_03_terse_error
    errors: true
    steps: |
      1. Go to the table.
      2. Pick up the bread.
      3. Place the bread on position 20 of the table.
      4. Pick up the nut.
      5. Place the nut on position 9 of the table.
    goals: ["On(nut, table_position_9)"]
  - id: household_ah_04_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 4.
      3. Place object 4 on position 24.
      4. Pick up object 2.
    goals: ["On(object_4, position_24)", "Holding(object_2)"]
  - id: household_ah_05_terse_error
    errors: true
    steps: |
      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the desk.
      4. Place the milk on top of the desk.
      5. Pick up the coffee.
    goals: ["On(milk, desk_top)"]
  - id: household_ah_06_chatty
    steps: |
      Sure thing! Here's how the robot can bring you a snack:
      1. Go to the table. (the chocolate is on position 1)
      2. Pick up the chocolate.
      3. Go to the desk.
      4. Place the chocolate on top of the desk. (right next to your laptop)
      Enjoy your snack!
    goals: ["On(chocolate, desk_top)"]
  - id: household_ah_07_chatty
    steps: |
      No problem, here is the plan:
      1. Go to the bar.
      2. Pick up the tea.
      3. Go to the table.
      4. Place the tea on position 10 of the table.
      5. Go to the kitchen.
      Correction: step 4 should be "Place the tea on position 11 of the table."
    goals: ["On(tea, table_position_11)", "Near(kitchen)"]
  - id: household_ah_08_chatty
    steps: |
      I'd love to help, but there are two red blocks on the shelf (one on layer 1 and one on
      layer 3), so I'm not sure which one you mean.
      QUESTION: Which red block should I bring to the desk, the one on layer 1 or the one on layer 3?
    goals: []
  - id: household_ah_09_chatty_error
    errors: true
    steps: |
      Of course! Here are the steps:
      1. Go to the shelf.
      2. Pick up the green block. (position 2 of layer 1)
      3. Place the green block on position 4 of layer 3.
      4. Pick up the blue block.
      Let me know if anything else needs tidying!
    goals: ["On(object_2, position_34)"]
  - id: household_ah_10_chatty_error
    errors: true
    steps: |
      Happy to help with that!
      1. Go to the bar.
      2. Pick up the water. (the blue bottle)
      3. Go to the table.
      4. Place the water on position 9 of the table.
      5. Pour the water into a glass.
      Cheers!
    goals: ["On(water, table_position_9)"]
  - id: household_ah_11_chatty
    steps: |
      Alright, let's put the milk away:
      1. Go to the kitchen.
      2. Open the fridge. (it is closed right now)
      3. Go to the bar.
      4. Pick up the milk.
      5. Go to the fridge.
      6. Place the milk on position 2 of the fridge.
      The milk will stay fresh now.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]
  - id: household_ah_12_markdown
    steps: |
      ## Steps
      1. **Go to** the table.
      2. **Pick up** the potato chips.
      3. **Go to** the shelf.
      4. **Place** the potato chips on **position 3 of layer 3**.
      5. **Go to** the living room.
    goals: ["On(potato_chips, position_33)", "Near(living_room)"]
  - id: household_ah_13_markdown
    steps: |
      | # | Step |
      |---|------|
      | 1 | Go to the table |
      | 2 | Pick up the candy |
      | 3 | Go to the bar |
      | 4 | Place the candy on front of position 2 of the bar |
      | 5 | Pick up the box of cookies |
    goals: ["On(candy, bar_front_2)", "Holding(cookie_box)"]
  - id: household_ah_14_markdown
    steps: |
      ```json
      ["Go to the shelf", "Pick up object 6", "Place object 6 on position 15",
       "Go to the table", "Pick up the cookie", "Place the cookie on position 12 of the table",
       "Go to the bar"]
      ```
    goals: ["On(object_6, position_15)", "On(cookie, table_position_12)", "Near(bar)"]
  - id: household_ah_15_markdown_error
    errors: true
    steps: |
      ### Plan
      - **1.** Go to the table.
      - **2.** Pick up the nut.
        - it is on position 4 of the table
      - **3.** Go to the shelf.
      - **4.** Place the nut on layer 5.
      - **5.** Pick up object 4.
      - **6.** Place object 4 on position 31.
    goals: ["On(object_4, position_31)"]
  - id: household_ah_16_markdown_error
    errors: true
    steps: |
      ```
      1. Go to the bar.
      2. Pick up the tea.
      3. Place the tea on position 3 of the bar.
      4. Shake the coke.
      5. Go to the kitchen.
      ```
    goals: ["On(tea, bar_position_3)", "Near(kitchen)"]
  - id: household_ah_17_markdown
    steps: |
      # Put the bread in the fridge
      **Note:** the fridge is closed.

      1. Go to the fridge.
      2. Open the fridge.
      3. Go to the table.
      4. Pick up the bread.
      5. Go to the fridge.
      6. Place the bread on position 1 of the fridge.
      7. Go to the living room.
    goals: ["Open(fridge)", "On(bread, fridge_position_1)", "Near(living_room)"]
  - id: household_ah_18_drifting
    steps: |
      1. go to bar
      2. grab the coke and bring it to table_position_13
      3. go to living_room
    goals: ["On(coke, table_position_13)", "Near(living_room)"]
  - id: household_ah_19_drifting
    steps: |
      1. Navigate to [shelf]
      2. take [object_3] and put it on [position_22]
      3. fetch the yelow block and drop it on position 3 of layer 3 -- no wait, position 4 of layer 3
    goals: ["On(object_3, position_22)", "On(object_4, position_34)"]
  - id: household_ah_20_drifting_error
    errors: true
    steps: |
      1. go to the shelf
      2. move the green block from position 2 of layer 1 to position 5 of layer 2
      3. then grab the red block
    goals: ["On(object_2, position_25)"]
  - id: household_ah_21_drifting_error
    errors: true
    steps: |
      1. go to the table
      2. take the banana
      3. go to the bar then take the milk and put it on position 6 of the bar
    goals: []
  - id: household_ah_22_drifting_error
    errors: true
    steps: |
      1. Go to the kitchen
      2. open fridge
      3. Grab the juice, carry it to the table and heat it up
      4. set the juice down on position 15 of the table
    goals: ["Open(fridge)", "On(juice, table_position_15)"]
  - id: household_ah_23_drifting
    steps: |
      1. Go to table
      2. Pick up chocolate
      oops, restarting:
      1. Go to the table.
      2. Pick up the cookie.
      3. Go to the desk and put it on the top of the desk.
      4. go to kitchen
    goals: ["On(cookie, desk_top)", "Near(kitchen)"]
  - id: household_ah_24_reasoning
    steps: |
      <think>
      The user wants a drink at the desk. Water is on the bar in the kitchen. The robot starts in
      the living room, so: go to the bar, pick up the water, go to the desk, place it there.
      </think>
      1. Go to the bar.
      2. Pick up the water.
      3. Go to the desk.
      4. Place the water on top of the desk.
    goals: ["On(water, desk_top)"]
  - id: household_ah_25_reasoning
    steps: |
      Reasoning: "bring me something sweet" could be the chocolate, the cookie, the candy or the
      box of cookies. The user did not say which.
      Final answer:
      QUESTION: Which sweet would you like: the chocolate, the cookie, the candy or the box of cookies?
    goals: []
  - id: household_ah_26_reasoning_error
    errors: true
    steps: |
      Analysis: the blue block on layer 3 must go to the table; the other blue block stays.
      Also the user wants the orange soda, which I'll fetch afterwards.
      Answer:
      1. Go to the shelf.
      2. Pick up the blue block on layer 3.
      3. Go to the table.
      4. Place the blue block on position 16 of the table.
      5. Go to the kitchen.
      6. Pick up the orange soda.
    goals: ["On(object_6, table_position_16)"]
  - id: household_ah_27_reasoning
    steps: |
      Plan: open the fridge first, then take the juice to the living room table.
      Answer:
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the table.
      5. Place the juice on position 17 of the table.
      6. Go to the desk.
    goals: ["Open(fridge)", "On(juice, table_position_17)", "Near(desk)"]
  - id: household_ah_28_reasoning_error
    errors: true
    steps: |
      <think>
      The milk should go on the counter. Then the robot should switch on the kettle.
      </think>
      Final answer:
      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the counter.
      4. Place the milk on top of the counter.
      5. Switch on the kettle.
    goals: ["On(milk, counter_top)"]
