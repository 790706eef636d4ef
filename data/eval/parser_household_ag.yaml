scene: scenes/household_service.xml
lists:
  - id: household_ag_01_terse
    steps: |
      1. Go to the kitchen.
      2. Pick up the coke.
      3. Go to the living room.
      4. Place the coke on position 8 of the table.
    goals: ["On(coke, table_position_8)"]
  - id: household_ag_02_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 4.
      3. Go to the desk.
      4. Place object 4 on the top of the desk.
      5. Go to the table.
    goals: ["On(object_4, desk_top)", "Near(table)"]
  - id: household_ag_03_terse_error
    errors: true
    steps: |
      1. Go to the kitchen.
      2. Pick up the beer.
      3. Place the beer on the top of the counter.
      4. Pick up the milk.
      5. Place the milk on the top of the counter.
    goals: ["On(milk, counter_top)"]
  - id: household_ag_04_terse
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the table.
      5. Place the juice on position 9 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_9)"]
  - id: household_ag_05_terse_error
    errors: true
    steps: |
      1. Go to the table.
      2. Pick up the candy.
      3. Go to the sofa.
      4. Place the candy on the sofa.
      5. Go to the shelf.
      6. Pick up the green block.
    goals: ["Holding(object_2)"]
  - id: household_ag_06_terse
    steps: |
      1. Go to the bar.
      2. Pick up the tea.
      3. Place the tea on the front of position 3 of the bar.
      4. Pick up the water.
      5. Go to the living room.
    goals: ["On(tea, bar_front_3)", "Holding(water)", "Near(living_room)"]
  - id: household_ag_07_chatty
    steps: |
      Sure thing! Here's the plan:

      1. Go to the table. (the chocolate is at position 1 of the table)
      2. Pick up the chocolate.
      3. Go to the desk.
      4. Place the chocolate on the top of the desk. (the desk is empty)

      Let me know if you want anything else moved!
    goals: ["On(chocolate, desk_top)"]
  - id: household_ag_08_chatty
    steps: |
      No problem! Here is what the robot will do:

      1. Go to the fridge.
      2. Open the fridge.
      3. Go to the bar.
      4. Pick up the milk. (it's on position 4 of the bar)
      5. Go to the fridge.
      6. Place the milk on position 1 of the fridge.

      Correction: step 6 should be "Place the milk on position 2 of the fridge", since the juice is on position 1 of the fridge.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]
  - id: household_ag_09_chatty
    steps: |
      I'd love to help with that! However, there are two red blocks on the shelf, one on layer 1 and one on layer 3, and I don't want to bring the wrong one.

      QUESTION: Which red block should I bring to the table, the one on layer 1 or the one on layer 3?
    goals: []
  - id: household_ag_10_chatty_error
    errors: true
    steps: |
      Happy to help! Here are the steps:

      1. Go to the shelf.
      2. Pick up the blue block. (I'll take whichever is easier to reach)
      3. Go to the table.
      4. Place the blue block on position 10 of the table.
      5. Go to the shelf.
      6. Pick up the green block.
      7. Go to the table.
      8. Place the green block on position 11 of the table.

      All done, enjoy!
    goals: ["On(object_2, table_position_11)"]
  - id: household_ag_11_chatty_error
    errors: true
    steps: |
      Okay! Here's a plan to get you some tea:

      1. Go to the bar.
      2. Pick up the tea. (the green bottle on position 3 of the bar)
      3. Go to the table.
      4. Pour the tea into a glass.
      5. Place the tea on position 12 of the table.
      6. Go to the desk.

      Enjoy your tea!
    goals: ["On(tea, table_position_12)", "Near(desk)"]
  - id: household_ag_12_chatty
    steps: |
      Here you go:

      1. Go to the kitchen.
      2. Pick up the box. (the brown box on position 5 of the bar)
      3. Place the box on the top of the counter. [it's out of the way there]
      4. Go to the living room.

      That's it!
    goals: ["On(box, counter_top)", "Near(living_room)"]
  - id: household_ag_13_markdown
    steps: |
      # Plan

      ## Fetch the potato chips

      1. **Go to** the table.
      2. **Pick up** the potato chips.
      3. **Go to** the bar.
      4. **Place** the potato chips on **the front of position 1 of the bar**.
    goals: ["On(potato_chips, bar_front_1)"]
  - id: household_ag_14_markdown
    steps: |
      | # | Step |
      |---|------|
      | 1 | Go to the shelf |
      | 2 | Pick up the yellow block |
      | 3 | Place the yellow block on position 4 of layer 2 |
      | 4 | Pick up the red block on layer 3 |
      | 5 | Place the red block on position 3 of layer 3 |
    goals: ["On(object_4, position_24)", "On(object_5, position_33)"]
  - id: household_ag_15_markdown
    steps: |
      Here are the steps as JSON:

      ```json
      [
        "Go to the kitchen",
        "Go to the fridge",
        "Open the fridge",
        "Pick up the juice",
        "Go to the desk",
        "Place the juice on the top of the desk",
        "Go to the kitchen"
      ]
      ```
    goals: ["Open(fridge)", "On(juice, desk_top)", "Near(kitchen)"]
  - id: household_ag_16_markdown_error
    errors: true
    steps: |
      **Steps**

      - **Step 1:** Go to the table.
        - The cookie is on position 3 of the table.
      - **Step 2:** Pick up the cookie.
      - **Step 3:** Go to the shelf.
      - **Step 4:** Place the cookie on position 6 of layer 2.
      - **Step 5:** Pick up the blue block on layer 2.
      - **Step 6:** Place the blue block on position 5 of layer 2.
    goals: ["On(object_3, position_25)"]
  - id: household_ag_17_markdown_error
    errors: true
    steps: |
      ```
      1. Go to the kitchen.
      2. Pick up the apple.
      3. Go to the table.
      4. Place the apple on position 13 of the table.
      5. Go to the bar.
      6. Pick up the water.
      7. Place the water on the front of position 2 of the bar.
      ```
    goals: ["On(water, bar_front_2)"]
  - id: household_ag_18_drifting
    steps: |
      1. go to table
      2. pick up cookie_box
      3. go to bar
      4. put cookie_box on bar_front_4
      5. go to living_room
    goals: ["On(cookie_box, bar_front_4)", "Near(living_room)"]
  - id: household_ag_19_drifting
    steps: |
      1. go to the bar and grab the coke
      2. head to the table, drop it on position 14 of the table - no wait, position 15
      3. then fetch the nut from the table and put it on position 16 of the table
    goals: ["On(coke, table_position_15)", "On(nut, table_position_16)"]
  - id: household_ag_20_drifting_error
    errors: true
    steps: |
      1. go to [bar]
      2. pick up [water] and put it on [bar_front_5]
      3. go to [shelf]
      4. take the red block
    goals: ["On(water, bar_front_5)"]
  - id: household_ag_21_drifting_error
    errors: true
    steps: |
      1. Go to the table and pick up the bread.
      2. go to kitchen, put the bread in the microwave
      3. grab the milk from the bar
      4. put it on the counter top
    goals: ["On(milk, counter_top)"]
  - id: household_ag_22_drifting
    steps: |
      1. Go to the shelf
      2. Pick the grean block
      Sorry, let me start again.
      1. Go to the shelf.
      2. Pick up the green block.
      3. Go to the tabel.
      4. Place it on positon 17 of the table.
      5. Go back to the shelf.
    goals: ["On(object_2, table_position_17)", "Near(shelf)"]
  - id: household_ag_23_drifting_error
    errors: true
    steps: |
      1. go to the fridge, open it
      2. take out the juice
      3. heat the juice
      4. bring the juice to the table and set it down on position 18 of the table
      5. go to the kitchen
    goals: ["Open(fridge)", "On(juice, table_position_18)", "Near(kitchen)"]
  - id: household_ag_24_reasoning
    steps: |
      <think>
      The user wants the candy on the desk. The candy is at position 5 of the table and the top of
      the desk is free. Afterwards the robot should wait by the table.
      </think>
      1. Go to the table.
      2. Pick up the candy.
      3. Go to the desk.
      4. Place the candy on the top of the desk.
      5. Go to the table.
    goals: ["On(candy, desk_top)", "Near(table)"]
  - id: household_ag_25_reasoning
    steps: |
      Analysis: The milk should be kept cold, so it belongs in the fridge. The fridge is closed.
      Plan: open the fridge first, then bring the milk from the bar.
      Final answer:
      1. Go to the fridge.
      2. Open the fridge.
      3. Go to the bar.
      4. Pick up the milk.
      5. Go to the fridge.
      6. Place the milk in the fridge.
    goals: ["Open(fridge)", "On(milk, fridge)"]
  - id: household_ag_26_reasoning
    steps: |
      <think>
      "Bring me the blue block": object 3 on layer 2 and object 6 on layer 3 are both blue blocks.
      I should not guess.
      </think>
      QUESTION: Do you mean the blue block on layer 2 or the one on layer 3?
    goals: []
  - id: household_ag_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The user wants the water and a sandwich on the table. The water is on the bar.
      Answer:
      1. Go to the bar.
      2. Pick up the water.
      3. Go to the table.
      4. Place the water on position 10 of the table.
      5. Pick up the sandwich.
      6. Place the sandwich on position 11 of the table.
    goals: ["On(water, table_position_10)"]
  - id: household_ag_28_reasoning_error
    errors: true
    steps: |
      Reasoning: The user wants a block from layer 1 and the tea on the counter.
      Final answer:
      1. Go to the shelf.
      2. Pick up the block on layer 1.
      3. Go to the bar.
      4. Pick up the tea.
      5. Place the tea on the top of the counter.
      6. Go to the living room.
    goals: ["On(tea, counter_top)", "Near(living_room)"]
