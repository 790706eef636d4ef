scene: scenes/household_service.xml
lists:
  # ---------------------------------------------------------------- terse
  - id: household_n_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the table.
      4. Place the coke on position 8 of the table.
    goals: ["On(coke, table_position_8)"]
  - id: household_n_02_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 4.
      3. Place object 4 on position 24.
      4. Pick up object 2.
      5. Place object 2 on position 34.
      6. Go to the kitchen.
    goals: ["On(object_4, position_24)", "On(object_2, position_34)", "Near(kitchen)"]
  - id: household_n_03_terse_error
    errors: true
    steps: |
      1. Go to the bathroom.
      2. Go to the table.
      3. Pick up the candy.
      4. Go to the desk.
      5. Place the candy on the top of the desk.
    goals: ["On(candy, desk_top)"]
  - id: household_n_04_terse
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the table.
      5. Place the juice on position 9 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_9)"]
  - id: household_n_05_terse_error
    errors: true
    steps: |
      1. Go to the shelf.
      2. Pick up the yellow block.
      3. Place the yellow block on position 3 of layer 1.
      4. Pick up the red block.
    goals: ["On(object_4, position_13)"]
  - id: household_n_06_terse
    steps: |
      1. Go to the table.
      2. Pick up the box of cookies.
      3. Go to the counter.
      4. Place the box of cookies on the top of the counter.
      5. Go to the bar.
      6. Pick up the milk.
      7. Go to the living room.
    goals: ["On(cookie_box, counter_top)", "Holding(milk)", "Near(living_room)"]
  # ---------------------------------------------------------------- chatty
  - id: household_n_07_chatty
    steps: |
      Sure! Here's how the robot can bring you a drink:

      1. Go to the bar. (The drinks are kept there.)
      2. Pick up the water. (It's on position 2 of the bar.)
      3. Go to the desk.
      4. Place the water on the top of the desk. (So you can reach it easily.)

      Enjoy your drink!
    goals: ["On(water, desk_top)"]
  - id: household_n_08_chatty
    steps: |
      Here you go, the plan for tidying the snacks:

      1. Go to the table.
      2. Pick up the potato chips.
      3. Place the potato chips on position 12 of the table.
      4. Pick up the nut.
      5. Place the nut on position 11 of the table.

      Correction: step 5 should be "Place the nut on position 10 of the table."

      Let me know if anything else needs tidying.
    goals: ["On(potato_chips, table_position_12)", "On(nut, table_position_10)"]
  - id: household_n_09_chatty_error
    errors: true
    steps: |
      No problem! I'll have the robot chill the tea for you:

      1. Go to the fridge.
      2. Open the fridge. (It is closed right now.)
      3. Go to the bar.
      4. Pick up the tea.
      5. Go to the fridge.
      6. Place the tea on position 2 of the fridge. (Position 1 already holds the juice.)
      7. Close the fridge. (To keep it cold.)

      That's it, the tea will be chilled in no time!
    goals: ["Open(fridge)", "On(tea, fridge_position_2)"]
  - id: household_n_10_chatty_error
    errors: true
    steps: |
      Great idea! Here is a simple plan:

      1. Go to the table.
      2. Pick up the chocolate. (It's the brown bar on position 1.)
      3. Place the chocolate on position 13 of the table.
      4. Pick up the banana. (For a healthy snack.)

      Have a nice break!
    goals: ["On(chocolate, table_position_13)"]
  - id: household_n_11_chatty
    steps: |
      I'm sorry, I can't tell which block you mean: there are two red blocks on the shelf.

      QUESTION: Should the robot bring the red block on layer 1 or the red block on layer 3?
    goals: []
  # ---------------------------------------------------------------- markdown
  - id: household_n_12_markdown
    steps: |
      ## Steps

      1. **Go to** the kitchen.
      2. **Go to** the bar.
      3. **Pick up** the milk.
      4. **Go to** the counter.
      5. **Place** the milk on the **top of the counter**.
      6. **Go to** the living room.
    goals: ["On(milk, counter_top)", "Near(living_room)"]
  - id: household_n_13_markdown
    steps: |
      | Step | Action  | Object    | Place                          |
      |------|---------|-----------|--------------------------------|
      | 1    | go to   |           | the table                      |
      | 2    | pick up | the bread |                                |
      | 3    | go to   |           | the bar                        |
      | 4    | place   | the bread | front of position 3 of the bar |
    goals: ["On(bread, bar_front_3)"]
  - id: household_n_14_markdown
    steps: |
      ```json
      [
        "1. Go to the shelf.",
        "2. Pick up object 3.",
        "3. Place object 3 on position 22.",
        "4. Pick up object 6.",
        "5. Place object 6 on position 25.",
        "6. Go to the desk."
      ]
      ```
    goals: ["On(object_3, position_22)", "On(object_6, position_25)", "Near(desk)"]
  - id: household_n_15_markdown_error
    errors: true
    steps: |
      ### Plan

      - **Step 1:** Go to the table.
        - *note:* the candy is on position 5 of the table
      - **Step 2:** Pick up the candy.
      - **Step 3:** Place the candy on position 15 of the table.
      - **Step 4:** Go to the hallway.
    goals: ["On(candy, table_position_15)"]
  - id: household_n_16_markdown_error
    errors: true
    steps: |
      ```
      1. Go to the shelf.
      2. Pick up the green block.
      3. Place the green block on position 5 of layer 1.
      4. Pick up the blue block and place it on position 3 of layer 3.
      5. Go to the kitchen.
      ```
    goals: ["On(object_2, position_15)", "Near(kitchen)"]
  - id: household_n_17_markdown
    steps: |
      **Plan to chill the coke:**

      1. Go to the **fridge**
      2. **Open** the fridge
      3. Go to the **bar**
      4. Pick up the **coke**
      5. Go to the **fridge**
      6. Place the **coke** in the fridge

      > The fridge door stays open afterwards.
    goals: ["Open(fridge)", "On(coke, fridge)"]
  # ---------------------------------------------------------------- drifting
  - id: household_n_18_drifting
    steps: |
      Step 1: go to the bar, grab the tea
      Step 2: bring it to the table and set it down on table_position_16
      Step 3: then head back to the bar and take the milk to the desk (put it on desk_top)
    goals: ["On(tea, table_position_16)", "On(milk, desk_top)"]
  - id: household_n_19_drifting
    steps: |
      1. navigate to [shelf]
      2. move [object_1] from [position_11] to [position_14]
      3. move [object_5] from [position_32] to [position_31]
      4. navigate to [kitchen]
    goals: ["On(object_1, position_14)", "On(object_5, position_31)", "Near(kitchen)"]
  - id: household_n_20_drifting_error
    errors: true
    steps: |
      1. go to the table
      2. pick up the bread and put it on position 17 of the table, sorry i mean position 18 of the table
      3. grab the sandwich and drop it on position 17 of the table
      4. go to the kitchen
    goals: ["On(bread, table_position_18)", "Near(kitchen)"]
  - id: household_n_21_drifting_error
    errors: true
    steps: |
      Steps:
      1. Go to the bar.
      2. Pick up the box.
      Wait, I'll redo this.
      1. Go to the bar.
      2. Pick up the brown box.
      3. Place the brown box on the front of position 5 of the bar.
      4. Pour the water into a glass.
      5. Pick up the water and set it on position 5 of the bar.
    goals: ["On(box, bar_front_5)", "On(water, bar_position_5)"]
  - id: household_n_22_drifting_error
    errors: true
    steps: |
      1. go to shelf
      2. take object_2 and put it on position_13 (the one next to where it is now)
      3. grab the blue block, set it down on layer 1 too
      4. then go to the bar, grab the milk, then go back to the living room
    goals: ["On(object_2, position_13)", "Holding(milk)", "Near(living_room)"]
  - id: household_n_23_drifting
    steps: |
      1. Go to teh fridge and open it.
      2. pick up teh juice, go to the desk, palce it on top of the desk
      3. go to kitchen
    goals: ["Open(fridge)", "On(juice, desk_top)", "Near(kitchen)"]
  # ---------------------------------------------------------------- reasoning
  - id: household_n_24_reasoning
    steps: |
      <think>
      The user wants something sweet at the desk. Candidates: the chocolate, the candy, the cookie.
      The chocolate is on position 1 of the table; the robot is in the living room, so it is close.
      </think>

      1. Go to the table.
      2. Pick up the chocolate.
      3. Go to the desk.
      4. Place the chocolate on the top of the desk.
    goals: ["On(chocolate, desk_top)"]
  - id: household_n_25_reasoning
    steps: |
      Plan: The milk should be kept cold, and the juice should be served on the counter. The fridge
      is closed, so it has to be opened first. The juice is on position 1 of the fridge; once it is
      out, the milk can take that position.

      Answer:
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the counter.
      5. Place the juice on the top of the counter.
      6. Go to the bar.
      7. Pick up the milk.
      8. Go to the fridge.
      9. Place the milk on position 1 of the fridge.
      10. Go to the living room.
    goals: ["Open(fridge)", "On(juice, counter_top)", "On(milk, fridge_position_1)", "Near(living_room)"]
  - id: household_n_26_reasoning_error
    errors: true
    steps: |
      Analysis: The nut belongs in the kitchen. The top of the counter is free. After that the robot
      can wait outside.

      Final answer:
      1. Go to the table.
      2. Pick up the nut.
      3. Go to the kitchen.
      4. Place the nut on the top of the counter.
      5. Go to the garden.
    goals: ["On(nut, counter_top)"]
  - id: household_n_27_reasoning_error
    errors: true
    steps: |
      <think>
      The coke is on position 1 of the bar, next to the brown box on position 5. The box might be in
      the way, so I will push it aside first. Then the coke goes to the table, position 11 is free.
      </think>

      Final answer:
      1. Go to the bar.
      2. Push the brown box to the side.
      3. Pick up the coke.
      4. Go to the table.
      5. Place the coke on position 11 of the table.
    goals: ["On(coke, table_position_11)"]
  - id: household_n_28_reasoning
    steps: |
      Reasoning: The user asks "bring me my drink". The map has five drinks: the coke, the water,
      the tea and the milk on the bar, and the juice in the fridge. Nothing in the request says
      which one is meant, so I should ask instead of guessing.

      Answer:
      QUESTION: Which drink would you like: the coke, the water, the tea, the milk or the juice?
    goals: []
