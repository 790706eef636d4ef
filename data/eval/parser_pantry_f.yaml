scene: eval/parser_maps/pantry.xml
lists:
  - id: pantry_f_01_terse
    steps: |
      1. Go to the pantry shelf.
      2. Pick up the olive oil.
      3. Go to the kitchen counter.
      4. Place it on the kitchen counter.
    goals: ["On(olive_oil, counter)"]

  - id: pantry_f_02_chatty
    steps: |
      Sure! The sponge is in the cupboard, which is closed, so:
      1. Go to the cupboard.
      2. Open the cupboard.
      3. Pick up the sponge.
      4. Go to the kitchen counter.
      5. Place the sponge on the kitchen counter. (That's where it's handy for washing up.)
      All set!
    goals: ["Open(cupboard)", "On(sponge, counter)"]

  - id: pantry_f_03_markdown
    steps: |
      | Step | Action |
      |------|--------|
      | 1 | Go to the dining table |
      | 2 | Pick up the strawberry jam |
      | 3 | Go to the pantry |
      | 4 | Place it on the second slot of shelf 3 |
    goals: ["On(jam, shelf_3_slot_2)"]

  - id: pantry_f_04_drifting
    steps: |
      <think>
      Soda cans: the red one is on slot 1 of shelf 2, the green one on slot 2 of shelf 2.
      The user wants the red soda can on the dining table.
      </think>
      1. Head to the pantry and grab the red soda can (soda_can_red).
      2. Carry the can to the dining table; set it down on the dining table.
    goals: ["On(soda_can_red, dining_table)"]

  - id: pantry_f_05_terse_error
    steps: |
      1. Go to the pantry shelf.
      2. Pick up the soda can.
      3. Place it on slot 3 of shelf 2.
      4. Pick up the chips.
      5. Place the chips on slot 2 of shelf 3.
    goals: ["On(chips, shelf_3_slot_2)"]
    errors: true

  - id: pantry_f_06_chatty
    steps: |
      Happy to help! Here's the plan:
      1. Go to the kitchen counter.
      2. Pick up the white cup, please.
      3. Go to the dining table.
      4. Place it on the dining table for me.
      Now both cups are on the dining table, ready for breakfast.
    goals: ["On(cup_white, dining_table)"]

  - id: pantry_f_07_markdown_error
    steps: |
      **Plan**
      - Go to the shelf.
      - Pick up the cereal.
      - Go to the dining table.
      - Place it on the dining table.
    goals: ["On(cereal, dining_table)"]
    errors: true

  - id: pantry_f_08_drifting
    steps: |
      1. Grab the hot sauce from the kitchen counter.
      2. Take it to the pantry and put it on slot 1 of shelf 3.
      Actually, slot 1 of shelf 3 has the cereal on it. Correction: step 2 should be slot 3 of shelf 1.
      2. Take it to the pantry and put it on slot 3 of shelf 1.
    goals: ["On(hot_sauce, shelf_1_slot_3)"]

  - id: pantry_f_09_terse
    steps: |
      1. Go to the kitchen counter.
      2. Open the bread bin.
      3. Pick up the bread.
      4. Place it on the dining table.
    goals: ["Open(bread_bin)", "On(bread, dining_table)"]

  - id: pantry_f_10_chatty_error
    steps: |
      Of course. Here's how the robot can clean up after breakfast:
      1. Go to the dining table.
      2. Pick up the bowl.
      3. Place it on the kitchen counter.
      4. Wipe the dining table. (A damp cloth works best.)
      Your table will be spotless!
    goals: ["On(bowl, counter)"]
    errors: true

  - id: pantry_f_11_markdown
    steps: |
      ```json
      ["Go to the pantry shelf", "Pick up the rice", "Place the rice on slot 4 of shelf 1", "Pick up the paper towels", "Place the paper towels on slot 3 of shelf 1"]
      ```
    goals: ["On(rice, shelf_1_slot_4)", "On(paper_towels, shelf_1_slot_3)"]

  - id: pantry_f_12_drifting_error
    steps: |
      Plan: the user wants the condiments on the dining table.
      1. grab the hot sauce (hot_sauce) from the kitchen counter; put it down on the dining table
      2. then get the ketchup and drop it off on the dining table too
    goals: ["On(hot_sauce, dining_table)"]
    errors: true

  - id: pantry_f_13_terse
    steps: |
      1. Go to the wall shelf.
      2. Pick up the glue.
      3. Go to the pantry.
      4. Place it on the second slot of the top layer of the pantry shelf.
      5. Go to the kitchen.
    goals: ["On(glue, shelf_3_slot_2)", "Near(kitchen)"]

  - id: pantry_f_14_chatty
    steps: |
      Alright! To get the craft things onto the dining table, the robot will:
      1. Go to the wall shelf.
      2. Pick up the tape and the glue, one after the other.
      3. Go to the dining table.
      4. Place both of them on the dining table. (There's room next to the bowl.)
      That's it - both are ready for your project.
    goals: ["On(tape, dining_table)", "On(glue, dining_table)"]

  - id: pantry_f_15_markdown_error
    steps: |
      ## Steps
      1. **Go to** the kitchen.
      2. **Pick up** the cup.
      3. **Place** it on the wall shelf.
      4. **Pick up** the dish soap.
      5. **Place** it on the dining table.
    goals: ["On(dish_soap, dining_table)"]
    errors: true

  - id: pantry_f_16_drifting
    steps: |
      <think>
      Peanut butter is on slot 4 of shelf 2 and the user wants it in the cupboard.
      The cupboard is closed, so open it first while the hand is free.
      </think>
      1. Go to the cupboard and open it.
      2. Go to the pantry, grab the peanut butter then bring it to the cupboard.
      3. Set it down in the cupboard.
    goals: ["Open(cupboard)", "On(peanut_butter, cupboard)"]

  - id: pantry_f_17_terse_error
    steps: |
      1. Go to the pantry shelf.
      2. Pick up the olive oil.
      3. Go to the dining table.
      4. Pour some olive oil into the bowl.
      5. Place the olive oil on the dining table.
    goals: ["On(olive_oil, dining_table)"]
    errors: true

  - id: pantry_f_18_chatty
    steps: |
      Sure, here's how to get the can out of the cupboard and into the pantry:
      1. Go to the cupboard.
      2. Open the cupboard.
      3. Pick up the silver can.
      4. Go to the pantry.
      5. Place it on slot 3 of shelf 2. (It fits in with the other cans there.)
      Done!
    goals: ["Open(cupboard)", "On(can, shelf_2_slot_3)"]

  - id: pantry_f_19_markdown
    steps: |
      ### Plan

      | # | Step |
      |---|------|
      | 1 | Go to the dining table |
      | 2 | Pick up the blue cup |
      | 3 | Go to the wall shelf |
      | 4 | Place the cup on the wall shelf |
      | 5 | Pick up the tape |
      | 6 | Place the tape on the dining table |
    goals: ["On(cup_blue, wall_shelf)", "On(tape, dining_table)"]

  - id: pantry_f_20_drifting_error
    steps: |
      Reasoning: the user wants toast on the dining table. The bread is in the bread bin, which is closed.
      1. Go to the kitchen counter; open the bread bin.
      2. Grab the bread.
      3. Toast the bread.
      4. Set the bread down on the dining table.
    goals: ["Open(bread_bin)", "On(bread, dining_table)"]
    errors: true

  - id: pantry_f_21_terse
    steps: |
      1. Go to the pantry.
      2. Pick up the green soda can.
      3. Place it on shelf 2 slot 3.
      4. Pick up the red soda can.
      5. Place it on shelf 1 slot 4.
    goals: ["On(soda_can_green, shelf_2_slot_3)", "On(soda_can_red, shelf_1_slot_4)"]

  - id: pantry_f_22_chatty_error
    steps: |
      Okay! Here's the plan:
      1. Go to the fridge.
      2. Open the fridge. (The milk is kept there.)
      3. Pick up the milk.
      4. Place it on the dining table.
      5. Go to the kitchen counter.
      6. Pick up the hot sauce.
      7. Place it on the dining table.
      Breakfast is served!
    goals: ["On(hot_sauce, dining_table)"]
    errors: true

  - id: pantry_f_23_markdown
    steps: |
      **Steps (JSON):**
      ```json
      ["Go to the pantry shelf", "Pick up the chips", "Place the chips on the third slot of the bottom shelf", "Go to the kitchen"]
      ```
    goals: ["On(chips, shelf_1_slot_3)", "Near(kitchen)"]

  - id: pantry_f_24_drifting
    steps: |
      1. Go to the kitchen counter, grab the dish soap (dish_soap).
      2. Bring the soap to the pantry and place it on slot 2 of shelf 1.
      Wait - slot 2 of shelf 1 is taken by the paper towels. Instead:
      1. Go to the kitchen counter, grab the dish soap (dish_soap).
      2. Bring the soap to the pantry and place it on slot 4 of shelf 1.
    goals: ["On(dish_soap, shelf_1_slot_4)"]

  - id: pantry_f_25_terse_error
    steps: |
      1. Go to the kitchen.
      2. Pick up the red one.
      3. Place it on the wall shelf.
      4. Pick up the glue.
      5. Place it on the kitchen counter.
    goals: ["On(glue, counter)"]
    errors: true

  - id: pantry_f_26_chatty
    steps: |
      Sure! Let's clear the dining table.
      1. Go to the dining table.
      2. Pick up the blue cup, the bowl and the strawberry jam, one at a time.
      3. Go to the kitchen counter.
      4. Place all of them on the kitchen counter, please.
      The dining table is now clear.
    goals: ["On(cup_blue, counter)", "On(bowl, counter)", "On(jam, counter)"]

  - id: pantry_f_27_markdown_error
    steps: |
      **Steps**
      - Go to the cupboard.
      - Open the cupboard.
      - Pick up the sponge.
      - Close the cupboard.
      - Place the sponge on the kitchen counter.
    goals: ["Open(cupboard)", "On(sponge, counter)"]
    errors: true

  - id: pantry_f_28_drifting
    steps: |
      Plan: swap the rice and the cereal, and fill the gap on the top shelf with the olive oil.
      1. Move the cereal (cereal) from slot 1 of shelf 3 to slot 3 of shelf 1.
      2. Then move the rice from slot 1 of shelf 1 to slot 1 of shelf 3; pick up the olive oil and place it on slot 2 of shelf 3.
    goals: ["On(cereal, shelf_1_slot_3)", "On(rice, shelf_3_slot_1)", "On(olive_oil, shelf_3_slot_2)"]
