scene: scenes/household_service.xml
lists:
  - id: household_l_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the table.
      4. Place the milk on position 8 of the table.
    goals: ["On(milk, table_position_8)"]

  - id: household_l_02_terse
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the desk.
      5. Place the juice on the top of the desk.
    goals: ["Open(fridge)", "On(juice, desk_top)"]

  - id: household_l_03_terse_error
    errors: true
    steps: |
      1. Go to the table.
      2. Pick up the potato chips.
      3. Go to the counter.
      4. Place the potato chips on the top of the counter.
      5. Go to the pantry.
    goals: ["On(potato_chips, counter_top)"]

  - id: household_l_04_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 2.
      3. Place it on position 24.
      4. Pick up object 4.
      5. Place it on position 13.
    goals: ["On(object_2, position_24)", "On(object_4, position_13)"]

  - id: household_l_05_terse_error
    errors: true
    steps: |
      1. Go to the shelf.
      2. Pick up the yellow block.
      3. Go to the desk.
      4. Place it on the top of the desk.
      5. Go to the shelf.
      6. Pick up the red block.
      7. Go to the desk.
      8. Place it on the top of the desk.
    goals: ["On(object_4, desk_top)"]

  - id: household_l_06_terse
    steps: |
      QUESTION: Which drink would you like: the coke, the water, the tea, the milk or the juice?
    goals: []

  - id: household_l_07_chatty
    steps: |
      Sure! Here's what I'll do:

      1. Go to the bar. (The coke is on position 1 of the bar.)
      2. Pick up the coke.
      3. Go to the desk.
      4. Place the coke on the top of the desk. [so it's right next to you]

      Enjoy your drink!
    goals: ["On(coke, desk_top)"]

  - id: household_l_08_chatty_error
    errors: true
    steps: |
      Happy to help! Here's my plan:

      1. Go to the counter.
      2. Wipe the top of the counter. [the robot can't really wipe, but it's what you asked for]
      3. Go to the bar.
      4. Pick up the tea. (It's on position 3 of the bar.)
      5. Go to the counter.
      6. Place the tea on the top of the counter.

      All done — clean counter, and your tea is waiting there!
    goals: ["On(tea, counter_top)"]

  - id: household_l_09_chatty
    steps: |
      Sure thing! Let's keep the chocolate cool and the candy handy:

      1. Go to the fridge.
      2. Open the fridge.
      3. Go to the table.
      4. Pick up the chocolate.
      5. Go to the fridge.
      6. Place the chocolate on position 2 of the fridge. (Position 1 already holds the juice.)
      7. Go to the table.
      8. Pick up the candy.
      9. Go to the counter.
      10. Place the candy on the top of the counter. [right next to the fridge]

      Hope that helps! 🍫
    goals: ["Open(fridge)", "On(chocolate, fridge_position_2)", "On(candy, counter_top)"]

  - id: household_l_10_chatty_error
    errors: true
    steps: |
      Sure! Here you go:

      1. Go to the kitchen.
      2. Pick up the apple. (It should be somewhere in the kitchen.)
      3. Go to the desk.
      4. Place it on the top of the desk.
      5. Go to the bar.
      6. Pick up the water.
      7. Go to the desk.
      8. Place the water on the top of the desk.

      Let me know if you want anything else with your snack!
    goals: ["On(water, desk_top)"]

  - id: household_l_11_chatty
    steps: |
      Sure! I'll bring the box of cookies over to you:

      1. Go to the table.
      2. Pick up the box of cookies. [it's on position 7 of the table]
      3. Go to the kitchen.

      I'll be right there with the cookies. 🍪
    goals: ["Holding(cookie_box)", "Near(kitchen)"]

  - id: household_l_12_markdown
    steps: |
      **Plan: drinks for snack time**

      - **Step 1:** Go to the bar.
      - **Step 2:** Pick up the water.
      - **Step 3:** Go to the table.
      - **Step 4:** Place the water on position 10 of the table.
      - **Step 5:** Go to the bar.
      - **Step 6:** Pick up the coke.
      - **Step 7:** Go to the table.
      - **Step 8:** Place the coke on position 11 of the table.
    goals: ["On(water, table_position_10)", "On(coke, table_position_11)"]

  - id: household_l_13_markdown_error
    errors: true
    steps: |
      | Step |
      |------|
      | Go to the bar. |
      | Scan the bar for a free position. |
      | Pick up the milk. |
      | Go to the table. |
      | Place the milk on position 12 of the table. |
    goals: ["On(milk, table_position_12)"]

  - id: household_l_14_markdown
    steps: |
      Here are the steps as a JSON array:

      ```json
      [
        "Go to the shelf.",
        "Pick up the green block.",
        "Place the green block on position 1 of layer 3.",
        "Pick up the yellow block.",
        "Place the yellow block on position 3 of layer 3."
      ]
      ```
    goals: ["On(object_2, position_31)", "On(object_4, position_33)"]

  - id: household_l_15_markdown_error
    errors: true
    steps: |
      # Task: blocks onto the table

      ## Step list
      1. Go to the shelf.
      2. Pick up the blue block.
         - the robot carries one object at a time
      3. Go to the table.
      4. Place it on position 13 of the table.
      5. Go to the shelf.
      6. Pick up the green block.
      7. Go to the table.
      8. Place it on position 14 of the table.
    goals: ["On(object_2, table_position_14)"]

  - id: household_l_16_markdown
    steps: |
      | # | Action  | Object | Destination              |
      |---|---------|--------|--------------------------|
      | 1 | Go to   | —      | fridge                   |
      | 2 | Open    | fridge | —                        |
      | 3 | Pick up | juice  | —                        |
      | 4 | Go to   | —      | table                    |
      | 5 | Place   | juice  | position 15 of the table |
    goals: ["Open(fridge)", "On(juice, table_position_15)"]

  - id: household_l_17_markdown
    steps: |
      ### 1. Cookie
      1.1 Go to the table.
      1.2 Pick up the cookie.
      1.3 Go to the shelf.
      1.4 Place the cookie on position 2 of layer 2.

      ### 2. Nut
      2.1 Go to the table.
      2.2 Pick up the nut.
      2.3 Go to the shelf.
      2.4 Place the nut on position 4 of layer 2.

      ### 3. Candy
      3.1 Go to the table.
      3.2 Pick up the candy.
      3.3 Go to the shelf.
      3.4 Place the candy on position 5 of layer 2.
    goals: ["On(cookie, position_22)", "On(nut, position_24)", "On(candy, position_25)"]

  - id: household_l_18_drifting
    steps: |
      1. go to table, grab the cookie (cookie)
      2. go to desk and set it down on desk_top
      3. go to table -> take chocolate -> go to desk -> drop on desk top
    goals: ["On(cookie, desk_top)", "On(chocolate, desk_top)"]

  - id: household_l_19_drifting_error
    errors: true
    steps: |
      1. go to the bar
      2. take coke and tea, put them both on the table
      3. go to counter, fetch the sandwich and put it on top of the counter
    goals: ["On(coke, table)", "On(tea, table)"]

  - id: household_l_20_drifting
    steps: |
      1. Go to table.
      2. Pick up the potato chips.
      3. Go to the bar.
      4. Put the chips on bar position 1 -- wait no, the coke is there. Put it on front of position 1 of the bar instead.
      5. then go back to the table, get the nut, go to the bar again and drop it on front of position 2 of the bar
    goals: ["On(potato_chips, bar_front_1)", "On(nut, bar_front_2)"]

  - id: household_l_21_drifting_error
    errors: true
    steps: |
      1. go to kitchen
      2. open fridge
      3. grab juice

      wait, the juice should go on the bar, let me start again:

      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the bar.
      5. Place the juice on front of postion 3 of the bar.
      6. Push the box further back on the bar.
    goals: ["Open(fridge)", "On(juice, bar_front_3)"]

  - id: household_l_22_drifting
    steps: |
      1. go to the bar and take the water (water)
      2. carry it to the table, set it down in the free spot next to the box of cookies
      3. after that go to shelf; get object_1 and place it on position 14
    goals: ["On(water, table_position_8)", "On(object_1, position_14)"]

  - id: household_l_23_drifting_error
    errors: true
    steps: |
      1. Go to shelf
      2. pick red block, move it to layer 2
      3. pick blue block (object_6) and drop it on position 15
      4. go back to living room
    goals: ["On(object_6, position_15)", "Near(living_room)"]

  - id: household_l_24_reasoning
    steps: |
      <think>
      The bread is on position 2 of the table in the living room. The fridge is in the kitchen and it is closed, so it has to be opened first. Position 1 of the fridge holds the juice, so position 2 is free for the bread.
      </think>

      1. Go to the fridge.
      2. Open the fridge.
      3. Go to the table.
      4. Pick up the bread.
      5. Go to the fridge.
      6. Place the bread on position 2 of the fridge.
    goals: ["Open(fridge)", "On(bread, fridge_position_2)"]

  - id: household_l_25_reasoning_error
    errors: true
    steps: |
      Analysis: Layer 3 holds the red block on position 2 and the blue block on position 5. Layer 1 has free positions 3, 4 and 5, so both blocks can move down without any swapping.

      Final answer:
      1. Go to the shelf.
      2. Pick up the red block.
      3. Place it on position 3 of layer 1.
      4. Pick up the blue block.
      5. Place it on position 4 of layer 1.
    goals: []

  - id: household_l_26_reasoning
    steps: |
      Plan: The candy is on position 5 of the table in the living room. The user is in the kitchen and wants it brought to them, so the robot picks it up, drives to the kitchen and keeps holding it there.

      1. Go to the table.
      2. Pick up the candy.
      3. Go to the kitchen.
    goals: ["Holding(candy)", "Near(kitchen)"]

  - id: household_l_27_reasoning_error
    errors: true
    steps: |
      <think>
      The bread is on position 2 of the table. I don't see where the banana is, but it's probably on the table with the other food.
      </think>
      Final answer:
      1. Go to the table.
      2. Pick up the bread.
      3. Go to the counter.
      4. Place the bread on the top of the counter.
      5. Go to the table.
      6. Pick up the banana.
      7. Go to the counter.
      8. Place the banana on the top of the counter.
    goals: ["On(bread, counter_top)"]

  - id: household_l_28_reasoning
    steps: |
      Reasoning: The bar holds four drinks: the coke (position 1), the water (position 2), the tea (position 3) and the milk (position 4). The table has free positions 8 to 18. The robot carries them one at a time.

      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the table.
      4. Place it on position 8 of the table.
      5. Go to the bar.
      6. Pick up the water.
      7. Go to the table.
      8. Place it on position 9 of the table.
      9. Go to the bar.
      10. Pick up the tea.
      11. Go to the table.
      12. Place it on position 10 of the table.
      13. Go to the bar.
      14. Pick up the milk.
      15. Go to the table.
      16. Place it on position 11 of the table.

      Actually, step 16 should be: Place it on position 12 of the table, so the milk stands apart from the cold drinks.
    goals: ["On(coke, table_position_8)", "On(water, table_position_9)", "On(tea, table_position_10)", "On(milk, table_position_12)"]
