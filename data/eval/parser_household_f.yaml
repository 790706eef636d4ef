scene: scenes/household_service.xml
lists:
  - id: household_f_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the table.
      4. Place it on position 8 of the table.
    goals: ["On(coke, table_position_8)"]

  - id: household_f_02_chatty
    steps: |
      Sure! To get the juice out of the fridge:
      1. Go to the fridge.
      2. Open the fridge. (It's closed right now.)
      3. Pick up the juice.
      4. Go to the counter.
      5. Place it on top of the counter.
      Enjoy your juice!
    goals: ["Open(fridge)", "On(juice, counter_top)"]

  - id: household_f_03_markdown
    steps: |
      | Step | Action |
      |------|--------|
      | 1 | Go to the table |
      | 2 | Pick up the potato chips |
      | 3 | Go to the desk |
      | 4 | Place the chips on top of the desk |
    goals: ["On(potato_chips, desk_top)"]

  - id: household_f_04_drifting
    steps: |
      <think>
      Milk belongs in the fridge. The fridge is closed, so open it first while the hand is empty.
      Position 1 of the fridge has the juice, so use position 2.
      </think>
      1. Open the fridge.
      2. Go to the bar; take the milk from position 4 of the bar.
      3. Carry it to the fridge and put it down on position 2 of the fridge.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_f_05_terse_error
    steps: |
      1. Go to the shelf.
      2. Pick up the red block.
      3. Place it on position 4 of layer 1.
      4. Pick up the green block.
      5. Place it on position 5 of layer 1.
    goals: ["On(object_2, position_15)"]
    errors: true

  - id: household_f_06_chatty
    steps: |
      Here's a plan to move the drinks over to the kitchen counter:
      1. Go to the bar.
      2. Pick up the water.
      3. Go to the counter.
      4. Place it on top of the counter.
      5. Go to the bar.
      6. Pick up the tea.
      7. Go to the counter.
      8. Place it on top of the counter too. (Both drinks will then be together.)
      9. Go to the table.
      Let me know if you'd like anything else!
    goals: ["On(water, counter_top)", "On(tea, counter_top)", "Near(table)"]

  - id: household_f_07_markdown_error
    steps: |
      **Plan**
      - Go to the table.
      - Pick up the apple.
      - Place it on position 1 of layer 3.
      - Pick up the candy.
      - Place it on position 3 of layer 3.
    goals: ["On(candy, position_33)"]
    errors: true

  - id: household_f_08_drifting
    steps: |
      1. Go to the table.
      2. Grab the box of cookies from position 7 of the table and set it down on position 1 of layer 2.
      3. Get the nut; drop it off on position 9 of the table.
      Correction: step 2 should be position 2 of layer 2, since position 1 of layer 2 holds the blue block.
      2. Grab the box of cookies from position 7 of the table and set it down on position 2 of layer 2.
    goals: ["On(cookie_box, position_22)", "On(nut, table_position_9)"]

  - id: household_f_09_terse
    steps: |
      1. Go to the table.
      2. Pick up the cookie.
      3. Go to the bar.
      4. Place it on front of position 2 of the bar.
      5. Pick up the tea.
      6. Place it on front of position 3 of the bar.
    goals: ["On(cookie, bar_front_2)", "On(tea, bar_front_3)"]

  - id: household_f_10_chatty_error
    steps: |
      Sure, let's get you some warm milk.
      1. Go to the bar.
      2. Pick up the milk.
      3. Heat the milk for a minute. (Warm milk helps you sleep.)
      4. Go to the table.
      5. Place it on position 10 of the table.
      Sleep well!
    goals: ["On(milk, table_position_10)"]
    errors: true

  - id: household_f_11_markdown
    steps: |
      ```json
      ["Go to the kitchen", "Open the fridge", "Pick up the juice", "Go to the living room", "Place the juice on position 12 of the table"]
      ```
    goals: ["Open(fridge)", "On(juice, table_position_12)"]

  - id: household_f_12_drifting_error
    steps: |
      Plan: put the candy on the desk, then go and wait in the hallway.
      1. Grab the candy (candy) from position 5 of the table; deposit it on top of the desk.
      2. Then go to the hallway.
    goals: ["On(candy, desk_top)"]
    errors: true

  - id: household_f_13_terse
    steps: |
      1. Go to the shelf.
      2. Pick up the yellow block.
      3. Place it on the first position of layer 3.
      4. Pick up the green block.
      5. Place it on the top layer.
    goals: ["On(object_4, position_31)", "On(object_2, layer_3)"]

  - id: household_f_14_chatty
    steps: |
      No problem! Here's how to tidy the bread away:
      1. Go to the table.
      2. Pick up the bread, please.
      3. Go to the kitchen.
      4. Place the bread on top of the counter for me.
      That's everything - the bread will be on the kitchen counter.
    goals: ["On(bread, counter_top)"]

  - id: household_f_15_markdown_error
    steps: |
      ## Steps
      1. **Go to** the shelf
      2. **Pick up** the blue block
      3. **Place** it on position 3 of layer 1
      4. **Pick up** the yellow block
      5. **Place** it on position 4 of layer 3
    goals: ["On(object_4, position_34)"]
    errors: true

  - id: household_f_16_drifting
    steps: |
      <think>Two drinks from the bar to the table: the coke and the water. Positions 8 and 9 of the table are free.</think>
      1. Go to the bar, pick up the coke and place it on position 8 of the table.
      2. Go back to the bar, grab the water then put it down on position 9 of the table.
    goals: ["On(coke, table_position_8)", "On(water, table_position_9)"]

  - id: household_f_17_terse_error
    steps: |
      1. Go to the table.
      2. Wipe position 8 of the table.
      3. Go to the bar.
      4. Pick up the tea.
      5. Go to the table.
      6. Place it on position 8 of the table.
    goals: ["On(tea, table_position_8)"]
    errors: true

  - id: household_f_18_chatty
    steps: |
      Sure thing. Here's the plan for keeping the box of cookies in the fridge:
      1. Go to the table.
      2. Pick up the box of cookies.
      3. Go to the fridge.
      4. Open the fridge. (It has to be open before anything goes in.)
      5. Place the box of cookies on position 2 of the fridge.
      6. Go to the living room.
      The cookies will stay fresh in the fridge.
    goals: ["Open(fridge)", "On(cookie_box, fridge_position_2)", "Near(living_room)"]

  - id: household_f_19_markdown
    steps: |
      ### Plan

      | # | Step |
      |---|------|
      | 1 | Go to the shelf |
      | 2 | Pick up the red block on position 2 of layer 3 |
      | 3 | Place the red block on position 5 of layer 1 |
      | 4 | Pick up the red block on position 1 of layer 1 |
      | 5 | Place the red block on position 4 of layer 2 |
    goals: ["On(object_5, position_15)", "On(object_1, position_24)"]

  - id: household_f_20_drifting_error
    steps: |
      Reasoning: the user wants a snack and the remote by the desk.
      1. Go to the table; grab the box of cookies (cookie_box) and carry it to the desk.
      2. Set the box down on top of the desk.
      3. Then fetch the remote control and drop it on top of the desk.
    goals: ["On(cookie_box, desk_top)"]
    errors: true

  - id: household_f_21_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 6.
      3. Place it on position 33.
      4. Pick up object 1.
      5. Place it on position 35.
    goals: ["On(object_6, position_33)", "On(object_1, position_35)"]

  - id: household_f_22_chatty_error
    steps: |
      Okay! Here's what I'd do:
      1. Go to the bar.
      2. Pick up the drink. (It's on the bar.)
      3. Go to the table.
      4. Place it on position 14 of the table.
      5. Pick up the candy.
      6. Place it on position 15 of the table.
      Hope that works for you!
    goals: ["On(candy, table_position_15)"]
    errors: true

  - id: household_f_23_markdown
    steps: |
      **Steps**
      1. Go to the kitchen.
      2. Pick up the box from position 5 of the bar.
      3. Place it on front of position 5 of the bar.
      4. Go to the counter.
    goals: ["On(box, bar_front_5)", "Near(counter)"]

  - id: household_f_24_drifting
    steps: |
      1. Go to the table and grab the nut.
      2. Go to the shelf and set it down on position 2 of layer 1.
      Wait - position 2 of layer 1 is taken by the green block. Instead:
      1. Go to the table and grab the nut.
      2. Go to the shelf and set it down on position 3 of layer 1.
    goals: ["On(nut, position_13)"]

  - id: household_f_25_terse_error
    steps: |
      1. Go to the table.
      2. Pick up the candy.
      3. Place it on position 18 of the table.
      4. Unwrap the chocolate.
    goals: ["On(candy, table_position_18)"]
    errors: true

  - id: household_f_26_chatty
    steps: |
      Great idea to gather the snacks! The robot will do this:
      1. Go to the table.
      2. Pick up the cookie, the nut and the candy, one at a time.
      3. Go to the desk.
      4. Place all of them on top of the desk. (The desk top has plenty of room for all three.)
      That's the whole plan.
    goals: ["On(cookie, desk_top)", "On(nut, desk_top)", "On(candy, desk_top)"]

  - id: household_f_27_markdown_error
    steps: |
      ```
      1. Go to the bar.
      2. Pick up the glass.
      3. Place it on front of position 4 of the bar.
      4. Pick up the milk.
      5. Place it on front of position 1 of the bar.
      ```
    goals: ["On(milk, bar_front_1)"]
    errors: true

  - id: household_f_28_drifting
    steps: |
      Plan: move the yellow block to the table and the blue block from layer 3 down to layer 2.
      1. Move the yellow block (object_4) from position 3 of layer 2 to position 16 of the table.
      2. Transfer the blue block from position 5 of layer 3 to position 5 of layer 2.
      Actually, the table is too far; keep the yellow block on the shelf instead:
      1. Move the yellow block (object_4) from position 3 of layer 2 to position 4 of layer 2.
      2. Transfer the blue block from position 5 of layer 3 to position 5 of layer 2.
    goals: ["On(object_4, position_24)", "On(object_6, position_25)"]
