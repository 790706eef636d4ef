scene: eval/parser_maps/stockroom.xml
lists:
  - id: stockroom_r_01_terse
    steps: |
      1. Go to the storage rack.
      2. Pick up the spray.
      3. Go to the checkout counter.
      4. Place it on position 3 of the checkout counter.
    goals: ["On(spray, checkout_position_3)"]

  - id: stockroom_r_02_terse_error
    errors: true
    steps: |
      1. Go to the fruit stand.
      2. Pick up the squash.
      3. Go to the display shelf.
      4. Place it on position 3 of layer 1 of the display shelf.
      5. Pick up the banana.
      6. Place the banana on position 2 of layer 2 of the display shelf.
      7. Go to the stockroom.
    goals: ["On(squash, display_position_13)", "Near(stockroom)"]

  - id: stockroom_r_03_chatty
    steps: |
      Sure thing! Let's move the bakery items over to the display shelf:

      1. Go to the bread shelf. (Both items are on top of it.)
      2. Pick up the bread. (The loaf, not the roll.)
      3. Go to the display shelf.
      4. Place it on position 2 of layer 2 of the display shelf. (This spot is empty.)
      5. Go to the bread shelf.
      6. Pick up the roll.
      7. Go to the display shelf.
      8. Place it on position 3 of layer 2 of the display shelf.

      That's it! The bread shelf will be empty afterwards, ready for fresh stock.
    goals: ["On(bread, display_position_22)", "On(roll, display_position_23)"]

  - id: stockroom_r_04_markdown
    steps: |
      ## Restocking plan

      **Step 1.** Go to the **storage rack**.
      **Step 2.** Pick up the **bag of rice**.
      **Step 3.** Go to the **display shelf**.
      **Step 4.** Place it on **position 3 of layer 1 of the display shelf**.
      **Step 5.** Go to the **stockroom**.
    goals: ["On(rice_bag, display_position_13)", "Near(stockroom)"]

  - id: stockroom_r_05_drifting
    steps: |
      1. go to storage_rack, pick up [spray] from [rack_slot_6]
      2. move to packing_table and drop it there
      3. then grab toilet_paper from rack_slot_5 and put it on rack_slot_3
    goals: ["On(spray, packing_table)", "On(toilet_paper, rack_slot_3)"]

  - id: stockroom_r_06_reasoning
    steps: |
      <think>
      The user wants the coffee and the tea taken to the packing table for repricing.
      Coffee: position 2 of layer 1 of the display shelf. Tea: position 1 of layer 2 of the display shelf.
      The robot is in the stockroom. It holds one thing at a time, so two trips.
      Draft: 1. pick up the coffee 2. place it on the packing table 3. pick up the tea 4. place it on the packing table
      Missing the go-to steps, add them.
      </think>
      Final answer:
      1. Go to the display shelf.
      2. Pick up the coffee.
      3. Go to the packing table.
      4. Place it on the packing table.
      5. Go to the display shelf.
      6. Pick up the tea.
      7. Go to the packing table.
      8. Place it on the packing table.
    goals: ["On(coffee, packing_table)", "On(tea, packing_table)"]

  - id: stockroom_r_07_terse
    steps: |
      1. Go to the storage rack.
      2. Pick up the tomato tin.
      3. Place it on rack slot 3.
      4. Pick up the olive oil.
      5. Go to the display shelf.
      6. Place it on display position 22.
    goals: ["On(tomato_tin, rack_slot_3)", "On(olive_oil, display_position_22)"]

  - id: stockroom_r_08_chatty_error
    errors: true
    steps: |
      Happy to help! Here's the plan:

      1. Go to the loading bay.
      2. Pick up the pack of water. (It's on the trolley.)
      3. Go to the shop floor.
      4. Place it on position 3 of the checkout counter.
      5. Go to the cold storage room. (to check the temperature)
      6. Go to the stockroom.

      Let me know if you need anything else!
    goals: ["On(water_pack, checkout_position_3)", "Near(stockroom)"]

  - id: stockroom_r_09_markdown_error
    errors: true
    steps: |
      ### Steps

      | Step | Action  | Object  | Place                              |
      |------|---------|---------|------------------------------------|
      | 1    | Go to   |         | chiller                            |
      | 2    | Open    | chiller |                                    |
      | 3    | Pick up | butter  |                                    |
      | 4    | Place   | butter  | position 3 of the chiller          |
      | 5    | Pick up | milk    |                                    |
      | 6    | Go to   |         | checkout counter                   |
      | 7    | Place   | milk    | position 3 of the checkout counter |
    goals: ["Open(chiller)", "On(milk, checkout_position_3)"]

  - id: stockroom_r_10_drifting_error
    errors: true
    steps: |
      1. go to the checkout countr
      2. take the can and put it in the returns bin
      3. go to the display shelf, pick up the box of cerial
      4. go back to the checkout counter and put it on postion 3 of the checkout counter
    goals: ["On(cereal, checkout_position_3)"]

  - id: stockroom_r_11_reasoning
    steps: |
      Analysis: The user says "put the pack on the pallet". The map has a pack of toilet paper (rack slot 5) and a pack of water (on the trolley). I cannot tell which one is meant.

      Answer:
      QUESTION: Which pack should go on the pallet: the pack of toilet paper or the pack of water?
    goals: []

  - id: stockroom_r_12_terse
    steps: |
      1. Go to the shop floor.
      2. Open the ice cream freezer.
      3. Pick up the ice cream.
      4. Go to the stockroom.
    goals: ["Open(freezer)", "Holding(ice_cream)", "Near(stockroom)"]

  - id: stockroom_r_13_chatty
    steps: |
      Great, I can do that! One thing first, though: there are two apples on the fruit stand, a red one and a green one.

      QUESTION: Should I move the red apple or the green apple to the checkout counter?
    goals: []

  - id: stockroom_r_14_markdown
    steps: |
      Steps for the robot:

      ```json
      ["Go to the packing table.", "Pick up the wrap.", "Go to the loading bay.", "Place it on the pallet.", "Go to the packing table.", "Pick up the tape.", "Go to the loading bay.", "Place it on the pallet."]
      ```
    goals: ["On(wrap, pallet)", "On(tape, pallet)"]

  - id: stockroom_r_15_drifting
    steps: |
      1. go to the fruit stand and take the green apple
      2. carry it to the display shelf and set it down on the only free spot on layer 1 of the display shelf
      3. now the red apple too: fetch it and put it on the spot right above that one (layer 2, position 3)
      4. both apples on display, go back to the stockroom
    goals: ["On(apple_green, display_position_13)", "On(apple_red, display_position_23)", "Near(stockroom)"]

  - id: stockroom_r_16_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants the squash at the checkout and the bruised apple thrown into the returns bin.
      The squash and the apple are both on the fruit stand. Checkout position 3 is free.
      </think>
      Answer:
      1. Go to the fruit stand.
      2. Pick up the squash.
      3. Go to the checkout counter.
      4. Place it on position 3 of the checkout counter.
      5. Go to the fruit stand.
      6. Pick up the apple, carry it to the loading bay and place it in the returns bin.
      7. Go to the stockroom.
    goals: ["On(squash, checkout_position_3)", "Near(stockroom)"]

  - id: stockroom_r_17_terse_error
    errors: true
    steps: |
      1. Go to the packing table.
      2. Pick up the tape.
      3. Go to the loading bay.
      4. Place it on the trolley.
      5. Tape the red crate shut.
      6. Pick up the blue crate.
      7. Place it on the trolley.
    goals: ["On(tape, trolley)", "On(crate_blue, trolley)"]

  - id: stockroom_r_18_chatty
    steps: |
      Alright! Here is the plan to move the eggs into the chiller:

      1. Go to the chiller.
      2. Open the chiller. (The door is closed.)
      3. Go to the lidded crate.
      4. Open the lidded crate.
      5. Pick up the carton of eggs. (It's inside the crate.)
      6. Go to the chiller.
      7. Place it on position 2 of the chiller. (next to the yogurt)

      Correction: step 7 should be "Place it on position 3 of the chiller", since position 2 of the chiller is taken by the yogurt.

      Hope this helps!
    goals: ["Open(chiller)", "Open(lidded_crate)", "On(egg_carton, chiller_position_3)"]

  - id: stockroom_r_19_markdown
    steps: |
      # Plan

      ## Frozen goods

      1. **Go to** the ice cream freezer
         - it is on the shop floor
      2. **Open** the ice cream freezer
      3. **Pick up** the ice cream
         - the tub is inside the freezer
      4. **Go to** the chiller
         - in the stockroom
      5. **Open** the chiller
      6. **Place** it on position 3 of the chiller
    goals: ["Open(freezer)", "Open(chiller)", "On(ice_cream, chiller_position_3)"]

  - id: stockroom_r_20_drifting_error
    errors: true
    steps: |
      1. Go to the loading bay, pick up the red crate.
      2. Bring the red crate to the stockroom and put it on rack slot 3 - sorry, on the packing table.
      3. Grab the bottle of olive oil and put it on rack slot 7.
      4. Go to the shop floor.
    goals: ["On(crate_red, packing_table)", "Near(shop_floor)"]

  - id: stockroom_r_21_reasoning
    steps: |
      <think>
      Request: put the eggs in the chiller and bring the bag of rice to the checkout.
      The eggs are the carton of eggs inside the lidded crate, which is closed. The chiller is closed too.
      Chiller: position 1 has the milk, position 2 the yogurt, position 3 is free.
      The bag of rice is on rack slot 1. Position 3 of the checkout counter is free.
      Draft:
      1. Open the lidded crate
      2. Pick up the carton of eggs
      3. Place it on position 1 of the chiller
      No: position 1 of the chiller is taken and the chiller is closed. Open the chiller first, use position 3.
      </think>
      Answer:
      1. Go to the chiller.
      2. Open the chiller.
      3. Go to the lidded crate.
      4. Open the lidded crate.
      5. Pick up the carton of eggs.
      6. Go to the chiller.
      7. Place it on position 3 of the chiller.
      8. Go to the storage rack.
      9. Pick up the bag of rice.
      10. Go to the checkout counter.
      11. Place it on position 3 of the checkout counter.
    goals: ["Open(chiller)", "Open(lidded_crate)", "On(egg_carton, chiller_position_3)", "On(rice_bag, checkout_position_3)"]

  - id: stockroom_r_22_terse
    steps: |
      1. Go to the chiller.
      2. Open the chiller.
      3. Pick up the yogurt.
      4. Place it on position 3 of the chiller.
      5. Pick up the milk.
      6. Go to the checkout counter.
      7. Place it on position 3 of the checkout counter.
    goals: ["Open(chiller)", "On(yogurt, chiller_position_3)", "On(milk, checkout_position_3)"]

  - id: stockroom_r_23_chatty_error
    errors: true
    steps: |
      Okay! Here's what I'd do:

      1. Go to the loading bay.
      2. Pick up the pack of water. (from the trolley)
      3. Place it on the pallet.
      4. Pick up the crate and place it in the returns bin. (the bin is empty)
      5. Go to the stockroom.

      The loading bay will be a bit tidier after this.
    goals: ["On(water_pack, pallet)", "Near(stockroom)"]

  - id: stockroom_r_24_markdown_error
    errors: true
    steps: |
      **Plan**

      ```
      1. Go to the fruit stand.
      2. Pick up the red apple.
      3. Go to the checkout counter.
      4. Place it on position 3 of the checkout counter.
      5. Weigh the squash on the scale.
      6. Go to the fruit stand.
      ```
    goals: ["On(apple_red, checkout_position_3)", "Near(fruit_stand)"]

  - id: stockroom_r_25_drifting
    steps: |
      1. open chiller
      2. grab milk
      oops wrong order, the robot has to be at the chiller first. again:
      1. go to the chiller
      2. open the chiller
      3. grab the milk, set it down on rack slot 3
      4. go to the loading bay
    goals: ["Open(chiller)", "On(milk, rack_slot_3)", "Near(loading_bay)"]

  - id: stockroom_r_26_drifting_error
    errors: true
    steps: |
      - go to bread shelf
      - roll the bread over to the fruit stand
      - pick up the roll, drop it on the fruit stand
      - squash the empty boxes
      - go to the loading bay
    goals: ["On(roll, fruit_stand)", "Near(loading_bay)"]

  - id: stockroom_r_27_reasoning_error
    errors: true
    steps: |
      Plan: The customer wants to buy the box of cereal, so it goes to the checkout counter and gets scanned.
      Reasoning: The box of cereal is on position 1 of layer 1 of the display shelf; position 3 of the checkout counter is free.

      Final answer:
      1. Go to the display shelf.
      2. Pick up the box of cereal.
      3. Go to the checkout counter.
      4. Place it on position 3 of the checkout counter.
      5. Scan the box of cereal.
      6. Go to the stockroom.
    goals: ["On(cereal, checkout_position_3)", "Near(stockroom)"]

  - id: stockroom_r_28_chatty
    steps: |
      No problem, here's the plan to put the cans away:

      1. Go to the chiller.
      2. Open the chiller.
      3. Go to the checkout counter.
      4. Pick up the red can. (position 1 of the checkout counter)
      5. Go to the chiller.
      6. Place it on position 3 of the chiller.
      7. Go to the checkout counter.
      8. Pick up the green can.
      9. Go to the loading bay.
      10. Place it in the returns bin. (It looked dented.)
      11. Go to the shop floor.

      All done! Let me know if you need anything else.
    goals: ["Open(chiller)", "On(can_red, chiller_position_3)", "On(can_green, returns_bin)", "Near(shop_floor)"]
