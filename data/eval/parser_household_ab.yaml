scene: scenes/household_service.xml
lists:
  # ---------------------------------------------------------------- terse
  - id: household_ab_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the table.
      4. Place it on position 8 of the table.
    goals: ["On(coke, table_position_8)"]

  - id: household_ab_02_terse
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the desk.
      5. Place it on the top of the desk.
      6. Go to the living room.
    goals: ["Open(fridge)", "On(juice, desk_top)", "Near(living_room)"]

  - id: household_ab_03_terse_error
    errors: true
    steps: |
      1. Go to the bar.
      2. Pick up the beer.
      3. Go to the table.
      4. Place the beer on position 10 of the table.
      5. Go to the bar.
      6. Pick up the tea.
      7. Go to the table.
      8. Place it on position 9 of the table.
    goals: ["On(tea, table_position_9)"]

  - id: household_ab_04_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 5.
      3. Place it on position 24.
      4. Pick up object 2.
      5. Place it on position 31.
      6. Go to the kitchen.
    goals: ["On(object_5, position_24)", "On(object_2, position_31)", "Near(kitchen)"]

  - id: household_ab_05_terse_error
    errors: true
    steps: |
      1. Go to the table.
      2. Pick up the bread.
      3. Go to the counter.
      4. Place it on the top of the counter.
      5. Wipe the table.
      6. Go to the living room.
    goals: ["On(bread, counter_top)", "Near(living_room)"]

  - id: household_ab_06_terse
    steps: |
      1. Go to the table.
      2. Pick up the chocolate.
      3. Place it on position 14 of the table.
      4. Go to the bar.
      5. Pick up the water.
    goals: ["On(chocolate, table_position_14)", "Holding(water)"]

  # ---------------------------------------------------------------- chatty
  - id: household_ab_07_chatty
    steps: |
      Sure! Here's what I'll do to bring the drinks over for movie night:

      1. Go to the bar. (The drinks are all lined up there.)
      2. Pick up the coke.
      3. Go to the table.
      4. Place it on position 9 of the table. (Right next to the snacks.)
      5. Go to the bar.
      6. Pick up the tea.
      7. Go to the table.
      8. Place it on position 10 of the table.

      Enjoy your movie night!
    goals: ["On(coke, table_position_9)", "On(tea, table_position_10)"]

  - id: household_ab_08_chatty
    steps: |
      No problem, here's the plan for sorting the blocks:

      1. Go to the shelf.
      2. Pick up the green block.
      3. Place it on position 3 of layer 1.
      4. Pick up the yellow block.
      5. Place it on position 4 of layer 1.
      6. Go to the living room.

      Correction: step 5 should be "Place it on position 5 of layer 1", so that the blocks don't touch.
    goals: ["On(object_2, position_13)", "On(object_4, position_15)", "Near(living_room)"]

  - id: household_ab_09_chatty
    steps: |
      I'd love to help put the block away! However, there are two red blocks on the shelf, one on layer 1 and one on layer 3, so I'm not sure which one you mean.

      QUESTION: Which red block should I move: the one on layer 1 or the one on layer 3?
    goals: []

  - id: household_ab_10_chatty_error
    errors: true
    steps: |
      Absolutely! Let's get breakfast set up.

      1. Go to the bar. [the milk is on position 4]
      2. Pick up the milk.
      3. Go to the living room.
      4. Place it on the sofa. [so it's within easy reach]
      5. Go to the table.
      6. Pick up the cookie.
      7. Place it on position 11 of the table.

      Breakfast is served, enjoy!
    goals: ["On(cookie, table_position_11)"]

  - id: household_ab_11_chatty_error
    errors: true
    steps: |
      Sure, I'll tidy up the shelf for you.

      1. Go to the shelf. (It's in the living room.)
      2. Pick up the blue block. (the one that's out of place)
      3. Place the blue block on position 4 of layer 2.
      4. Pick up the green block.
      5. Place it on position 5 of layer 1.

      All done, the shelf should look much neater now!
    goals: ["On(object_2, position_15)"]

  - id: household_ab_12_chatty
    steps: |
      Happy to help! Here are the steps to put the milk away:

      1. Go to the bar. (The milk is on position 4 of the bar.)
      2. Pick up the milk.
      3. Go to the fridge.
      4. Open the fridge. (It is closed right now.)
      5. Place the milk on position 2 of the fridge. (The juice is on position 1.)

      That's it, the milk will stay nice and cold!
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  # ---------------------------------------------------------------- markdown
  - id: household_ab_13_markdown
    steps: |
      ## Steps

      ### Get the snack
      1. **Go to** the table.
      2. **Pick up** the potato chips.

      ### Bring it to the desk
      3. **Go to** the desk.
      4. **Place** it on the **top of the desk**.
    goals: ["On(potato_chips, desk_top)"]

  - id: household_ab_14_markdown
    steps: |
      | # | Step |
      |---|------|
      | 1 | Go to the fridge |
      | 2 | Open the fridge |
      | 3 | Pick up the juice |
      | 4 | Go to the bar |
      | 5 | Place it on the front of position 3 of the bar |
      | 6 | Go to the kitchen |
    goals: ["Open(fridge)", "On(juice, bar_front_3)", "Near(kitchen)"]

  - id: household_ab_15_markdown_error
    errors: true
    steps: |
      ```json
      [
        "Go to the bar.",
        "Pick up the water.",
        "Go to the table.",
        "Place it on position 12 of the table.",
        "Pick up the sandwich.",
        "Place the sandwich on position 13 of the table."
      ]
      ```
    goals: ["On(water, table_position_12)"]

  - id: household_ab_16_markdown_error
    errors: true
    steps: |
      **Plan**

      - Step 1: Go to the table.
      - Step 2: Pick up the candy.
        - it is the red one on position 5
      - Step 3: Go to the shelf.
      - Step 4: Place it on position 3 of layer 3.
      - Step 5: Switch on the light above the shelf.
    goals: ["On(candy, position_33)"]

  - id: household_ab_17_markdown
    steps: |
      ```
      1. Go to the shelf.
      2. Pick up the red block on layer 3.
      3. Go to the table.
      4. Place it on position 15 of the table.
      5. Go to the shelf.
      6. Pick up the blue block on layer 2.
      7. Place it on position 4 of layer 2.
      ```
    goals: ["On(object_5, table_position_15)", "On(object_3, position_24)"]

  # ---------------------------------------------------------------- drifting
  - id: household_ab_18_drifting
    steps: |
      1. go to [bar]
      2. grab coke
      3. go to table and put it on table_position_16
      4. go_to(living_room)
    goals: ["On(coke, table_position_16)", "Near(living_room)"]

  - id: household_ab_19_drifting_error
    errors: true
    steps: |
      1. Go to the shelf, take the red block and set it down on position 14.
      2. now take object 3 and move it to position 25
      3. fetch the nut from the table, bring it to the bar and drop it on bar front 5
    goals: ["On(object_3, position_25)", "On(nut, bar_front_5)"]

  - id: household_ab_20_drifting_error
    errors: true
    steps: |
      1. go too the tabel
      2. pick up the choclate
      3. place it on positon 17 of the table, no sorry, position 18 of the table
      4. take the candy to the bedroom
    goals: ["On(chocolate, table_position_18)"]

  - id: household_ab_21_drifting
    steps: |
      1. go to the bar
      2. pick up the tea
      3. put it on the spot in front of the water
      4. same for the milk, put it on the spot in front of the coke
      5. then go to the kitchen
    goals: ["On(tea, bar_front_2)", "On(milk, bar_front_1)", "Near(kitchen)"]

  - id: household_ab_22_drifting_error
    errors: true
    steps: |
      sure
      1. go to fridge
      2. open it
      3. take out the juice
      4. pour the juice into a glass
      wait thats not allowed, restart:
      1. go to the fridge
      2. open the fridge
      3. pick up the juice
      4. put it on counter top
      5. tell the user the juice is ready
    goals: ["Open(fridge)", "On(juice, counter_top)"]

  - id: household_ab_23_drifting
    steps: |
      1. move the box of cookies from position 7 of the table to position 17 of the table
      2. then grab the potato chips (potato_chips) n carry them over to the desk, set them down on top of the desk
      3. go back to living_room
    goals: ["On(cookie_box, table_position_17)", "On(potato_chips, desk_top)", "Near(living_room)"]

  # ---------------------------------------------------------------- reasoning
  - id: household_ab_24_reasoning
    steps: |
      <think>
      The user wants something cold to drink at the desk. The juice is in the fridge, which is closed. The coke is on the bar, so it is not cold.
      Draft: 1. Go to the bar. 2. Pick up the coke. ... no, the juice is better.
      So: go to the fridge, open it, pick up the juice, go to the desk and place it on top of the desk.
      </think>
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the desk.
      5. Place it on the top of the desk.
    goals: ["Open(fridge)", "On(juice, desk_top)"]

  - id: household_ab_25_reasoning
    steps: |
      Reasoning: The user asked me to "bring a drink to the table". There are four drinks on the bar (coke, water, tea, milk) and the juice in the fridge. Nothing in the request says which one is wanted, so I should not guess.
      Answer:
      QUESTION: Which drink would you like me to bring to the table?
    goals: []

  - id: household_ab_26_reasoning_error
    errors: true
    steps: |
      Analysis: The user wants two cargo blocks on the top layer of the shelf. The top layer is layer 3. The yellow block is on position 3 of layer 2 and the green block on position 2 of layer 1.
      Plan: go to the shelf, then move the yellow block to the first position of layer 3 and the green block to the last free position, the sixth one.
      Final answer:
      1. Go to the shelf.
      2. Pick up the yellow block.
      3. Place it on position 1 of layer 3.
      4. Pick up the green block.
      5. Place it on position 6 of layer 3.
    goals: ["On(object_4, position_31)"]

  - id: household_ab_27_reasoning
    steps: |
      <think>
      Plan:
      1. Go to the table.
      2. Pick up the nut.
      3. Go to the bar.
      4. Place it on position 5 of the bar.
      Wait, all five positions of the bar are taken (coke, water, tea, milk, box). The front positions are free, so use the front of position 4 and the front of position 5. The user also wants the cookie there.
      </think>
      Final answer:
      1. Go to the table.
      2. Pick up the nut.
      3. Go to the bar.
      4. Place it on the front of position 4 of the bar.
      5. Go to the table.
      6. Pick up the cookie.
      7. Go to the bar.
      8. Place it on the front of position 5 of the bar.
    goals: ["On(nut, bar_front_4)", "On(cookie, bar_front_5)"]

  - id: household_ab_28_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants the empty box on the bar thrown out and the candy put on the shelf. Throwing away is not one of my actions, but the user asked for it, so I'll include it first and then do the candy.
      </think>
      Answer:
      1. Go to the bar.
      2. Throw away the box.
      3. Go to the table.
      4. Pick up the candy.
      5. Go to the shelf.
      6. Place it on position 4 of layer 3.
    goals: ["On(candy, position_34)"]
