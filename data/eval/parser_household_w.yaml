scene: scenes/household_service.xml
lists:
  - id: household_w_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the table.
      4. Place the coke on position 8 of the table.
    goals: ["On(coke, table_position_8)"]

  - id: household_w_02_terse_error
    errors: true
    steps: |
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
      4. Place it on the top of the counter.
      5. Go to the microwave.
    goals: ["Open(fridge)", "On(juice, counter_top)"]

  - id: household_w_03_terse
    steps: |
      1. Pick up object 2.
      2. Place it on position 13.
      3. Pick up object 4.
      4. Place it on position 24.
      5. Go to table.
    goals: ["On(object_2, position_13)", "On(object_4, position_24)", "Near(table)"]

  - id: household_w_04_terse_error
    errors: true
    steps: |
      1. Go to the table.
      2. Pick up the candy.
      3. Place it on position 9 of the table.
      4. Pick up the bread.
      5. Go to the bar.
      6. Place it on the front of the bar.
    goals: ["On(candy, table_position_9)"]

  - id: household_w_05_terse
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Go to the bar.
      4. Pick up the milk.
      5. Go to the fridge.
      6. Place the milk on position 2 of the fridge.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_w_06_terse
    steps: |
      1. Go to the shelf.
      2. Pick up the yellow block.
      3. Go to the desk.
      4. Place it on the top of the desk.
      5. Go to the kitchen.
    goals: ["On(object_4, desk_top)", "Near(kitchen)"]

  - id: household_w_07_chatty
    steps: |
      Sure, here's how the robot can bring you a snack and a drink:

      1. Go to the table. (it's in the living room, where the robot already is)
      2. Pick up the potato chips.
      3. Go to the desk.
      4. Place the potato chips on the top of the desk. (right next to you)
      5. Go to the bar.
      6. Pick up the tea.
      7. Go to the desk.
      8. Place it on the top of the desk.

      Enjoy your snack break!
    goals: ["On(potato_chips, desk_top)", "On(tea, desk_top)"]

  - id: household_w_08_chatty_error
    errors: true
    steps: |
      Happy to help! Here's a plan:

      1. Go to the table.
      2. Wipe position 10 of the table. (so it's clean for the drink)
      3. Go to the bar.
      4. Pick up the water.
      5. Go to the table.
      6. Place it on position 10 of the table.

      Let me know if you'd like anything else with that!
    goals: ["On(water, table_position_10)"]

  - id: household_w_09_chatty
    steps: |
      No problem! Here are the steps to tidy the blocks:

      1. Go to the shelf.
      2. Pick up the blue block on layer 2. (object 3)
      3. Place it on position 4 of layer 2.
      4. Pick up the green block.
      5. Place it on position 3 of layer 1.

      That groups them nicely.

      Correction: step 5 should be "Place it on position 5 of layer 1."
    goals: ["On(object_3, position_24)", "On(object_2, position_15)"]

  - id: household_w_10_chatty
    steps: |
      Thanks for the request! I see two red blocks on the shelf, one on layer 1 and one on layer 3, so I'm not sure which one you'd like me to bring.

      QUESTION: Which red block should I bring to the desk, the one on layer 1 or the one on layer 3?
    goals: []

  - id: household_w_11_chatty_error
    errors: true
    steps: |
      Here's what I'd do to set up breakfast:

      1. Go to the table.
      2. Pick up the bread.
      3. Place it on position 11 of the table. [closer to the edge]
      4. Go to the kitchen.
      5. Pick up the butter. [it should be near the counter]

      Once that's done, breakfast is ready!
    goals: ["On(bread, table_position_11)"]

  - id: household_w_12_chatty
    steps: |
      Great idea! To put the coke in the fridge:

      1. Go to the kitchen.
      2. Open the fridge. (it's closed right now)
      3. Go to the bar.
      4. Pick up the coke.
      5. Go to the fridge.
      6. Place it on position 2 of the fridge.
      7. Go to the living room. (so the robot is back with you)

      All done, the coke will be nice and cold soon!
    goals: ["Open(fridge)", "On(coke, fridge_position_2)", "Near(living_room)"]

  - id: household_w_13_markdown
    steps: |
      ## Plan: bring the cookies to the kitchen

      **Steps**

      1. **Go to** the table.
      2. **Pick up** the box of cookies.
      3. **Go to** the counter.
      4. **Place** it on **the top of the counter**.
    goals: ["On(cookie_box, counter_top)"]

  - id: household_w_14_markdown_error
    errors: true
    steps: |
      | Step | Action |
      |------|--------|
      | 1 | Go to the bar |
      | 2 | Pick up the tea |
      | 3 | Go to the living room |
      | 4 | Place the tea on the sofa |
      | 5 | Go to the bar |
      | 6 | Pick up the milk |
      | 7 | Place it on the front of position 4 of the bar |
    goals: ["On(milk, bar_front_4)"]

  - id: household_w_15_markdown
    steps: |
      ```json
      [
        "Go to the shelf.",
        "Pick up object 6.",
        "Place it on position 33.",
        "Pick up object 1.",
        "Place it on position 34."
      ]
      ```
    goals: ["On(object_6, position_33)", "On(object_1, position_34)"]

  - id: household_w_16_markdown_error
    errors: true
    steps: |
      # Snack delivery

      - **Chocolate**
        - Go to the table.
        - Pick up the chocolate.
        - Unwrap the chocolate.
        - Go to the desk.
        - Place it on the top of the desk.
      - **Drink**
        - Go to the kitchen.
        - Pick up the coke.
        - Go to the desk.
        - Place it on the top of the desk.
    goals: ["On(chocolate, desk_top)", "On(coke, desk_top)"]

  - id: household_w_17_markdown
    steps: |
      Here is the plan:

      ```
      1. Go to the kitchen.
      2. Pick up the brown box.
      3. Place it on the front of position 5 of the bar.
      4. Pick up the milk.
      5. Place it on position 5 of the bar.
      ```
    goals: ["On(box, bar_front_5)", "On(milk, bar_position_5)"]

  - id: household_w_18_drifting
    steps: |
      1. go to kitchen
      2. grab coke (bar_position_1)
      3. bring it to the living_room and set it down on table_position_12
      4. fetch [water]
      5. drop it at table_position_13
    goals: ["On(coke, table_position_12)", "On(water, table_position_13)"]

  - id: household_w_19_drifting_error
    errors: true
    steps: |
      1. Move the nut from the table to the top of the desk.
      2. Move the blue block to position 25.
      3. Move the cookie from position 3 of the table to position 14 of the table.
    goals: ["On(nut, desk_top)", "On(cookie, table_position_14)"]

  - id: household_w_20_drifting
    steps: |
      1. go to the shelf
      2. pik up the yelow block
      3. put it on the first position of layer 3
      4. pick up the gren block
      5. put it on the last position of layer 2
      6. go back to the tabel
    goals: ["On(object_4, position_31)", "On(object_2, position_25)", "Near(table)"]

  - id: household_w_21_drifting_error
    errors: true
    steps: |
      Steps:
      1. Go to the bar.
      2. Pick up the milk.
      3. Put it in the fridge - wait, the fridge is closed. Restart:

      1. Go to the fridge.
      2. Open the fridge.
      3. Go to the bar.
      4. Pick up the milk.
      5. Place it on position 2 of the fridge.
      6. Pick up the tea and bring it to the pantry.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_w_22_drifting
    steps: |
      1. Go to the table, pick up the cookie, and put it on position 15 of the table.
      2. Then pick up the candy and put it on position 16 of the table too.
      3. Then go to the kitchen.
    goals: ["On(cookie, table_position_15)", "On(candy, table_position_16)", "Near(kitchen)"]

  - id: household_w_23_drifting_error
    errors: true
    steps: |
      1) grab the bread from position 2 of the table
      2) carry it to the kitchen and set it down on counter top
      3) toast the bread
      4) take object_5 off layer 3 and put it on position 22
    goals: ["On(bread, counter_top)", "On(object_5, position_22)"]

  - id: household_w_24_reasoning
    steps: |
      <think>
      The user is thirsty and wants the juice at the desk. The juice is in the fridge, which is closed, so the robot must open it first. Then it carries the juice to the top of the desk in the living room.
      </think>

      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the desk.
      5. Place the juice on the top of the desk.
    goals: ["Open(fridge)", "On(juice, desk_top)"]

  - id: household_w_25_reasoning_error
    errors: true
    steps: |
      Plan: The user wants the tea and the water from the bar on the table.

      Reasoning: The table already holds seven snacks on positions 1 to 7, so the drinks go on the free positions further along.

      Final answer:
      1. Go to the bar.
      2. Pick up the tea.
      3. Go to the table.
      4. Place it on position 17 of the table.
      5. Go to the bar.
      6. Pick up the water.
      7. Go to the table.
      8. Place it on position 19 of the table.
    goals: ["On(tea, table_position_17)"]

  - id: household_w_26_reasoning
    steps: |
      <think>
      "Put the block away": there are six blocks on the shelf, two red, two blue, one green and one yellow. The request does not say which block is meant, so I should ask instead of guessing.
      </think>

      Final answer:
      QUESTION: Which block should I put away?
    goals: []

  - id: household_w_27_reasoning
    steps: |
      <think>
      Draft plan:
      1. Go to the table.
      2. Pick up the cookie.
      3. Place it on position 8 of the table.
      But the user asked for the cookie to be in the kitchen, not on the table. The top of the counter is free. The user also wants the robot back afterwards.
      </think>

      Answer:
      1. Go to the table.
      2. Pick up the cookie.
      3. Go to the kitchen.
      4. Place the cookie on the top of the counter.
      5. Go to the living room.
    goals: ["On(cookie, counter_top)", "Near(living_room)"]

  - id: household_w_28_reasoning_error
    errors: true
    steps: |
      Analysis: The user wants the red block from layer 1 moved next to the green block, and then wants a snack brought along.

      Answer:
      1. Go to the shelf.
      2. Pick up the red block on layer 1.
      3. Place it on position 3 of layer 1.
      4. Go to the table.
      5. Pick up the snack.
    goals: ["On(object_1, position_13)"]
