scene: scenes/household_service.xml
lists:
  - id: household_aa_01_terse
    steps: |
      1. Go to the kitchen.
      2. Pick up the coke.
      3. Go to the living room.
      4. Place the coke on position 8 of the table.
    goals: ["On(coke, table_position_8)"]

  - id: household_aa_02_terse
    steps: |
      1. Go to the table.
      2. Pick up the chocolate.
      3. Go to the desk.
      4. Place the chocolate on the top of the desk.
      5. Go to the kitchen.
    goals: ["On(chocolate, desk_top)", "Near(kitchen)"]

  - id: household_aa_03_terse_error
    errors: true
    steps: |
      1. Go to the kitchen.
      2. Pick up the beer.
      3. Place the beer on the top of the counter.
      4. Pick up the milk.
      5. Place the milk on the top of the counter.
    goals: ["On(milk, counter_top)"]

  - id: household_aa_04_terse
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the table.
      5. Place the juice on position 9 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_9)"]

  - id: household_aa_05_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 3.
      3. Place object 3 on position 24.
      4. Pick up object 5.
      5. Place object 5 on position 31.
      6. Go to the table.
    goals: ["On(object_3, position_24)", "On(object_5, position_31)", "Near(table)"]

  - id: household_aa_06_terse_error
    errors: true
    steps: |
      1. Go to the shelf.
      2. Pick up the red block.
      3. Place the red block on position 4 of layer 1.
      4. Pick up the green block.
      5. Place the green block on position 5 of layer 1.
    goals: ["On(object_2, position_15)"]

  - id: household_aa_07_chatty
    steps: |
      Sure! Here's how the robot can bring you a drink:

      1. Go to the kitchen. (the drinks are on the bar)
      2. Pick up the water. (it's on position 2 of the bar)
      3. Go to the living room.
      4. Place the water on position 10 of the table. (right in front of you)
      5. Go to the desk. [so the robot is out of the way]

      Enjoy your drink!
    goals: ["On(water, table_position_10)", "Near(desk)"]

  - id: household_aa_08_chatty
    steps: |
      Here's a plan to put the snacks away on the shelf:

      1. Go to the table.
      2. Pick up the candy.
      3. Go to the shelf.
      4. Place the candy on position 1 of layer 3.
      5. Go to the table.
      6. Pick up the nut.
      7. Go to the shelf.
      8. Place the nut on position 3 of layer 3.

      Hope that helps!

      Correction: step 8 should be "Place the nut on position 4 of layer 3."
    goals: ["On(candy, position_31)", "On(nut, position_34)"]

  - id: household_aa_09_chatty
    steps: |
      Happy to help! There are several drinks in the kitchen (the coke, the water, the tea and
      the milk on the bar, and the juice in the fridge), so I'm not sure which one you mean.

      QUESTION: Which drink would you like me to bring you?
    goals: []

  - id: household_aa_10_chatty_error
    errors: true
    steps: |
      Of course! Let me tidy up the chips and bring you some tea.

      1. Go to the table. (the chips are on position 6)
      2. Pick up the potato chips.
      3. Go to the sofa.
      4. Place the potato chips on the sofa. (so you can reach them)
      5. Go to the kitchen.
      6. Pick up the tea.
      7. Go to the living room.
      8. Place the tea on the top of the desk.

      That's everything, enjoy your snack!
    goals: ["On(tea, desk_top)"]

  - id: household_aa_11_chatty_error
    errors: true
    steps: |
      No problem! Here's the plan to chill the milk:

      1. Go to the kitchen.
      2. Pick up the milk. [it's on position 4 of the bar]
      3. Go to the fridge.
      4. Open the fridge.
      5. Place the milk on position 2 of the fridge.
      6. Wait five minutes for the milk to cool down.

      The milk will be nice and cold soon!
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_aa_12_chatty
    steps: |
      Alright, here's what I'd do:

      1. Go to the shelf.
      2. Pick up the yellow block. (object 4, on layer 2)
      3. Place the yellow block on position 5 of layer 3.
      4. Pick up the green block. (layer 1)
      5. Go to the table.
      6. Place the green block on position 12 of the table.

      Let me know if you want the other blocks moved as well.

      Correction: step 3 should be "Place the yellow block on position 3 of layer 3."
    goals: ["On(object_4, position_33)", "On(object_2, table_position_12)"]

  - id: household_aa_13_markdown
    steps: |
      # Plan

      ## Getting the cookies
      1. **Go to** the table.
      2. **Pick up** the box of cookies.

      ## Delivering them
      3. **Go to** the kitchen.
      4. **Place** the box of cookies on the **top of the counter**.
    goals: ["On(cookie_box, counter_top)"]

  - id: household_aa_14_markdown
    steps: |
      | # | Step |
      |---|------|
      | 1 | Go to the kitchen. |
      | 2 | Pick up the tea. |
      | 3 | Place the tea on the front of position 3 of the bar. |
      | 4 | Pick up the coke. |
      | 5 | Place the coke on the front of position 1 of the bar. |
      | 6 | Go to the living room. |
    goals: ["On(tea, bar_front_3)", "On(coke, bar_front_1)", "Near(living_room)"]

  - id: household_aa_15_markdown
    steps: |
      **Steps**

      ```json
      [
        "Go to the fridge.",
        "Open the fridge.",
        "Pick up the juice.",
        "Go to the desk.",
        "Place the juice on the top of the desk."
      ]
      ```
    goals: ["Open(fridge)", "On(juice, desk_top)"]

  - id: household_aa_16_markdown_error
    errors: true
    steps: |
      ## Steps

      - **Table**
        - Go to the table.
        - Pick up the bread.
        - Place the bread on position 19 of the table.
      - **Shelf**
        - Go to the shelf.
        - Pick up the blue block on layer 3.
        - Place the blue block on position 4 of layer 3.
    goals: ["On(object_6, position_34)"]

  - id: household_aa_17_markdown_error
    errors: true
    steps: |
      Here are the steps:

      ```
      1. Go to the shelf.
      2. Pick up the blue block.
      3. Place the blue block on position 4 of layer 1.
      4. Pick up the yellow block.
      5. Place the yellow block on position 5 of layer 1.
      6. Go to the kitchen.
      ```
    goals: ["On(object_4, position_15)", "Near(kitchen)"]

  - id: household_aa_18_drifting
    steps: |
      Step 1 - goto kitchen
      Step 2 - grab coke (coke)
      Step 3 - carry it to living_room and put it on table_position_11
      Step 4 - go to shelf
    goals: ["On(coke, table_position_11)", "Near(shelf)"]

  - id: household_aa_19_drifting
    steps: |
      ok here's the plan
      1. go to kitchen
      2. pick up tea, put it on top of the counter
      3. pick up milk and put it on top of the counter too
      4. both are on the counter now, go back to the living room
    goals: ["On(tea, counter_top)", "On(milk, counter_top)", "Near(living_room)"]

  - id: household_aa_20_drifting_error
    errors: true
    steps: |
      1. go too the table
      2. pik up the choclate
      3. go to the shelf and place it on position 2 of layer 2
      4. pick up the apple
      5. take the cookie to the top of the desk
    goals: ["On(chocolate, position_22)", "On(cookie, desk_top)"]

  - id: household_aa_21_drifting_error
    errors: true
    steps: |
      1. go to the kitchen
      2. pick up the drink next to the water
      3. open the fridge
      4. pick up the milk, sorry, the tea, and place it on position 2 of the fridge
    goals: ["Open(fridge)", "On(tea, fridge_position_2)"]

  - id: household_aa_22_drifting
    steps: |
      1. Go to the table [table]
      2. Pick up the nut [nut]
      3. Go to the
      Let me start over:
      1. Go to the shelf [shelf]
      2. Pick up the red block [object_5]
      3. Place it on position 1 of layer 3 [position_31]
      4. Go to the table [table]
      5. Pick up the nut [nut]
      6. Place it on position 13 of the table [table_position_13]
    goals: ["On(object_5, position_31)", "On(nut, table_position_13)"]

  - id: household_aa_23_drifting_error
    errors: true
    steps: |
      1. move the candy from the table to the top of the desk
      2. move the bread from position 2 of the table to position 14 of the table
      3. heat the bread in the microwave
      4. go to the kitchen
    goals: ["On(candy, desk_top)", "On(bread, table_position_14)", "Near(kitchen)"]

  - id: household_aa_24_reasoning
    steps: |
      <think>
      The user wants something to drink at the desk. The water is on position 2 of the bar in the
      kitchen. The robot goes to the kitchen, picks it up, comes back and places it on the top of
      the desk.
      </think>
      1. Go to the kitchen.
      2. Pick up the water.
      3. Go to the desk.
      4. Place the water on the top of the desk.
    goals: ["On(water, desk_top)"]

  - id: household_aa_25_reasoning
    steps: |
      Analysis: The user wants the robot to hand them the juice. The juice is inside the fridge,
      which is closed, so the fridge has to be opened first. Handing over is not an action, so the
      robot just keeps holding it.
      Plan: go to the fridge, open it, pick up the juice and keep holding it.
      Answer:
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
    goals: ["Open(fridge)", "Holding(juice)"]

  - id: household_aa_26_reasoning
    steps: |
      <think>
      "Put the blue block on the desk." There are two blue blocks: object 3 on position 1 of
      layer 2 and object 6 on position 5 of layer 3. Nothing in the request tells them apart.
      </think>
      QUESTION: Which blue block do you mean, the one on layer 2 or the one on layer 3?
    goals: []

  - id: household_aa_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The milk should be put away in the sink and the coke brought to the living room
      table, which has free positions from 8 on.
      Final answer:
      1. Go to the kitchen.
      2. Pick up the milk.
      3. Place the milk in the sink.
      4. Pick up the coke.
      5. Go to the living room.
      6. Place the coke on position 15 of the table.
    goals: ["On(coke, table_position_15)"]

  - id: household_aa_28_reasoning_error
    errors: true
    steps: |
      <think>
      The user is at the desk and wants a cookie. The cookie is on position 3 of the table. I
      should also let them know when it is there.
      </think>
      Plan: bring the cookie to the desk and tell the user.
      Final answer:
      1. Go to the table.
      2. Pick up the cookie.
      3. Go to the desk.
      4. Place the cookie on the top of the desk.
      5. Say "Your cookie is on the desk" to the user.
    goals: ["On(cookie, desk_top)"]
