scene: scenes/household_service.xml
lists:
  # ---------------- terse ----------------
  - id: household_z_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the table.
      4. Place the coke on position 8 of the table.
    goals: ["On(coke, table_position_8)"]
  - id: household_z_02_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 4.
      3. Place object 4 on position 24.
      4. Pick up object 2.
      5. Place object 2 on position 14.
      6. Go to the kitchen.
    goals: ["On(object_4, position_24)", "On(object_2, position_14)", "Near(kitchen)"]
  - id: household_z_03_terse_error
    errors: true
    steps: |
      1. Go to the kitchen.
      2. Pick up the beer.
      3. Go to the bar.
      4. Pick up the water.
      5. Go to the desk.
      6. Place the water on top of the desk.
    goals: ["On(water, desk_top)"]
  - id: household_z_04_terse
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the counter.
      5. Place the juice on top of the counter.
    goals: ["Open(fridge)", "On(juice, counter_top)"]
  - id: household_z_05_terse_error
    errors: true
    steps: |
      1. Go to the bar.
      2. Pick up the milk.
      3. Shake the milk.
      4. Place the milk on front of position 4 of the bar.
    goals: ["On(milk, bar_front_4)"]
  - id: household_z_06_terse
    steps: |
      1. Go to the table.
      2. Pick up the candy.
      3. Place the candy on position 12 of the table.
      4. Pick up the potato chips.
      5. Go to the kitchen.
    goals: ["On(candy, table_position_12)", "Holding(potato_chips)", "Near(kitchen)"]

  # ---------------- chatty ----------------
  - id: household_z_07_chatty
    steps: |
      Sure! Here's how the robot can bring the tea to the desk:

      1. Go to the bar. (The tea stands on position 3 of the bar.)
      2. Pick up the tea.
      3. Go to the desk.
      4. Place the tea on top of the desk. (It is easy to reach there.)

      Enjoy your tea!
    goals: ["On(tea, desk_top)"]
  - id: household_z_08_chatty
    steps: |
      Here you go:

      1. Go to the shelf.
      2. Pick up the yellow block.
      3. Place it on position 4 of layer 3.
      4. Pick up the green block.
      5. Place it on position 5 of layer 3.

      Correction: step 5 should be "Place it on position 3 of layer 3", because position 5 of layer 3 already holds a blue block.
    goals: ["On(object_4, position_34)", "On(object_2, position_33)"]
  - id: household_z_09_chatty_error
    errors: true
    steps: |
      Absolutely, here are the steps:

      1. Go to the shelf.
      2. Pick up the red block. (There's one on the shelf.)
      3. Go to the table.
      4. Place it on position 9 of the table.
      5. Go to the bar.
      6. Pick up the water.
      7. Place it on front of position 2 of the bar.

      Let me know if you'd like anything else moved!
    goals: ["On(water, bar_front_2)"]
  - id: household_z_10_chatty_error
    errors: true
    steps: |
      Of course! To put the snacks away:

      1. Go to the table.
      2. Pick up the chocolate. (It's on position 1 of the table.)
      3. Go to the kitchen.
      4. Place it in the pantry.
      5. Go to the table.
      6. Pick up the nut.
      7. Go to the counter.
      8. Place the nut on top of the counter.

      That should keep the snacks out of the living room.
    goals: ["On(nut, counter_top)"]
  - id: household_z_11_chatty
    steps: |
      Thanks for the request! Before the robot starts, I need one detail: there is a red block on layer 1 and another red block on layer 3 of the shelf.

      QUESTION: Which red block should I bring to the table, the one on layer 1 or the one on layer 3?
    goals: []
  - id: household_z_12_chatty
    steps: |
      Sure, let's tidy up the bar and chill the milk:

      1. Go to the bar.
      2. Pick up the box. (the brown box on position 5)
      3. Place it on front of position 5 of the bar.
      4. Pick up the milk.
      5. Go to the fridge.
      6. Open the fridge.
      7. Place the milk on position 2 of the fridge.
      8. Go to the living room.

      Done! The milk will stay cold and the bar is clear.
    goals: ["On(box, bar_front_5)", "Open(fridge)", "On(milk, fridge_position_2)", "Near(living_room)"]

  # ---------------- markdown ----------------
  - id: household_z_13_markdown
    steps: |
      ## Task: bring the potato chips to the desk

      **Steps**

      1. **Go to** the table.
      2. **Pick up** the potato chips.
      3. **Go to** the desk.
      4. **Place** the potato chips on the **top of the desk**.
    goals: ["On(potato_chips, desk_top)"]
  - id: household_z_14_markdown
    steps: |
      | # | Step |
      |---|------|
      | 1 | Go to the bar |
      | 2 | Pick up the coke |
      | 3 | Go to the table |
      | 4 | Place the coke on position 10 of the table |
      | 5 | Go to the bar |
      | 6 | Pick up the water |
      | 7 | Go to the table |
      | 8 | Place the water on position 11 of the table |
    goals: ["On(coke, table_position_10)", "On(water, table_position_11)"]
  - id: household_z_15_markdown_error
    errors: true
    steps: |
      ```json
      ["Go to the table", "Pick up the cookie", "Go to the kitchen", "Place the cookie on top of the counter", "Go to the fridge", "Open the fridge", "Pick up the juice", "Go to the table", "Wipe the table", "Place the juice on position 13 of the table"]
      ```
    goals: ["On(cookie, counter_top)", "Open(fridge)", "On(juice, table_position_13)"]
  - id: household_z_16_markdown_error
    errors: true
    steps: |
      ### Plan

      1. **Living room**
         - Go to the table.
         - Pick up the brown snack.
         - Place it on position 14 of the table.
      2. **Shelf**
         - Go to the shelf.
         - Pick up the yellow block.
         - Place it on position 2 of layer 2.
    goals: ["On(object_4, position_22)"]
  - id: household_z_17_markdown
    steps: |
      Here is the plan:

      ```
      1. Go to the shelf.
      2. Pick up the blue block from layer 2.
      3. Place it on position 5 of layer 1.
      4. Go to the kitchen.
      ```
    goals: ["On(object_3, position_15)", "Near(kitchen)"]

  # ---------------- drifting ----------------
  - id: household_z_18_drifting
    steps: |
      1. go to [bar]
      2. pick up [coke]
      3. go to table
      4. place coke on table_position_15
      5. go_to(kitchen)
    goals: ["On(coke, table_position_15)", "Near(kitchen)"]
  - id: household_z_19_drifting
    steps: |
      1. head over to the table and grab the bread
      2. bring it to the kitchen and set it down on top of the counter
      3. go back to the table, take the candy and the cookie and put them both on top of the desk, one at a time
    goals: ["On(bread, counter_top)", "On(candy, desk_top)", "On(cookie, desk_top)"]
  - id: household_z_20_drifting_error
    errors: true
    steps: |
      1. go to teh bar
      2. pick up the watr
      3. go to the livng room
      4. put it on the sofa
      5. go to the shelf
      6. pick up the grean block
      7. put it on positon 3 of layer 1
    goals: ["On(object_2, position_13)"]
  - id: household_z_21_drifting_error
    errors: true
    steps: |
      1. Move the milk from the bar to position 16 of the table.
      2. Hand the candy to the user.
      3. Carry the tea from position 3 of the bar to the front of position 3 of the bar.
    goals: ["On(milk, table_position_16)", "On(tea, bar_front_3)"]
  - id: household_z_22_drifting
    steps: |
      1. Go to the shelf
      2. Pick up the red bl

      Let me restart the list:

      1. Go to the shelf.
      2. Pick up the red block from position 2 of layer 3.
      3. Place it on position 2 of layer 2, sorry, position 4 of layer 2.
      4. Go to the desk.
    goals: ["On(object_5, position_24)", "Near(desk)"]
  - id: household_z_23_drifting_error
    errors: true
    steps: |
      1. go to the bar, grab the drink on position 1 of the bar
      2. take it to the table -> put it on position 17 of the table
      3. go back and get the drink
      4. put it on position 18 of the table
    goals: ["On(coke, table_position_17)"]

  # ---------------- reasoning ----------------
  - id: household_z_24_reasoning
    steps: |
      <think>
      The user wants a drink and a snack at the desk. The coke is on position 1 of the bar in the kitchen, the chocolate is on position 1 of the table in the living room. I'll take the coke first, then the chocolate.
      </think>
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the desk.
      4. Place the coke on top of the desk.
      5. Go to the table.
      6. Pick up the chocolate.
      7. Go to the desk.
      8. Place the chocolate on top of the desk.
    goals: ["On(coke, desk_top)", "On(chocolate, desk_top)"]
  - id: household_z_25_reasoning
    steps: |
      Analysis: The user asked the robot to fetch the water and wait with it in the living room.
      Plan: go to the bar, pick up the water, come back to the living room and keep holding it.

      Final answer:
      1. Go to the bar.
      2. Pick up the water.
      3. Go to the living room.
    goals: ["Holding(water)", "Near(living_room)"]
  - id: household_z_26_reasoning_error
    errors: true
    steps: |
      Reasoning: The user wants the lemonade and the juice on the table. The juice is in the fridge, which is closed, so the fridge must be opened first.

      Answer:
      1. Go to the kitchen.
      2. Pick up the lemonade.
      3. Go to the fridge.
      4. Open the fridge.
      5. Pick up the juice.
      6. Go to the table.
      7. Place the juice on position 8 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_8)"]
  - id: household_z_27_reasoning_error
    errors: true
    steps: |
      <think>
      The blue block on layer 3 should go to the bar, and the cookie to the last position of the table. There are two blue blocks, but only one is on layer 3.
      </think>
      Answer:
      1. Go to the shelf.
      2. Pick up the blue block on layer 3.
      3. Go to the bar.
      4. Place it on the front position of the bar.
      5. Go to the table.
      6. Pick up the cookie.
      7. Place it on position 18 of the table.
    goals: ["On(cookie, table_position_18)"]
  - id: household_z_28_reasoning
    steps: |
      <think>
      "Bring me something to drink." The map has several drinks: coke, water, tea and milk on the bar, and juice in the fridge. I can't tell which one the user wants, so I should not guess.
      </think>
      Final answer:
      QUESTION: Which drink would you like: the coke, the water, the tea, the milk or the juice?
    goals: []
