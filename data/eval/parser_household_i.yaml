scene: scenes/household_service.xml
lists:
  - id: household_i_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the living room.
    goals: ["Holding(milk)", "Near(living_room)"]

  - id: household_i_02_chatty
    steps: |
      Sure! Here's how I'll get the juice to the table for you:

      1. Go to the fridge.
      2. Open the fridge. (The juice is kept inside.)
      3. Pick up the juice.
      4. Go to the table.
      5. Place the juice on position 8 of the table. (That spot is free.)

      Enjoy your juice!
    goals: ["Open(fridge)", "On(juice, table_position_8)"]

  - id: household_i_03_markdown
    steps: |
      ## Steps

      1. **Go to** the bar
      2. **Pick up** the coke
      3. **Go to** the desk
      4. **Place** the coke on the top of the desk
      5. **Go to** the bar
      6. **Pick up** the water
      7. **Go to** the desk
      8. **Place** the water on the top of the desk
    goals: ["On(coke, desk_top)", "On(water, desk_top)"]

  - id: household_i_04_drifting
    steps: |
      1. grab the chocolate off position 1 of the table
      2. carry it to the kitchen -> set it down on the counter
      3. back to the table, grab the bread; bring it over to the counter and set it down there too
    goals: ["On(chocolate, counter)", "On(bread, counter)"]

  - id: household_i_05_reasoning
    steps: |
      <think>
      User is at the desk and wants the potato chips and a tea. Chips: position 6 of the table, living room. Tea: position 3 of the bar, kitchen. The robot holds one thing at a time, so two trips. Chips first since the table is in the same room as the desk.
      </think>

      1. Go to the table.
      2. Pick up the potato chips.
      3. Go to the desk.
      4. Place the potato chips on the top of the desk.
      5. Go to the bar.
      6. Pick up the tea.
      7. Go to the desk.
      8. Place the tea on the top of the desk.
    goals: ["On(potato_chips, desk_top)", "On(tea, desk_top)"]

  - id: household_i_06_terse_error
    steps: |
      1. Go to the kitchen.
      2. Open the cupboard.
      3. Go to the bar.
      4. Pick up the tea.
      5. Go to the table.
      6. Place the tea on position 9 of the table.
    goals: ["On(tea, table_position_9)"]
    errors: true

  - id: household_i_07_chatty_error
    steps: |
      Here you go! I'll get you some milk:

      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the table.
      4. Pour some milk into a glass. [Careful not to spill.]
      5. Place the milk on position 10 of the table.

      Enjoy!
    goals: ["On(milk, table_position_10)"]
    errors: true

  - id: household_i_08_markdown
    steps: |
      ```json
      ["Go to the shelf", "Pick up the yellow block", "Place the yellow block on position 3 of layer 1"]
      ```
    goals: ["On(object_4, position_13)"]

  - id: household_i_09_drifting_error
    steps: |
      1. go to shelf, grab the red block
      2. bring it to the table, set it down on position 12 of the table
      3. grab the box of cookies -> go to the fridge -> open the fridge -> put the box of cookies inside the fridge
    goals: ["Open(fridge)", "On(cookie_box, fridge)"]
    errors: true

  - id: household_i_10_reasoning
    steps: |
      Analysis: The user wants the juice on position 5 of the bar. That position is taken by the box, so the box has to be moved first; front of position 5 of the bar is free and right next to it. The juice is in the fridge, which is closed, so the fridge must be opened before the juice can be picked up.

      Plan:
      1. Go to the bar.
      2. Pick up the box.
      3. Place the box on front of position 5 of the bar.
      4. Go to the fridge.
      5. Open the fridge.
      6. Pick up the juice.
      7. Go to the bar.
      8. Place the juice on position 5 of the bar.
    goals: ["On(box, bar_front_5)", "Open(fridge)", "On(juice, bar_position_5)"]

  - id: household_i_11_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 5.
      3. Place object 5 on position 3 of layer 3.
      4. Pick up object 6.
      5. Place object 6 on position 4 of layer 3.
    goals: ["On(object_5, position_33)", "On(object_6, position_34)"]

  - id: household_i_12_chatty
    steps: |
      No problem! I'll bring the tea over to the desk for you.

      1. Go to the kitchen.
      2. Go to the bar.
      3. Pick up the tea (it's on position 3 of the bar).
      4. Go to the living room.
      5. Go to the desk.
      6. Place the tea on the top of the desk.

      Hope that helps!
    goals: ["On(tea, desk_top)"]

  - id: household_i_13_markdown_error
    steps: |
      | Step | Instruction |
      |---|---|
      | 1 | Go to the bar |
      | 2 | Pick up the coke |
      | 3 | Go to the counter |
      | 4 | Place the coke on top of the counter |
      | 5 | Go to the bar |
      | 6 | Pick up the water |
      | 7 | Go to the counter |
      | 8 | Place the water on top of the counter |
      | 9 | Wipe down position 1 of the bar and position 2 of the bar |
      | 10 | Go to the living room |
    goals: ["On(coke, counter_top)", "On(water, counter_top)", "Near(living_room)"]
    errors: true

  - id: household_i_14_drifting
    steps: |
      1. go to the table
      2. move the cookie [cookie] from position 3 of the table to position 11 of the table
      3. move the nut [nut] over to position 12 of the table as well
    goals: ["On(cookie, table_position_11)", "On(nut, table_position_12)"]

  - id: household_i_15_reasoning_error
    steps: |
      <think>
      A blue block and the candy, both to the desk. There's a blue block on the shelf. The candy is on the table at position 5. The top of the desk is free space, so both can go there.
      </think>
      Final answer:
      1. Go to the shelf.
      2. Pick up the blue block.
      3. Go to the desk.
      4. Place the blue block on the top of the desk.
      5. Go to the table.
      6. Pick up the candy.
      7. Go to the desk.
      8. Place the candy on the top of the desk.
    goals: ["On(candy, desk_top)"]
    errors: true

  - id: household_i_16_terse
    steps: |
      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the fridge.
      4. Open the fridge.
      5. Place the milk on position 2 of the fridge.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_i_17_chatty_error
    steps: |
      Sure, I'll bring the cookie and the remote over to your desk!

      1. Go to the table.
      2. Pick up the cookie.
      3. Go to the desk.
      4. Place the cookie on the top of the desk.
      5. Go to the coffee table.
      6. Pick up the remote control.
      7. Go to the desk.
      8. Place the remote control on the top of the desk. (Right next to the cookie.)

      Have a nice break!
    goals: ["On(cookie, desk_top)"]
    errors: true

  - id: household_i_18_markdown
    steps: |
      **Moving the box of cookies to the shelf**

      ```
      1. Go to the table
      2. Pick up the box of cookies
      3. Go to the shelf
      4. Place the box of cookies on position 2 of layer 2
      ```
    goals: ["On(cookie_box, position_22)"]

  - id: household_i_19_drifting_error
    steps: |
      1. go to the bar; grab the water -> bring it to the table and set it down on position 8 of the table
      2. shake the box of cookies to check it isn't empty, then grab the chocolate and drop it on top of the desk
    goals: ["On(water, table_position_8)", "On(chocolate, desk_top)"]
    errors: true

  - id: household_i_20_reasoning
    steps: |
      Plan: Three snacks go from the living-room table to the kitchen counter: the candy (position 5 of the table), the nut (position 4) and the cookie (position 3). The top of the counter is free space, so all three fit there. The robot carries one at a time, so that is three round trips.

      1. Go to the table.
      2. Pick up the candy.
      3. Go to the counter.
      4. Place the candy on the top of the counter.
      5. Go to the table.
      6. Pick up the nut.
      7. Go to the counter.
      8. Place the nut on the top of the counter.
      9. Go to the table.
      10. Pick up the cookie.
      11. Go to the counter.
      12. Place the cookie on the top of the counter.
    goals: ["On(candy, counter_top)", "On(nut, counter_top)", "On(cookie, counter_top)"]

  - id: household_i_21_terse_error
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Close the fridge.
      5. Go to the table.
      6. Place the juice on position 15 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_15)"]
    errors: true

  - id: household_i_22_chatty
    steps: |
      Okay! Here's what I'll do:

      1. Go to the table.
      2. Pick up the box of cookies.
      3. Go to the counter.
      4. Place the box of cookies on the top of the counter.
      5. Go back to the living room. [I'll wait there in case you need anything else.]
    goals: ["On(cookie_box, counter_top)", "Near(living_room)"]

  - id: household_i_23_markdown_error
    steps: |
      ## Plan

      1. **Kitchen**
         - Go to the counter.
         - Pick up the glass.
         - Place the glass on front of position 3 of the bar.
      2. **Living room**
         - Go to the table.
         - Pick up the bread.
         - Go to the counter.
         - Place the bread on the top of the counter.
    goals: ["On(bread, counter_top)"]
    errors: true

  - id: household_i_24_drifting
    steps: |
      1. go to fridge
      2. open it
      3. grab the orange juice
      4. go to the table
      5. drop it on position 2 of the table
      Correction: step 5 should be position 16 of the table - position 2 is taken by the bread.
    goals: ["Open(fridge)", "On(juice, table_position_16)"]

  - id: household_i_25_reasoning_error
    steps: |
      Reasoning: The user says the kitchen is dark and wants the water brought to them in the living room. The water is on position 2 of the bar in the kitchen. Turning the light on first makes the pickup safer.

      Final answer:
      1. Go to the kitchen.
      2. Switch on the kitchen light.
      3. Go to the bar.
      4. Pick up the water.
      5. Go to the living room.
    goals: ["Holding(water)", "Near(living_room)"]
    errors: true

  - id: household_i_26_terse
    steps: |
      1. Go to the table.
      2. Pick up the bread.
      3. Go to the shelf.
      4. Place the bread on position 2 of layer 2.
      5. Go to the table.
      6. Pick up the cookie.
      7. Go to the shelf.
      8. Place the cookie on position 4 of layer 2.
    goals: ["On(bread, position_22)", "On(cookie, position_24)"]

  - id: household_i_27_chatty_error
    steps: |
      Of course! Here's the plan:

      1. Go to the shelf.
      2. Pick up the green block.
      3. Place the green block on position 1 of layer 3.
      4. Pick up the block on layer 3. [The one you mentioned earlier.]
      5. Place it on position 3 of layer 1.

      Let me know if you'd like the other blocks rearranged too!
    goals: ["On(object_2, position_31)"]
    errors: true

  - id: household_i_28_markdown
    steps: |
      ### Swap the juice and the coke

      | # | Step |
      |---|------|
      | 1 | Go to the fridge |
      | 2 | Open the fridge |
      | 3 | Pick up the juice |
      | 4 | Go to the bar |
      | 5 | Place the juice on front of position 2 of the bar |
      | 6 | Pick up the coke |
      | 7 | Go to the fridge |
      | 8 | Place the coke on position 1 of the fridge |
    goals: ["Open(fridge)", "On(juice, bar_front_2)", "On(coke, fridge_position_1)"]
