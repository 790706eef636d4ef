scene: scenes/household_service.xml
lists:
  - id: household_s_01_terse
    steps: |
      1. Go to the kitchen.
      2. Pick up the coke.
      3. Go to the living room.
      4. Place it on position 8 of the table.
    goals: ["On(coke, table_position_8)"]

  - id: household_s_02_terse
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the table.
      5. Place it on position 9 of the table.
      6. Go to the living room.
    goals: ["Open(fridge)", "On(juice, table_position_9)", "Near(living_room)"]

  - id: household_s_03_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 2.
      3. Place it on position 13.
      4. Pick up object 4.
      5. Place it on position 24.
      6. Go to the kitchen.
    goals: ["On(object_2, position_13)", "On(object_4, position_24)", "Near(kitchen)"]

  - id: household_s_04_terse_error
    errors: true
    steps: |
      1. Go to the shelf.
      2. Pick up the green block.
      3. Go to the desk.
      4. Place it on the top of the desk.
      5. Pick up the lamp.
    goals: ["On(object_2, desk_top)"]

  - id: household_s_05_terse_error
    errors: true
    steps: |
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the milk.
      4. Place it on position 2 of the fridge.
      5. Close the fridge.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_s_06_terse
    steps: |
      1. Go to the table.
      2. Pick up the bread.
      3. Go to the counter.
      4. Place it on the top of the counter.
      5. Go to the table.
      6. Pick up the cookie.
      7. Go to the desk.
      8. Place it on the top of the desk.
      9. Go to the living room.
    goals: ["On(bread, counter_top)", "On(cookie, desk_top)", "Near(living_room)"]

  - id: household_s_07_chatty
    steps: |
      Of course! Here's how the robot can bring you a drink and a snack:

      1. Go to the bar. (It's in the kitchen.)
      2. Pick up the water.
      3. Go to the table.
      4. Place it on position 10 of the table. (Right next to you.)
      5. Pick up the potato chips.
      6. Place them on position 11 of the table.

      Enjoy your snack!
    goals: ["On(water, table_position_10)", "On(potato_chips, table_position_11)"]

  - id: household_s_08_chatty
    steps: |
      Sure thing! Here are the steps:

      1. Go to the table.
      2. Pick up the candy. (The red one on position 5.)
      3. Go to the desk.
      4. Place it on the top of the desk.
      5. Go to the table.
      6. Pick up the nut.
      7. Go to the desk.
      8. Place it on the top of the desk.

      Correction: step 6 should be "Pick up the chocolate." The nut is not a sweet.

      Let me know if you want anything else!
    goals: ["On(candy, desk_top)", "On(chocolate, desk_top)"]

  - id: household_s_09_chatty
    steps: |
      Happy to help! I see two red blocks on the shelf, one on position 1 of layer 1 and one on position 2 of layer 3, so I'm not sure which one you want.

      QUESTION: Which red block should I bring to the desk: the one on position 1 of layer 1 or the one on position 2 of layer 3?
    goals: []

  - id: household_s_10_chatty_error
    errors: true
    steps: |
      Alright, here's the plan to tidy up the drinks:

      1. Go to the bar.
      2. Pick up the tea. (The green bottle on position 3 of the bar.)
      3. Place it on the front of position 3 of the bar.
      4. Go to the pantry. (To check for more drinks.)
      5. Pick up the coke.
      6. Go to the living room.
      7. Place it on position 12 of the table.

      That should do it!
    goals: ["On(tea, bar_front_3)", "On(coke, table_position_12)"]

  - id: household_s_11_chatty_error
    errors: true
    steps: |
      No problem! Let me sort the blocks for you:

      1. Go to the shelf.
      2. Pick up the yellow block. (From position 3 of layer 2.)
      3. Place it on position 4 of layer 1.
      4. Move the blue block to position 5 of layer 1. (So the blues are together.)
      5. Push the brown box to the side of the bar. (It's in the way.)
      6. Go to the kitchen.

      Let me know if you want the red ones sorted too!
    goals: ["On(object_4, position_14)", "Near(kitchen)"]

  - id: household_s_12_chatty
    steps: |
      Sure! To put the milk away in the fridge:

      1. Go to the fridge.
      2. Open the fridge. (The door opens outward.)
      3. Go to the bar.
      4. Pick up the milk. (It's on position 4 of the bar.)
      5. Go to the fridge.
      6. Place it in the fridge.

      Correction: step 6 should be "Place it on position 2 of the fridge."

      Done! The milk will stay cold now.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_s_13_markdown
    steps: |
      # Plan: snacks to the desk

      **Steps:**
      1. **Go to** the table.
      2. **Pick up** the box of cookies.
      3. **Go to** the desk.
      4. **Place** it on the **top of the desk**.
      5. **Go to** the table.
      6. **Pick up** the cookie.
      7. **Go to** the desk.
      8. **Place** it on the **top of the desk**.
    goals: ["On(cookie_box, desk_top)", "On(cookie, desk_top)"]

  - id: household_s_14_markdown
    steps: |
      ## Steps

      | # | Action | Target |
      |---|--------|--------------------|
      | 1 | Go to | fridge |
      | 2 | Open | fridge |
      | 3 | Pick up | juice |
      | 4 | Go to | counter |
      | 5 | Place | top of the counter |
      | 6 | Go to | living room |
    goals: ["Open(fridge)", "On(juice, counter_top)", "Near(living_room)"]

  - id: household_s_15_markdown_error
    errors: true
    steps: |
      ```json
      [
        "Go to the bar.",
        "Pick up the water.",
        "Go to the table.",
        "Place it on position 13 of the table.",
        "Pick up the lemonade.",
        "Place the lemonade on position 14 of the table.",
        "Pick up the candy.",
        "Place it on position 15 of the table."
      ]
      ```
    goals: ["On(water, table_position_13)", "On(candy, table_position_15)"]

  - id: household_s_16_markdown
    steps: |
      ### Tidy the shelf

      - **Layer 1**
        - Go to the shelf.
        - Pick up the green block.
        - Place it on position 5 of layer 1.
      - **Layer 3**
        - Pick up object 6.
        - Place it on position 4 of layer 3.
      - **Finish**
        - Go to the kitchen.
    goals: ["On(object_2, position_15)", "On(object_6, position_34)", "Near(kitchen)"]

  - id: household_s_17_markdown_error
    errors: true
    steps: |
      Here are the steps:

      ```
      1. Go to the bar.
      2. Pick up the brown box.
      3. Go to the counter.
      4. Place it on the top of the counter.
      5. Pour the milk into a glass.
      6. Go to the dining room.
      ```
    goals: ["On(box, counter_top)"]

  - id: household_s_18_drifting
    steps: |
      1. go to [bar]
      2. pick [coke]
      3. go to [table]
      4. place [coke] on [table_position_8]
      5. go_to living_room
    goals: ["On(coke, table_position_8)", "Near(living_room)"]

  - id: household_s_19_drifting
    steps: |
      1. grab the tea from the bar, carry it to the desk and set it down on the top of the desk
      2. fetch the milk as well -> top of the desk
      3. go back to the living room
    goals: ["On(tea, desk_top)", "On(milk, desk_top)", "Near(living_room)"]

  - id: household_s_20_drifting_error
    errors: true
    steps: |
      1. go to teh shelf
      2. move the red block to positon 4 of layer 2
      3. take the yelow block, put it on position 5 of layer 2
      4. go to kitchn
    goals: ["On(object_4, position_25)", "Near(kitchen)"]

  - id: household_s_21_drifting_error
    errors: true
    steps: |
      1. go to the table
      2. pick the chocolate
      wait no, start again:
      1. Go to the table.
      2. Take the chocolate.
      3. Go to the bar and put it down in front of the milk (front of position 4 of the bar).
      4. Pick up the apple too and bring it to the table.
    goals: ["On(chocolate, bar_front_4)"]

  - id: household_s_22_drifting
    steps: |
      ok plan:
      1) head to the shelf
      2) the green block and the yellow block, move both up to layer 3 - green one on position 1 of layer 3, yellow one on position 3 of layer 3
      3) then grab object 3 & drop it at position 22
      4) done, go back to living room
    goals: ["On(object_2, position_31)", "On(object_4, position_33)", "On(object_3, position_22)", "Near(living_room)"]

  - id: household_s_23_drifting_error
    errors: true
    steps: |
      Step 1 - go kitchen
      Step 2 - open fridge
      Step 3 - take out the juice and put it on top of the counter
      Step 4 - wipe the counter
      Step 5 - take the milk to the pantry shelf
      Step 6 - go to living room
    goals: ["Open(fridge)", "On(juice, counter_top)", "Near(living_room)"]

  - id: household_s_24_reasoning
    steps: |
      <think>
      The user wants a cold drink brought to the table. The juice is in the fridge, which is closed, so it has to be opened first. Table positions 1 to 7 are taken; position 8 of the table is free.
      </think>
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the table.
      5. Place it on position 8 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_8)"]

  - id: household_s_25_reasoning
    steps: |
      Analysis: Layer 1 holds the red block on position 1 of layer 1 and the green block on position 2 of layer 1. Both should go to the top of the desk.

      Plan: shelf to desk twice.

      Answer:
      1. Go to the shelf.
      2. Pick up the red block on position 1 of layer 1.
      3. Go to the desk.
      4. Place it on the top of the desk.
      5. Go to the shelf.
      6. Pick up the green block.
      7. Go to the desk.
      8. Place it on the top of the desk.
    goals: ["On(object_1, desk_top)", "On(object_2, desk_top)"]

  - id: household_s_26_reasoning
    steps: |
      <think>
      "Bring me something sweet": the candy, the chocolate, the cookie and the box of cookies all fit. I can't tell which one the user wants.
      </think>
      Final answer:
      QUESTION: Which sweet would you like: the candy, the chocolate, the cookie or the box of cookies?
    goals: []

  - id: household_s_27_reasoning_error
    errors: true
    steps: |
      Reasoning: A drink and a snack should go on the table. Drink: a beer from the fridge, which is closed, so open it first. Snack: the potato chips, already on position 6 of the table. Free table positions: 8 and 9.

      Final answer:
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the beer.
      4. Go to the table.
      5. Place the beer on position 8 of the table.
      6. Pick up the potato chips.
      7. Place them on position 9 of the table.
    goals: ["Open(fridge)", "On(potato_chips, table_position_9)"]

  - id: household_s_28_reasoning_error
    errors: true
    steps: |
      <think>
      Clear the bar: the coke and the water should go to the counter. Then the lights, then the blue one to the shelf.
      </think>
      Answer:
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the counter.
      4. Place it on the top of the counter.
      5. Go to the bar.
      6. Pick up the water.
      7. Go to the counter.
      8. Place it on the top of the counter.
      9. Turn off the kitchen lights.
      10. Move the blue one to position 3 of layer 1.
    goals: ["On(coke, counter_top)", "On(water, counter_top)"]
