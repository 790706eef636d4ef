scene: scenes/household_service.xml
lists:
  - id: household_o_01_terse
    steps: |
      1. Go to the kitchen.
      2. Pick up the coke.
      3. Go to the living room.
      4. Place the coke on position 8 of the table.
    goals: ["On(coke, table_position_8)"]

  - id: household_o_02_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 4.
      3. Place object 4 on position 24.
      4. Pick up object 2.
      5. Place object 2 on position 33.
      6. Go to the kitchen.
    goals: ["On(object_4, position_24)", "On(object_2, position_33)", "Near(kitchen)"]

  - id: household_o_03_terse_error
    errors: true
    steps: |
      1. Go to the table.
      2. Pick up the candy.
      3. Go to the bathroom.
      4. Go to the desk.
      5. Place the candy on top of the desk.
    goals: ["On(candy, desk_top)"]

  - id: household_o_04_terse
    steps: |
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the living room.
      5. Place the juice on top of the desk.
    goals: ["Open(fridge)", "On(juice, desk_top)"]

  - id: household_o_05_terse_error
    errors: true
    steps: |
      1. Go to the bar.
      2. Pick up the beer.
      3. Pick up the water.
      4. Go to the table.
      5. Place the water on position 9 of the table.
      6. Go to the kitchen.
    goals: ["On(water, table_position_9)", "Near(kitchen)"]

  - id: household_o_06_terse
    steps: |
      1. Go to the table.
      2. Pick up the bread.
      3. Place the bread on position 10 of the table.
      4. Pick up the nut.
      5. Go to the kitchen.
      6. Place the nut on top of the counter.
      7. Go to the bar.
      8. Pick up the tea.
      9. Go to the living room.
    goals: ["On(bread, table_position_10)", "On(nut, counter_top)", "Holding(tea)", "Near(living_room)"]

  - id: household_o_07_chatty
    steps: |
      Sure! I'll bring the snacks over to the kitchen for you.

      1. Go to the table. (It's in the living room.)
      2. Pick up the potato chips.
      3. Go to the kitchen.
      4. Place the potato chips on top of the counter. (The counter has plenty of space.)
      5. Go to the living room.
      6. Pick up the chocolate. (It's on position 1 of the table.)
      7. Go to the kitchen.
      8. Place the chocolate on front of position 2 of the bar.

      Enjoy your snacks!
    goals: ["On(potato_chips, counter_top)", "On(chocolate, bar_front_2)"]

  - id: household_o_08_chatty
    steps: |
      Here's the plan to put the milk in the fridge:

      1. Go to the kitchen.
      2. Open the fridge. (It is closed right now.)
      3. Pick up the milk. (It's on the bar.)
      4. Place the milk on position 1 of the fridge.
      5. Go to the living room.

      Let me know if there's anything else!

      Correction: step 4 should be "Place the milk on position 2 of the fridge." since position 1 of the fridge already holds the juice.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)", "Near(living_room)"]

  - id: household_o_09_chatty
    steps: |
      I can help with that! However, there are two red blocks on the shelf, one on layer 1 and one on layer 3, and I don't want to move the wrong one.

      QUESTION: Which red block do you want on the table: the one on position 1 of layer 1 or the one on position 2 of layer 3?
    goals: []

  - id: household_o_10_chatty_error
    errors: true
    steps: |
      Of course! Here's how I'd do it:

      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice. (It's on position 1 of the fridge.)
      4. Shake the juice well. (Juice tends to settle.)
      5. Go to the living room.
      6. Place the juice on position 11 of the table.

      Let me know if you'd like anything else!
    goals: ["Open(fridge)", "On(juice, table_position_11)"]

  - id: household_o_11_chatty_error
    errors: true
    steps: |
      Sure thing! Let's tidy up the shelf a bit.

      1. Go to the shelf.
      2. Pick up the yellow block. (It's on layer 2.)
      3. Place the yellow block on position 4 of layer 1.
      4. Pick up the blue block. (The one on the shelf.)
      5. Go to the kitchen.

      All done, the shelf should look much neater now!
    goals: ["On(object_4, position_14)", "Near(kitchen)"]

  - id: household_o_12_chatty
    steps: |
      Alright, here is what I'd do:

      1. Go to the table.
      2. Pick up the box of cookies. (The blue one on position 7 of the table.)
      3. Go to the shelf.
      4. Place the box of cookies on position 5 of layer 2. (It's a free spot.)
      5. Go to the table.
      6. Pick up the cookie.
      7. Go to the shelf.
      8. Place the cookie on position 4 of layer 3.

      That's all!

      Correction: step 8 should be "Place the cookie on position 3 of layer 3."
    goals: ["On(cookie_box, position_25)", "On(cookie, position_33)"]

  - id: household_o_13_markdown
    steps: |
      ## Task: bring a drink to the desk

      1. **Go to** the bar.
         - The bar is in the kitchen.
      2. **Pick up** the water.
         - It stands on position 2 of the bar.
      3. **Go to** the living room.
      4. **Place** the water on **top of the desk**.
    goals: ["On(water, desk_top)"]

  - id: household_o_14_markdown
    steps: |
      ### Steps

      | # | Step |
      |---|------|
      | 1 | Go to the shelf |
      | 2 | Pick up the blue block on layer 3 |
      | 3 | Place the blue block on position 4 of layer 3 |
      | 4 | Go to the table |
      | 5 | Pick up the cookie |
      | 6 | Go to the kitchen |
      | 7 | Place the cookie on top of the counter |
      | 8 | Go to the living room |
    goals: ["On(object_6, position_34)", "On(cookie, counter_top)", "Near(living_room)"]

  - id: household_o_15_markdown
    steps: |
      **Plan (as a JSON array):**

      ```json
      ["Go to the kitchen.", "Open the fridge.", "Go to the bar.", "Pick up the tea.", "Go to the fridge.", "Place the tea on position 2 of the fridge."]
      ```
    goals: ["Open(fridge)", "On(tea, fridge_position_2)"]

  - id: household_o_16_markdown_error
    errors: true
    steps: |
      ```
      1. Go to the kitchen.
      2. Pick up the apple.
      3. Pick up the coke.
      4. Go to the living room.
      5. Place the coke on position 12 of the table.
      ```
    goals: ["On(coke, table_position_12)"]

  - id: household_o_17_markdown_error
    errors: true
    steps: |
      ### Steps

      - **1.** Go to the shelf.
      - **2.** Pick up the red block on layer 3.
      - **3.** Place the red block on position 1 of layer 3.
      - **4.** Sort the blocks by color.
      - **5.** Go to the kitchen.
    goals: ["On(object_5, position_31)", "Near(kitchen)"]

  - id: household_o_18_drifting
    steps: |
      1. go to kitchen
      2. grab coke from bar
      3. go to living_room, put coke on table_position_13
      4. grab [object_1] and set it down on [position_13]
    goals: ["On(coke, table_position_13)", "On(object_1, position_13)"]

  - id: household_o_19_drifting
    steps: |
      1. bring the chocolat to the top of the counter
      2. open fridge first, then move the milk from the bar into position 2 of the fridge
      3. go bak to the livng room
    goals: ["On(chocolate, counter_top)", "Open(fridge)", "On(milk, fridge_position_2)", "Near(living_room)"]

  - id: household_o_20_drifting_error
    errors: true
    steps: |
      1. go to the table, grab the nut and put it on the sofa
      2. then take the candy n put it on position 14 of the table
      3. go to kitchen
    goals: ["On(candy, table_position_14)", "Near(kitchen)"]

  - id: household_o_21_drifting
    steps: |
      1. Go to the bar
      2. Pick up the coke
      3. Go to the desk
      Sorry, that's wrong, the user wanted the tea. Restarting:
      1. go to the bar
      2. pick up the tea
      3. go to the table
      4. place the tea on position 15 of the table, i mean position 16
      5. go to the shelf
    goals: ["On(tea, table_position_16)", "Near(shelf)"]

  - id: household_o_22_drifting_error
    errors: true
    steps: |
      ok here's the plan
      1) go to the shelf and pick up object 3
      2) put it down on layer 2 position 2
      3) pick up object 6 and put it on position 25
      4) tell the user the blocks are sorted
    goals: ["On(object_3, position_22)", "On(object_6, position_25)"]

  - id: household_o_23_drifting_error
    errors: true
    steps: |
      Step 1: go to shelf
      Step 2: move the red block to position 34
      Step 3: move the green block over to position 15
      Step 4: go to the kitchen
    goals: ["On(object_2, position_15)", "Near(kitchen)"]

  - id: household_o_24_reasoning
    steps: |
      <think>
      The user wants a drink and a snack on the desk. The water is on position 2 of the bar in the
      kitchen. The potato chips are on position 6 of the table. The top of the desk is free.
      </think>
      1. Go to the bar.
      2. Pick up the water.
      3. Go to the desk.
      4. Place the water on top of the desk.
      5. Go to the table.
      6. Pick up the potato chips.
      7. Go to the desk.
      8. Place the potato chips on top of the desk.
    goals: ["On(water, desk_top)", "On(potato_chips, desk_top)"]

  - id: household_o_25_reasoning
    steps: |
      Analysis: The juice is inside the fridge, which is closed, so the fridge must be opened
      before the juice can be taken out.
      Plan: open the fridge, take the juice, put it in front of the milk on the bar, then return
      to the user in the living room.
      Final answer:
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the bar.
      5. Place the juice on bar front 4.
      6. Go to the living room.
    goals: ["Open(fridge)", "On(juice, bar_front_4)", "Near(living_room)"]

  - id: household_o_26_reasoning
    steps: |
      <think>
      The user says "put the drink in the fridge". The drinks are the coke, the water, the tea and
      the milk on the bar, and the juice, which is already in the fridge. I cannot tell which one
      is meant.
      </think>
      QUESTION: Which drink should I put in the fridge: the coke, the water, the tea or the milk?
    goals: []

  - id: household_o_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The user is hungry. I'll bring the bread to the desk and then get a sandwich
      from the kitchen.
      Answer:
      1. Go to the table.
      2. Pick up the bread.
      3. Go to the desk.
      4. Place the bread on top of the desk.
      5. Go to the kitchen.
      6. Pick up the sandwich.
      7. Go to the living room.
    goals: ["On(bread, desk_top)", "Near(living_room)"]

  - id: household_o_28_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants a glass of milk ready on the counter. The milk is on position 4 of the bar.
      I'll move it to the top of the counter and pour it.
      </think>
      Final answer:
      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the counter.
      4. Place the milk on top of the counter.
      5. Pour the milk into a cup.
      6. Go to the living room.
    goals: ["On(milk, counter_top)", "Near(living_room)"]
