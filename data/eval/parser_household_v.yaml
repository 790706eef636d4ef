scene: scenes/household_service.xml
lists:
  # ---------------------------------------------------------------- terse
  - id: household_v_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the table.
      4. Place it on position 8 of the table.
    goals: ["On(coke, table_position_8)"]
  - id: household_v_02_terse
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the table.
      5. Place it on position 9 of the table.
      6. Go to the kitchen.
    goals: ["Open(fridge)", "On(juice, table_position_9)", "Near(kitchen)"]
  - id: household_v_03_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 3.
      3. Place it on position 24.
      4. Pick up object 4.
      5. Place it on position 34.
    goals: ["On(object_3, position_24)", "On(object_4, position_34)"]
  - id: household_v_04_terse_error
    errors: true
    steps: |
      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the counter.
      4. Place it on the top of the counter.
      5. Pick up the banana.
    goals: ["On(milk, counter_top)"]
  - id: household_v_05_terse_error
    errors: true
    steps: |
      1. Go to the shelf.
      2. Pick up object 2.
      3. Place it on position 24.
      4. Go to the table.
      5. Pick up the candy.
      6. Go to the shelf.
      7. Place it on position 3.
    goals: ["On(object_2, position_24)"]
  - id: household_v_06_terse
    steps: |
      1. Go to the table.
      2. Pick up the box of cookies.
      3. Go to the desk.
      4. Place it on the top of the desk.
      5. Go to the table.
      6. Pick up the cookie.
    goals: ["On(cookie_box, desk_top)", "Holding(cookie)"]
  # ---------------------------------------------------------------- chatty
  - id: household_v_07_chatty
    steps: |
      Sure! Here's how the robot can bring you a drink:

      1. Go to the kitchen. (The drinks are on the bar there.)
      2. Go to the bar.
      3. Pick up the water. (It's on position 2 of the bar.)
      4. Go to the living room.
      5. Go to the desk.
      6. Place it on the top of the desk. (So it's within reach while you work.)

      Enjoy your drink!
    goals: ["On(water, desk_top)"]
  - id: household_v_08_chatty
    steps: |
      Here's the plan:

      1. Go to the bar.
      2. Pick up the tea.
      3. Go to the table.
      4. Place it on position 10 of the table.
      5. Go to the bar.
      6. Pick up the milk.
      7. Go to the table.
      8. Place it on position 11 of the table.

      Correction: step 4 should be "Place it on position 12 of the table."

      That should be everything!
    goals: ["On(tea, table_position_12)", "On(milk, table_position_11)"]
  - id: household_v_09_chatty
    steps: |
      I'd be glad to help! There are two red blocks on the shelf, one on layer 1 and one on
      layer 3, so I'm not sure which one you mean.

      QUESTION: Should I bring the red block from layer 1 or the one from layer 3?
    goals: []
  - id: household_v_10_chatty_error
    errors: true
    steps: |
      Okay! Here's what I'd do:

      1. Go to the kitchen.
      2. Go to the fridge.
      3. Open the fridge. (The juice is inside.)
      4. Pick up the juice.
      5. Go to the table.
      6. Place it on position 8 of the table.
      7. Tell the user that the juice is ready. (So they know where to find it.)

      Cheers!
    goals: ["Open(fridge)", "On(juice, table_position_8)"]
  - id: household_v_11_chatty_error
    errors: true
    steps: |
      Sure, let's tidy up the snacks!

      1. Go to the table.
      2. Pick up the potato chips. (They're on position 6.)
      3. Go to the kitchen.
      4. Go to the counter.
      5. Place them on the top of the counter. (They belong with the other food.)
      6. Go to the living room.
      7. Go to the table.
      8. Pick up the chocolate.
      9. Go to the cupboard.
      10. Place it in the cupboard.

      All done, the snacks are put away!
    goals: ["On(potato_chips, counter_top)"]
  - id: household_v_12_chatty
    steps: |
      No problem! The robot will fetch the nut and the candy for you:

      1. Go to the table.
      2. Pick up the nut.
      3. Go to the desk.
      4. Place it on the top of the desk.
      5. Go to the table.
      6. Pick up the candy.
      7. Go to the desk.
      8. Place it on the top of the desk.
      9. Go to the living room. (So it's ready for your next request.)

      Let me know if you need anything else!
    goals: ["On(nut, desk_top)", "On(candy, desk_top)", "Near(living_room)"]
  # ---------------------------------------------------------------- markdown
  - id: household_v_13_markdown
    steps: |
      ### Task: put the blue blocks on the table

      **Steps:**
      1. **Go to** the shelf.
      2. **Pick up** the blue block on layer 2.
      3. **Go to** the table.
      4. **Place** it on **position 13 of the table**.
      5. **Go to** the shelf.
      6. **Pick up** the blue block on layer 3.
      7. **Go to** the table.
      8. **Place** it on **position 14 of the table**.
    goals: ["On(object_3, table_position_13)", "On(object_6, table_position_14)"]
  - id: household_v_14_markdown
    steps: |
      | # | Step                                  |
      |---|---------------------------------------|
      | 1 | Go to the kitchen                     |
      | 2 | Go to the fridge                      |
      | 3 | Open the fridge                       |
      | 4 | Go to the bar                         |
      | 5 | Pick up the milk                      |
      | 6 | Go to the fridge                      |
      | 7 | Place it on position 2 of the fridge  |
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]
  - id: household_v_15_markdown_error
    errors: true
    steps: |
      ```json
      [
        "1. Go to the table.",
        "2. Pick up the bread.",
        "3. Go to the bar.",
        "4. Place it on the front of the bar.",
        "5. Pick up the tea.",
        "6. Go to the counter.",
        "7. Place it on the top of the counter."
      ]
      ```
    goals: ["On(tea, counter_top)"]
  - id: household_v_16_markdown_error
    errors: true
    steps: |
      ## Plan

      - **Kitchen**
        1. Go to the bar.
        2. Pick up the coke.
        3. Go to the counter.
        4. Place it on the top of the counter.
      - **Living room**
        5. Go to the desk.
        6. Pick up the laptop.
    goals: ["On(coke, counter_top)"]
  - id: household_v_17_markdown
    steps: |
      Here's the plan:

      ```
      1. Go to the shelf.
      2. Pick up object 1.
      3. Go to the bar.
      4. Place it on front of position 3 of the bar.
      5. Go to the kitchen.
      ```
    goals: ["On(object_1, bar_front_3)", "Near(kitchen)"]
  # ---------------------------------------------------------------- drifting
  - id: household_v_18_drifting
    steps: |
      1. go to [bar]
      2. grab [coke] -> bring it to table_position_10
      3. then fetch the water and set it down on table_position_11
    goals: ["On(coke, table_position_10)", "On(water, table_position_11)"]
  - id: household_v_19_drifting
    steps: |
      1. move the chocolate from the table to top of the desk
      2. move the cooky from position 3 of the table to top of the desk too
      3. go back to the kitchn
    goals: ["On(chocolate, desk_top)", "On(cookie, desk_top)", "Near(kitchen)"]
  - id: household_v_20_drifting_error
    errors: true
    steps: |
      1. go to fridge, open it
      2. go to the bar, take the milk, put it in the fridge on position 1 - no wait, position 1 has the juice. position 2
      3. grab the yogurt as well
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]
  - id: household_v_21_drifting_error
    errors: true
    steps: |
      ok here's the steps
      1) go to the shelf and pick the green block (object_2), put it in the free slot between the blue block and the yellow block on layer 2
      2) wipe the table
      3) take the nut to the bar and put it on the front of position 4 of the bar
    goals: ["On(object_2, position_22)", "On(nut, bar_front_4)"]
  - id: household_v_22_drifting
    steps: |
      1. go to the table
      2. pick up the bread
      3. go to the kitch

      wait, let me redo this properly:

      1. Go to the table.
      2. Pick up the bread.
      3. Go to the counter.
      4. Place it on top of the counter. ✅
      5. Go to the table.
      6. Pick up the potato chips.
      7. Go to the counter.
      8. Place them next to the bread on top of the counter. ✅
    goals: ["On(bread, counter_top)", "On(potato_chips, counter_top)"]
  - id: household_v_23_drifting_error
    errors: true
    steps: |
      Step 1 - Go to shelf.
      Step 2 - pick up obj 5 then drop it at position 25
      Step 3 - then grab the block from layer 2 as well
    goals: ["On(object_5, position_25)"]
  # ---------------------------------------------------------------- reasoning
  - id: household_v_24_reasoning
    steps: |
      <think>
      The user wants something cold and orange to drink at the desk. The drinks on the bar are the
      coke, the water, the tea and the milk; the juice is in the fridge and it is orange. The fridge
      is closed, so I have to open it first.
      </think>

      1. Go to the kitchen.
      2. Go to the fridge.
      3. Open the fridge.
      4. Pick up the orange juice.
      5. Go to the living room.
      6. Go to the desk.
      7. Place it on the top of the desk.
    goals: ["Open(fridge)", "On(juice, desk_top)"]
  - id: household_v_25_reasoning
    steps: |
      Reasoning: The user asked me to "bring the box". The map has a brown box on position 5 of
      the bar and a blue box of cookies on position 7 of the table. It could be either one, and
      guessing wrong would waste a trip to the kitchen.

      Answer:
      QUESTION: Do you mean the brown box on the bar or the box of cookies on the table?
    goals: []
  - id: household_v_26_reasoning
    steps: |
      Analysis: The user wants the red block from layer 3 moved to the desk, and the robot should
      wait in the kitchen afterwards.

      Plan: go to the shelf, take the red block on layer 3 (object 5), bring it to the top of the
      desk, then go to the kitchen.

      Final answer:
      1. Go to the shelf.
      2. Pick up the red block on layer 3.
      3. Go to the desk.
      4. Place it on the top of the desk.
      5. Go to the kitchen.
    goals: ["On(object_5, desk_top)", "Near(kitchen)"]
  - id: household_v_27_reasoning_error
    errors: true
    steps: |
      <think>
      The snacks should go to the kitchen. The chocolate can go on the counter, and the cookie
      belongs in the pantry with the other sweets.
      </think>

      Final answer:
      1. Go to the table.
      2. Pick up the chocolate.
      3. Go to the counter.
      4. Place it on the top of the counter.
      5. Go to the table.
      6. Pick up the cookie.
      7. Go to the pantry.
      8. Place it in the pantry.
    goals: ["On(chocolate, counter_top)"]
  - id: household_v_28_reasoning_error
    errors: true
    steps: |
      Reasoning: The box on position 5 of the bar is in the way of the milk, so it moves to the
      front of the bar first. Then the milk goes to the table, and the robot waits there until the
      user has taken it.

      Answer:
      1. Go to the bar.
      2. Pick up the box.
      3. Place it on front of position 5 of the bar.
      4. Pick up the milk.
      5. Go to the table.
      6. Place it on position 15 of the table.
      7. Wait until the user takes the milk.
    goals: ["On(box, bar_front_5)", "On(milk, table_position_15)"]
