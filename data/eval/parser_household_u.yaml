scene: scenes/household_service.xml
lists:
  - id: household_u_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the table.
      4. Place it on position 8 of the table.
    goals: ["On(coke, table_position_8)"]
  - id: household_u_02_terse
    steps: |
      1. Go to the table.
      2. Pick up the chocolate.
      3. Go to the desk.
      4. Place it on the top of the desk.
      5. Go to the kitchen.
    goals: ["On(chocolate, desk_top)", "Near(kitchen)"]
  - id: household_u_03_terse_error
    errors: true
    steps: |
      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the counter.
      4. Place it on the top of the counter.
      5. Pick up object 7.
    goals: ["On(milk, counter_top)"]
  - id: household_u_04_terse
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Go to the bar.
      4. Pick up the water.
      5. Go to the fridge.
      6. Place it in the fridge.
    goals: ["Open(fridge)", "On(water, fridge)"]
  - id: household_u_05_terse_error
    errors: true
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the table.
      5. Wipe position 9 of the table.
      6. Place the juice on position 9 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_9)"]
  - id: household_u_06_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 4.
      3. Place it on position 24.
      4. Pick up object 2.
      5. Place it on position 33.
      6. Go to the living room.
    goals: ["On(object_4, position_24)", "On(object_2, position_33)", "Near(living_room)"]
  - id: household_u_07_chatty
    steps: |
      Sure! Here's what the robot should do to bring you a snack:

      1. Go to the table. (All the snacks are on the table in the living room.)
      2. Pick up the potato chips.
      3. Go to the desk.
      4. Place it on the top of the desk. (So they're right next to you.)

      Enjoy your snack!
    goals: ["On(potato_chips, desk_top)"]
  - id: household_u_08_chatty
    steps: |
      Here are the steps:

      1. Go to the kitchen.
      2. Go to the bar.
      3. Pick up the tea.
      4. Go to the counter.
      5. Place it on the top of the counter.

      Correction: step 3 should be "Pick up the milk." You asked for the milk, not the tea.
    goals: ["On(milk, counter_top)"]
  - id: household_u_09_chatty_error
    errors: true
    steps: |
      Of course! Let me tidy up the shelf for you:

      1. Go to the shelf.
      2. Pick up the green block. (It's on layer 1.)
      3. Place it on position 4 of layer 2.
      4. Pick up the red block. (I'll hand it to you next.)

      That's all - the robot will be holding the red block for you.
    goals: ["On(object_2, position_24)"]
  - id: household_u_10_chatty_error
    errors: true
    steps: |
      Happy to help! Here is a plan:

      1. Go to the bar.
      2. Pick up the water. (the blue bottle)
      3. Go to the living room.
      4. Place it on the coffee table.
      5. Go to the table.
      6. Pick up the cookie.
      7. Go to the desk.
      8. Place it on the top of the desk.

      I hope that works for you!
    goals: ["On(cookie, desk_top)"]
  - id: household_u_11_chatty
    steps: |
      Thanks! I'd love to help, but the request is a bit unclear: there are two red blocks on the shelf.

      QUESTION: Which red block should I bring to the table, the one on layer 1 or the one on layer 3?
    goals: []
  - id: household_u_12_chatty
    steps: |
      Alright, here's the plan to put a drink away:

      1. Go to the fridge.
      2. Open the fridge. (It's closed right now.)
      3. Go to the bar.
      4. Pick up the coke.
      5. Go to the fridge.
      6. Place it on position 2 of the fridge.
      7. Go to the living room. (Back to you.)

      Let me know if you need anything else!

      Correction: step 4 should be "Pick up the milk."
    goals: ["Open(fridge)", "On(milk, fridge_position_2)", "Near(living_room)"]
  - id: household_u_13_markdown
    steps: |
      ### Plan

      1. **Go to** the **shelf**.
      2. **Pick up** the **blue block** on **layer 3**.
      3. **Place** it on **position 4 of layer 3**.
      4. **Go to** the **table**.
      5. **Pick up** the **candy**.
      6. **Go to** the **shelf**.
      7. **Place** it on **position 5 of layer 2**.
    goals: ["On(object_6, position_34)", "On(candy, position_25)"]
  - id: household_u_14_markdown
    steps: |
      Here is the plan as a table:

      | # | Action  | Target                           |
      |---|---------|----------------------------------|
      | 1 | Go to   | kitchen                          |
      | 2 | Go to   | bar                              |
      | 3 | Pick up | milk                             |
      | 4 | Place   | front of position 4 of the bar   |
      | 5 | Pick up | coke                             |
      | 6 | Place   | front of position 1 of the bar   |
      | 7 | Go to   | living room                      |
    goals: ["On(milk, bar_front_4)", "On(coke, bar_front_1)", "Near(living_room)"]
  - id: household_u_15_markdown_error
    errors: true
    steps: |
      ```json
      [
        "Go to the table.",
        "Pick up the bread.",
        "Go to the kitchen.",
        "Go to the counter.",
        "Place it on the top of the counter.",
        "Go to the oven."
      ]
      ```
    goals: ["On(bread, counter_top)"]
  - id: household_u_16_markdown
    steps: |
      ## Steps

      - **1. Go to the fridge**
        - The fridge is in the kitchen.
      - **2. Open the fridge**
      - **3. Pick up the juice**
        - It is on position 1 of the fridge.
      - **4. Go to the desk**
      - **5. Place it on the top of the desk**
    goals: ["Open(fridge)", "On(juice, desk_top)"]
  - id: household_u_17_markdown_error
    errors: true
    steps: |
      **Plan**

      ```
      1. Go to the desk.
      2. Wipe the top of the desk.
      3. Go to the table.
      4. Pick up the box of cookies.
      5. Go to the desk.
      6. Place it on the top of the desk.
      ```
    goals: ["On(cookie_box, desk_top)"]
  - id: household_u_18_drifting
    steps: |
      1. go to table
      2. grab cookie_box
      3. go to bar and drop it on bar_front_2
      4. go to living_room
    goals: ["On(cookie_box, bar_front_2)", "Near(living_room)"]
  - id: household_u_19_drifting_error
    errors: true
    steps: |
      1. goto the shelf
      2. take the blue block and put it on postion 2 of layer 3
      3. pick up the yelow block
      4. set it down on position 4 of layer 1
    goals: ["On(object_4, position_14)"]
  - id: household_u_20_drifting
    steps: |
      1. Move the nut from the table to the top of the counter.
      2. Do the same with the candy.
      3. open the fridge and put the milk on the spot right above the juice
      4. head back to the living room
    goals: ["On(nut, counter_top)", "On(candy, counter_top)", "Open(fridge)", "On(milk, fridge_position_2)", "Near(living_room)"]
  - id: household_u_21_drifting_error
    errors: true
    steps: |
      1) go to the bar
      2) grab the lemonade and bring it to the table
      3) take [tea] to position 10 of the table
    goals: ["On(tea, table_position_10)"]
  - id: household_u_22_drifting
    steps: |
      1. Go to the table.
      2. Pick up the bread.
      3. Go to the desk - sorry, I mean the counter.
      4. Put it on the top of the counter.

      Actually, let me start over, the bread should go on the desk:

      1. Go to the table.
      2. Pick up the bread.
      3. Go to the desk.
      4. Put it on the top of the desk.
      5. Go to the kitchen.
    goals: ["On(bread, desk_top)", "Near(kitchen)"]
  - id: household_u_23_drifting_error
    errors: true
    steps: |
      1. go to the bar, pick up the coke, go to the table, place it on position 11 of the table
      2. go to the desk and dust the top of the desk
      3. go to the shelf, take the green block, place it on position 3 of layer 3
    goals: ["On(coke, table_position_11)", "On(object_2, position_33)"]
  - id: household_u_24_reasoning
    steps: |
      <think>
      The user wants something cold to drink. The juice is in the fridge, which is closed.
      So: go to the fridge, open it, take the juice, and bring it to the table in the living room,
      maybe position 8 of the table since it is free. Then go back to the user in the living room.
      </think>
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the table.
      5. Place it on position 8 of the table.
      6. Go to the living room.
    goals: ["Open(fridge)", "On(juice, table_position_8)", "Near(living_room)"]
  - id: household_u_25_reasoning_error
    errors: true
    steps: |
      Analysis: The cookie should be stored on the shelf, on layer 2 where position 4 is free. After that the user wants a blue block handed over.

      Final answer:
      1. Go to the table.
      2. Pick up the cookie.
      3. Go to the shelf.
      4. Place it on position 4 of layer 2.
      5. Pick up the blue block.
    goals: ["On(cookie, position_24)"]
  - id: household_u_26_reasoning
    steps: |
      <think>
      The user said "bring me a drink". The map has coke, water, tea and milk on the bar and juice in the fridge.
      Nothing tells me which one they want, so I should not guess.
      </think>
      QUESTION: Which drink would you like: the coke, the water, the tea, the milk or the juice?
    goals: []
  - id: household_u_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The user wants the snacks moved to the desk. The nut goes on the top of the desk, and the candy should be hidden in the desk drawer. Then the robot returns to the living room.

      Final answer:
      1. Go to the table.
      2. Pick up the nut.
      3. Go to the desk.
      4. Place it on the top of the desk.
      5. Go to the table.
      6. Pick up the candy.
      7. Go to the desk.
      8. Place it in the drawer of the desk.
      9. Go to the living room.
    goals: ["On(nut, desk_top)", "Near(living_room)"]
  - id: household_u_28_reasoning
    steps: |
      Plan: The green block is on layer 1 of the shelf and should go to the bar. I'll go to the shelf, take it, go to the bar and put it on the front of position 3 of the bar. Then I'll fetch the chocolate for the user.

      Final answer:
      1. Go to the shelf.
      2. Pick up the green block.
      3. Go to the bar.
      4. Place it on front of position 3 of the bar.
      5. Go to the table.
      6. Pick up the chocolate.
    goals: ["On(object_2, bar_front_3)", "Holding(chocolate)"]
