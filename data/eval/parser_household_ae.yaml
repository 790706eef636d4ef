scene: scenes/household_service.xml
lists:
  # ---------------- terse ----------------
  - id: household_ae_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the table.
      4. Place the coke on position 8 of the table.
    goals: ["On(coke, table_position_8)"]
  - id: household_ae_02_terse
    steps: |
      1. Go to the table.
      2. Pick up the chocolate.
      3. Go to the desk.
      4. Place the chocolate on the top of the desk.
      5. Go to the kitchen.
    goals: ["On(chocolate, desk_top)", "Near(kitchen)"]
  - id: household_ae_03_terse
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the table.
      5. Place the juice on position 9 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_9)"]
  - id: household_ae_04_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 3.
      3. Place object 3 on position 22.
      4. Pick up object 4.
    goals: ["On(object_3, position_22)", "Holding(object_4)"]
  - id: household_ae_05_terse_error
    errors: true
    steps: |
      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the counter.
      4. Place the milk on the top of the counter.
      5. Go to the bar.
      6. Pick up the beer.
    goals: ["On(milk, counter_top)"]
  - id: household_ae_06_terse_error
    errors: true
    steps: |
      1. Go to the table.
      2. Pick up the bread.
      3. Go to the kitchen.
      4. Place the bread on the top of the counter.
      5. Go to the table.
      6. Pick up the candy.
      7. Place the candy on position 20 of the table.
    goals: ["On(bread, counter_top)"]
  # ---------------- chatty ----------------
  - id: household_ae_07_chatty
    steps: |
      Sure! Here's how the robot can bring you a drink:

      1. Go to the bar. (The drinks are kept there.)
      2. Pick up the water.
      3. Go to the living room.
      4. Place the water on position 10 of the table. (Right in front of you.)

      Enjoy your drink! Let me know if you need anything else.
    goals: ["On(water, table_position_10)"]
  - id: household_ae_08_chatty
    steps: |
      No problem, I'll tidy some snacks onto the desk.

      1. Go to the table.
      2. Pick up the cookie. (on position 3 of the table)
      3. Go to the desk.
      4. Place the cookie on the top of the desk.
      5. Go to the table.
      6. Pick up the nut.
      7. Go to the desk.
      8. Place the nut on the top of the desk.

      Correction: step 6 should be "Pick up the candy." and step 8 should be "Place the candy on the top of the desk."
    goals: ["On(cookie, desk_top)", "On(candy, desk_top)"]
  - id: household_ae_09_chatty
    steps: |
      Happy to help! I see two red blocks on the shelf, one on layer 1 and one on layer 3, so I'm not sure which one you mean.

      QUESTION: Should I bring the red block from layer 1 or the one from layer 3?
    goals: []
  - id: household_ae_10_chatty_error
    errors: true
    steps: |
      Sure, here is the plan:

      1. Go to the shelf.
      2. Pick up the yellow block. (on position 3 of layer 2)
      3. Place the yellow block on position 4 of layer 1.
      4. Pick up the blue block. (you can take it from the robot afterwards)

      That should do it!
    goals: ["On(object_4, position_14)"]
  - id: household_ae_11_chatty_error
    errors: true
    steps: |
      Of course! Let me clean up the table for you.

      1. Go to the table.
      2. Pick up the potato chips. (the yellow bag on position 6)
      3. Wipe position 6 of the table. (there are crumbs under the bag)
      4. Go to the kitchen.
      5. Place the potato chips on the top of the counter.
      6. Go to the living room.

      The table is now clean and the chips are stored away. Have a nice evening!
    goals: ["On(potato_chips, counter_top)", "Near(living_room)"]
  - id: household_ae_12_chatty
    steps: |
      Here's what I'd do, nice and simple:

      1. Go to the shelf. (it's in the living room)
      2. Pick up object 2. (the green block)
      3. Place object 2 on position 31. (top layer, first position)
      4. Go to the kitchen.

      All set, the robot will wait for you in the kitchen!
    goals: ["On(object_2, position_31)", "Near(kitchen)"]
  # ---------------- markdown ----------------
  - id: household_ae_13_markdown
    steps: |
      ## Steps

      1. **Go to** the bar.
      2. **Pick up** the tea.
      3. **Go to** the table.
      4. **Place** the tea on **position 12 of the table**.
    goals: ["On(tea, table_position_12)"]
  - id: household_ae_14_markdown
    steps: |
      ### Plan

      | # | Step |
      |---|------|
      | 1 | Go to the fridge. |
      | 2 | Open the fridge. |
      | 3 | Pick up the juice. |
      | 4 | Go to the bar. |
      | 5 | Place the juice on the front of position 2 of the bar. |
    goals: ["Open(fridge)", "On(juice, bar_front_2)"]
  - id: household_ae_15_markdown
    steps: |
      ```json
      ["Go to the bar.", "Pick up the milk.", "Go to the fridge.", "Open the fridge.", "Place the milk on position 2 of the fridge."]
      ```
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]
  - id: household_ae_16_markdown_error
    errors: true
    steps: |
      ### Plan

      - **Living room**
        1. Go to the table.
        2. Pick up the candy.
        3. Place the candy on position 14 of the table.
      - **Kitchen**
        4. Go to the kitchen.
        5. Pick up the banana.
    goals: ["On(candy, table_position_14)"]
  - id: household_ae_17_markdown_error
    errors: true
    steps: |
      ```
      1. Go to the shelf.
      2. Pick up the green block.
      3. Place the green block on position 3.
      4. Go to the table.
      5. Pick up the box of cookies.
      6. Place the box of cookies on position 15 of the table.
      ```
    goals: ["On(cookie_box, table_position_15)"]
  # ---------------- drifting ----------------
  - id: household_ae_18_drifting
    steps: |
      1. go to bar
      2. grab coke
      3. go to living_room
      4. drop coke on table_position_16
    goals: ["On(coke, table_position_16)"]
  - id: household_ae_19_drifting
    steps: |
      1. Go to the shelf [shelf] and take the red block from position 1 of layer 1 [position_11].
      2. Set it down on position 3 of layer 1 [position_13].
      3. Move the blue block from position 5 of layer 3 to position 4 of layer 3.
    goals: ["On(object_1, position_13)", "On(object_6, position_34)"]
  - id: household_ae_20_drifting_error
    errors: true
    steps: |
      1. go to the kitchn
      2. pik up the watter
      3. pour the water into a glass
      4. go to the table and put the water on positon 17 of the table, sorry, position 18 of the table
    goals: ["On(water, table_position_18)"]
  - id: household_ae_21_drifting
    steps: |
      1. Go to the table.
      2. Pick up the nut.
      Hmm wait, the fridge is closed, I have to open it first. Restart:
      1. Go to the fridge.
      2. Open the fridge.
      3. Go to the table.
      4. Pick up the nut.
      5. Go to the fridge.
      6. Put it in position 2 of the fridge.
      7. Go back to the living room.
    goals: ["Open(fridge)", "On(nut, fridge_position_2)", "Near(living_room)"]
  - id: household_ae_22_drifting_error
    errors: true
    steps: |
      1. go to the table, grab the cookie and bring it to the desk
      2. put it on the top of the desk
      3. now fetch the red block from the shelf
    goals: ["On(cookie, desk_top)"]
  - id: household_ae_23_drifting_error
    errors: true
    steps: |
      1. Go to the bar, pick up [milk].
      2. Carry the milk to the living room and set it down on the sofa.
      3. then go to the kitchen, take [box] from bar_position_5 and drop it on bar_front_5
    goals: ["On(box, bar_front_5)"]
  # ---------------- reasoning ----------------
  - id: household_ae_24_reasoning
    steps: |
      <think>
      The user wants a drink next to the snacks on the table. Draft:
      1. Go to the bar.
      2. Pick up the coke.
      But the user said they don't like fizzy drinks, so tea is better. The tea is on position 3 of the bar. Free table positions start at 8.
      </think>
      1. Go to the bar.
      2. Pick up the tea.
      3. Go to the table.
      4. Place the tea on position 8 of the table.
    goals: ["On(tea, table_position_8)"]
  - id: household_ae_25_reasoning
    steps: |
      Analysis: The yellow block is on position 3 of layer 2. The user wants it on the desk, and then wants the robot to wait in the kitchen.

      Plan: shelf, then desk, then kitchen.

      Final answer:
      1. Go to the shelf.
      2. Pick up the yellow block.
      3. Go to the desk.
      4. Place the yellow block on the top of the desk.
      5. Go to the kitchen.
    goals: ["On(object_4, desk_top)", "Near(kitchen)"]
  - id: household_ae_26_reasoning
    steps: |
      <think>
      "Bring me something to drink." There are coke, water, tea and milk on the bar and juice in the fridge. The user did not say which one, and I should not guess.
      </think>
      Answer:
      QUESTION: Which drink would you like: the coke, the water, the tea, the milk or the juice?
    goals: []
  - id: household_ae_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The user wants warm milk on the desk. The milk is on position 4 of the bar in the kitchen. The desk is in the living room.

      Final answer:
      1. Go to the bar.
      2. Pick up the milk.
      3. Heat the milk.
      4. Go to the desk.
      5. Place the milk on the top of the desk.
    goals: ["On(milk, desk_top)"]
  - id: household_ae_28_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants the cookie and the apple on the kitchen counter. The cookie is on position 3 of the table.
      </think>
      Plan: the cookie first, then the apple.

      Final answer:
      1. Go to the table.
      2. Pick up the cookie.
      3. Go to the counter.
      4. Place the cookie on the top of the counter.
      5. Pick up the apple.
    goals: ["On(cookie, counter_top)"]
