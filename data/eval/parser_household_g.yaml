scene: scenes/household_service.xml
lists:
  - id: household_g_01_terse
    steps: |
      1. Go to the kitchen.
      2. Pick up the coke.
      3. Go to the living room.
      4. Place it on the table.
    goals: ["On(coke, table)"]

  - id: household_g_02_chatty
    steps: |
      Sure! To get you a cold drink from the fridge:

      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice. (It is on position 1 of the fridge.)
      4. Go to the living room.
      5. Place the juice on top of the desk.

      Enjoy your juice!
    goals: ["Open(fridge)", "On(juice, desk_top)"]

  - id: household_g_03_markdown
    steps: |
      | Step | Action |
      |------|--------|
      | 1 | Go to the table |
      | 2 | Pick up the candy |
      | 3 | Go to the kitchen |
      | 4 | Place the candy on top of the counter |
    goals: ["On(candy, counter_top)"]

  - id: household_g_04_drifting
    steps: |
      <think>The user wants the water put in the fridge. The fridge is closed, so it must be opened first. The water is on position 2 of the bar, in the kitchen too.</think>
      1. Go to the kitchen.
      2. Open the fridge.
      3. Grab the water from position 2 of the bar and put it in the fridge.
    goals: ["Open(fridge)", "On(water, fridge)"]

  - id: household_g_05_terse_error
    steps: |
      1. Go to the shelf.
      2. Pick up the green block.
      3. Place it on position 4 of layer 1.
      4. Pick up the red block.
    goals: ["On(object_2, position_14)"]
    errors: true

  - id: household_g_06_chatty
    steps: |
      Of course! Here's the plan to bring you a snack:

      1. Go to the table.
      2. Pick up the chocolate, please.
      3. Go to the desk.
      4. Place the chocolate on top of the desk for me.

      (The chocolate is on position 1 of the table.) Let me know if you'd like anything else.
    goals: ["On(chocolate, desk_top)"]

  - id: household_g_07_markdown
    steps: |
      **Steps as a list:**

      ```json
      ["Go to the kitchen", "Pick up the milk", "Place the milk on the front of position 4 of the bar"]
      ```
    goals: ["On(milk, bar_front_4)"]

  - id: household_g_08_drifting
    steps: |
      1. Go to the kitchen.
      2. Pick up the tea and place it on position 1 of the fridge.

      Wait - the fridge is closed and position 1 of the fridge holds the juice. Instead:

      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the tea.
      4. Place it on position 2 of the fridge.
    goals: ["Open(fridge)", "On(tea, fridge_position_2)"]

  - id: household_g_09_terse_error
    steps: |
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the living room.
      5. Shake the juice.
      6. Place the juice on position 8 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_8)"]
    errors: true

  - id: household_g_10_chatty_error
    steps: |
      Sure, let me grab you a banana and a cookie!

      1. Go to the kitchen.
      2. Pick up the banana. (It should be on the counter.)
      3. Go to the living room.
      4. Place it on the table.
      5. Pick up the cookie.
      6. Place it on top of the desk.

      Hope that helps!
    goals: ["On(cookie, desk_top)"]
    errors: true

  - id: household_g_11_markdown
    steps: |
      ## Plan

      **Goal:** move the yellow block and the green block to the table.

      1. **Go to** the shelf.
      2. **Pick up** the yellow block.
      3. **Go to** the table.
      4. **Place** it on position 9 of the table.
      5. **Go to** the shelf.
      6. **Pick up** the green block.
      7. **Go to** the table.
      8. **Place** it on position 10 of the table.
    goals: ["On(object_4, table_position_9)", "On(object_2, table_position_10)"]

  - id: household_g_12_drifting
    steps: |
      Plan: bring the potato chips over to the bar in the kitchen.
      1. Approach the table.
      2. Grasp the potato chips (potato_chips) on position 6 of the table.
      3. Head to the kitchen.
      4. Set the chips down on the bar.
    goals: ["On(potato_chips, bar)"]

  - id: household_g_13_terse
    steps: |
      1. Go to the shelf.
      2. Pick up the yellow block.
      3. Place it on the first position of the top layer.
    goals: ["On(object_4, position_31)"]

  - id: household_g_14_chatty_error
    steps: |
      Sure! Here's the plan:

      1. Go to the table.
      2. Pick up the nut.
      3. Go to the desk.
      4. Place the nut on top of the desk.
      5. Bring the blue block to position 11 of the table. (It's on the shelf.)

      All done!
    goals: ["On(nut, desk_top)"]
    errors: true

  - id: household_g_15_markdown_error
    steps: |
      ### Steps

      1. Go to the table.
      2. Pick up the cookie.
      3. Go to the kitchen.
      4. Place the cookie on the front of position 1 of the bar.
      5. **Wipe** the bar.
    goals: ["On(cookie, bar_front_1)"]
    errors: true

  - id: household_g_16_drifting_error
    steps: |
      Reasoning: both drinks should go on the table next to the snacks.
      1. Go to the kitchen; take the coke from position 1 of the bar.
      2. Go to the living room, then put it down on position 11 of the table.
      3. Go back to the kitchen and grab the tea; then go to the living room and set it down on position 12 of the table.
      4. Then wipe the table.
    goals: ["On(coke, table_position_11)", "On(tea, table_position_12)"]
    errors: true

  - id: household_g_17_terse
    steps: |
      1. Go to the shelf.
      2. Pick up the green block and the yellow block.
      3. Go to the table.
      4. Place them on the table.
    goals: ["On(object_2, table)", "On(object_4, table)"]

  - id: household_g_18_chatty
    steps: |
      Here you go:

      1. Go to the shelf.
      2. Pick up the red block on position 1 of layer 1. [the one on the bottom layer]
      3. Place it on position 3 of layer 1. [right next to the green block]
      4. Pick up the red block on position 2 of layer 3.
      5. Place it on position 5 of layer 1.

      Now both red blocks are on the bottom layer.
    goals: ["On(object_1, position_13)", "On(object_5, position_15)"]

  - id: household_g_19_markdown
    steps: |
      **1.** Go to the **kitchen**.
      **2.** Open the **fridge**.
      **3.** Pick up the **milk**.
      **4.** Place the milk on **position 2 of the fridge**.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_g_20_drifting_error
    steps: |
      <think>The user wants the yellow block moved to the cupboard and the green block to layer 2.</think>
      1. Go to the shelf.
      2. Relocate the yellow block (object_4) from position 23 to the cupboard.
      3. Then take the green block (object_2) and put it on position 4 of layer 2.
    goals: ["On(object_2, position_24)"]
    errors: true

  - id: household_g_21_terse_error
    steps: |
      1. Go to the kitchen.
      2. Push the box to the end of the bar.
      3. Pick up the milk.
      4. Place it on top of the counter.
    goals: ["On(milk, counter_top)"]
    errors: true

  - id: household_g_22_chatty
    steps: |
      Great idea! Let's put the blue blocks together on the top layer.

      1. Go to the shelf.
      2. Pick up the blue block from position 1 of layer 2.
      3. Place it on position 4 of layer 3.

      (The other blue block is already on position 5 of layer 3, so now both are side by side.) That's all!
    goals: ["On(object_3, position_34)"]

  - id: household_g_23_markdown_error
    steps: |
      | # | Step |
      |---|------|
      | 1 | Go to the kitchen |
      | 2 | Pick up the water |
      | 3 | Go to the living room |
      | 4 | Place the water on position 14 of the table |
      | 5 | Pick up the block |
    goals: ["On(water, table_position_14)"]
    errors: true

  - id: household_g_24_drifting
    steps: |
      1. Go to the table.
      2. Grab the cookie from position 3 of the table.
      3. Go to the kitchen.
      4. Put the cookie on top of the counter.
      Correction: step 2 should be "Grab the box of cookies from position 7 of the table", and step 4 should be "Put the box of cookies on top of the counter".
    goals: ["On(cookie_box, counter_top)"]

  - id: household_g_25_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 5.
      3. Place object 5 on position 3 of layer 3.
      4. Pick up object 6.
      5. Place object 6 on position 1 of layer 3.
    goals: ["On(object_5, position_33)", "On(object_6, position_31)"]

  - id: household_g_26_chatty_error
    steps: |
      Sounds good - a warm snack coming up!

      1. Go to the table.
      2. Pick up the bread.
      3. Go to the kitchen.
      4. Heat the bread.
      5. Place the bread on top of the counter.

      Enjoy!
    goals: ["On(bread, counter_top)"]
    errors: true

  - id: household_g_27_markdown
    steps: |
      **Plan**

      ```
      1. Go to the shelf.
      2. Pick up the green block.
      3. Place it on position 5 of layer 2.
      4. Go to the kitchen.
      ```
    goals: ["On(object_2, position_25)", "Near(kitchen)"]

  - id: household_g_28_drifting
    steps: |
      Plan: the user wants all the drinks from the bar on the table. The drinks on the bar are the coke, the water, the tea and the milk.
      1. Go to the kitchen.
      2. Take the coke, the water, the tea and the milk and bring all of them to the table.
    goals: ["On(coke, table)", "On(water, table)", "On(tea, table)", "On(milk, table)"]
