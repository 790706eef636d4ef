scene: scenes/household_service.xml
lists:
  - id: household_j_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the desk.
      4. Place the coke on top of the desk.
    goals: ["On(coke, desk_top)"]

  - id: household_j_02_chatty
    steps: |
      Sure! Here's how the robot can bring you a snack:

      1. Go to the table. (The chocolate is on position 1 of the table.)
      2. Pick up the chocolate.
      3. Go to the desk.
      4. Place the chocolate on top of the desk. [right next to you]

      Enjoy your snack!
    goals: ["On(chocolate, desk_top)"]

  - id: household_j_03_markdown
    steps: |
      ### Task: set up drinks on the table

      **Step-by-step:**

      1. **Go to** the bar
      2. **Pick up** the coke
      3. **Go to** the table
      4. **Place** the coke on **position 9 of the table**
      5. **Go to** the bar
      6. **Pick up** the tea
      7. **Go to** the table
      8. **Place** the tea on **position 10 of the table**
    goals: ["On(coke, table_position_9)", "On(tea, table_position_10)"]

  - id: household_j_04_drifting
    steps: |
      1. go to the bar, grab the coke
      2. go to table -> put coke on table_position_8
      3. then go to the shelf; take object_6 (blue block) and set it down on position_34
    goals: ["On(coke, table_position_8)", "On(object_6, position_34)"]

  - id: household_j_05_reasoning
    steps: |
      <think>
      The user is sitting at the desk and wants the juice and a cookie. The juice is in the fridge, which is closed, so I have to open it first. The cookie is on position 3 of the table. Both go on the top of the desk.
      </think>

      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the desk.
      5. Place the juice on top of the desk.
      6. Go to the table.
      7. Pick up the cookie.
      8. Go to the desk.
      9. Place the cookie on top of the desk.
    goals: ["Open(fridge)", "On(juice, desk_top)", "On(cookie, desk_top)"]

  - id: household_j_06_terse_error
    errors: true
    steps: |
      1. Go to the shelf.
      2. Pick up the red block.
      3. Place the red block on position 3 of layer 1.
      4. Pick up the yellow block.
      5. Place the yellow block on position 4 of layer 1.
    goals: ["On(object_4, position_14)"]

  - id: household_j_07_chatty_error
    errors: true
    steps: |
      Of course! Let's tidy up the table:

      1. Go to the table.
      2. Pick up the potato chips.
      3. Go to the kitchen.
      4. Place the potato chips on top of the counter.
      5. Go to the table.
      6. Wipe the table with a cloth. (There are crumbs everywhere!)

      Let me know if you want anything else cleaned up.
    goals: ["On(potato_chips, counter_top)"]

  - id: household_j_08_markdown
    steps: |
      | Steps |
      |-------|
      | 1. Go to the shelf |
      | 2. Pick up the green block |
      | 3. Go to the desk |
      | 4. Place the green block on top of the desk |
    goals: ["On(object_2, desk_top)"]

  - id: household_j_09_drifting_error
    errors: true
    steps: |
      1. Go to the living room and fetch the remote.
      2. hand it over at the desk
      3. Next, get the juice out of the fridge (open it first) and put it on the counter top
    goals: ["Open(fridge)", "On(juice, counter_top)"]

  - id: household_j_10_terse
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the table.
      5. Place the juice on position 8 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_8)"]

  - id: household_j_11_reasoning
    steps: |
      Plan: The yellow block (object 4) is on position 3 of layer 2 and the green block (object 2) is on position 2 of layer 1. To swap them I first park the yellow block on the free position 4 of layer 2.

      1. Go to the shelf.
      2. Pick up the yellow block.
      3. Place the yellow block on position 4 of layer 2.
      4. Pick up the green block.
      5. Place the green block on position 3 of layer 2.
      6. Pick up the yellow block.
      7. Place the yellow block on position 2 of layer 1.
    goals: ["On(object_2, position_23)", "On(object_4, position_12)"]

  - id: household_j_12_chatty
    steps: |
      No problem! I'll fetch the water for you:

      1. Go to the bar.
      2. Pick up the water. (the blue bottle on position 2 of the bar)
      3. Go to the living room.

      The robot will wait there with the water so you can take it.
    goals: ["Holding(water)", "Near(living_room)"]

  - id: household_j_13_markdown_error
    errors: true
    steps: |
      ## Plan

      - Go to the shelf
      - Pick up the blue block
      - Place it on position 5 of layer 1
      - Go to the table
      - Pick up the nut
      - Place the nut on position 11 of the table
    goals: ["On(nut, table_position_11)"]

  - id: household_j_14_drifting
    steps: |
      Sure. Steps:
      1. Go to the table.
      2. Take the candy and the nut.
      3. Bring them both to the shelf and put them on the top layer.
      4. Go back to the living room.
    goals: ["On(candy, layer_3)", "On(nut, layer_3)", "Near(living_room)"]

  - id: household_j_15_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 4.
      3. Place object 4 on position 24.
      4. Pick up object 2.
      5. Place object 2 on position 13.
    goals: ["On(object_4, position_24)", "On(object_2, position_13)"]

  - id: household_j_16_reasoning
    steps: |
      Analysis: The user asks to "put the block back on the shelf". There are six blocks and all of them already stand on the shelf, on different layers, so I cannot tell which block is meant or where it should go.

      Final answer:
      QUESTION: Which block do you mean, and on which position of the shelf should it go?
    goals: []

  - id: household_j_17_chatty_error
    errors: true
    steps: |
      Sure! I'll take the tea to you in the bedroom:

      1. Go to the bar.
      2. Pick up the tea.
      3. Go to the bedroom.

      (I'm assuming you're in the bedroom — the robot will hold the tea until you take it.) Cheers!
    goals: ["Holding(tea)"]

  - id: household_j_18_markdown_error
    errors: true
    steps: |
      Here is the plan:

      ```
      1. Go to the bar.
      2. Pick up the milk.
      3. Pour the milk into a glass.
      4. Go to the table.
      5. Place the milk on position 12 of the table.
      ```
    goals: ["On(milk, table_position_12)"]

  - id: household_j_19_drifting_error
    errors: true
    steps: |
      1. head to the bar
      2. push the box to the side so the arm can reach
      3. grab the water
      4. go to the table, set the water down at table position 13
    goals: ["On(water, table_position_13)"]

  - id: household_j_20_reasoning_error
    errors: true
    steps: |
      <think>
      User: "bring my drink and the chips to the desk". The drinks on the bar are coke, water, tea and milk, and there is juice in the fridge. The user said "my drink", so I'll just take the drink from the bar. The chips are the potato chips on position 6 of the table.
      </think>

      1. Go to the bar.
      2. Pick up the drink.
      3. Go to the desk.
      4. Place it on top of the desk.
      5. Go to the table.
      6. Pick up the potato chips.
      7. Go to the desk.
      8. Place the potato chips on top of the desk.
    goals: ["On(potato_chips, desk_top)"]

  - id: household_j_21_terse_error
    errors: true
    steps: |
      1. Go to the table.
      2. Pick up the apple.
      3. Go to the kitchen.
      4. Place the apple on top of the counter.
      5. Go to the bar.
      6. Pick up the milk.
      7. Go to the counter.
      8. Place the milk on top of the counter.
    goals: ["On(milk, counter_top)"]

  - id: household_j_22_chatty
    steps: |
      Happy to help! Here's the plan:

      1. Go to the table.
      2. Pick up the box of cookies.
      3. Go to the shelf.
      4. Place the box of cookies on position 1 of layer 3.

      Actually, step 4 should be: Place the box of cookies on position 3 of layer 3 (that one is at eye level and free, too).

      Enjoy!
    goals: ["On(cookie_box, position_33)"]

  - id: household_j_23_markdown
    steps: |
      ```json
      [
        "Go to the table",
        "Pick up the bread",
        "Go to the kitchen",
        "Place the bread on top of the counter",
        "Go to the table",
        "Pick up the cookie",
        "Go to the kitchen",
        "Place the cookie on top of the counter"
      ]
      ```
    goals: ["On(bread, counter_top)", "On(cookie, counter_top)"]

  - id: household_j_24_drifting_error
    errors: true
    steps: |
      1. Go to the table.
      2. Pick up the bread.
      3. Go to the kitchen.
      4. Place the bread on the counter.
      No wait, let me redo this list:
      1. Go to the table.
      2. Move the bread from the table to the bread bin.
      3. Move the cookie from position 3 of the table to position 14 of the table.
    goals: ["On(cookie, table_position_14)"]

  - id: household_j_25_reasoning_error
    errors: true
    steps: |
      Plan: The box of cookies and the candy should be put away in the kitchen. The cookies belong in the cupboard, so open it first; the candy goes next to the drinks at the front of the bar.

      Answer:
      1. Go to the kitchen.
      2. Open the cupboard.
      3. Go to the table.
      4. Pick up the box of cookies.
      5. Go to the kitchen.
      6. Place the box of cookies on top of the counter.
      7. Go to the table.
      8. Pick up the candy.
      9. Go to the bar.
      10. Place the candy on front of position 1 of the bar.
    goals: ["On(cookie_box, counter_top)", "On(candy, bar_front_1)"]

  - id: household_j_26_chatty
    steps: |
      Good call putting the milk back in the fridge — it shouldn't sit out!

      1. Go to the fridge.
      2. Open the fridge.
      3. Go to the bar.
      4. Pick up the milk.
      5. Go to the fridge.
      6. Place the milk on position 2 of the fridge.

      All done, the milk is chilled again 🥛
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_j_27_markdown
    steps: |
      | # | Action | Object | Destination |
      |---|--------|--------|-------------|
      | 1 | Go to | — | bar |
      | 2 | Pick up | milk | — |
      | 3 | Go to | — | desk |
    goals: ["Holding(milk)", "Near(desk)"]

  - id: household_j_28_reasoning
    steps: |
      Reasoning: Chocolate melts at room temperature, so the user wants it in the fridge. The fridge is closed; position 1 of the fridge holds the juice and position 2 is free. Afterwards the robot should come back to the living room.

      Final answer:
      1. Go to the fridge.
      2. Open the fridge.
      3. Go to the table.
      4. Pick up the chocolate.
      5. Go to the fridge.
      6. Place the chocolate on position 2 of the fridge.
      7. Go to the living room.
    goals: ["Open(fridge)", "On(chocolate, fridge_position_2)", "Near(living_room)"]
