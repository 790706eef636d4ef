scene: eval/parser_maps/restaurant_kitchen.xml
lists:
  # ---------------------------------------------------------------- terse
  - id: restaurant_kitchen_ab_01_terse
    steps: |
      1. Go to the heat lamp shelf.
      2. Pick up the burger.
      3. Go to the pass.
      4. Place it on position 1 of the pass.
      5. Go to the heat lamp shelf.
      6. Pick up the bowl of soup.
      7. Go to the pass.
      8. Place it on position 3 of the pass.
    goals: ["On(burger, pass_position_1)", "On(bowl_of_soup, pass_position_3)"]

  - id: restaurant_kitchen_ab_02_terse
    steps: |
      1. Go to the plate shelf.
      2. Pick up plate white.
      3. Go to the pass.
      4. Place it on pass position 4.
      5. Go to the prep table.
      6. Pick up squeeze bottle yellow.
      7. Go to the pass.
      8. Place it on pass position 6.
    goals: ["On(plate_white, pass_position_4)", "On(squeeze_bottle_yellow, pass_position_6)"]

  - id: restaurant_kitchen_ab_03_terse_error
    errors: true
    steps: |
      1. Go to the stove.
      2. Pick up the stock pot.
      3. Place it on burner 4 of the stove.
      4. Go to the heat lamp shelf.
      5. Pick up the basket of fries.
      6. Place it on slot 5 of the heat lamp shelf.
    goals: ["On(stock_pot, burner_4)"]

  - id: restaurant_kitchen_ab_04_terse
    steps: |
      1. Go to the prep table.
      2. Pick up the box of eggs.
      3. Go to the walk-in fridge.
      4. Open the walk-in fridge.
      5. Place it on shelf 4 of the walk-in fridge.
      6. Go to the hot line.
    goals: ["Open(walk_in_fridge)", "On(box_of_eggs, walk_in_shelf_4)", "Near(hot_line)"]

  - id: restaurant_kitchen_ab_05_terse_error
    errors: true
    steps: |
      1. Go to the dish pit.
      2. Open the dishwasher.
      3. Pick up the glass.
      4. Place it on slot 4 of the dish rack.
      5. Run the dishwasher.
      6. Go to the hot line.
    goals: ["Open(dishwasher)", "On(glass, dish_rack_slot_4)", "Near(hot_line)"]

  - id: restaurant_kitchen_ab_06_terse
    steps: |
      1. Go to the dish pit.
      2. Pick up the scoop.
      3. Go to the pass.
      4. Place it on position 3 of the pass.
      5. Go to the prep table.
      6. Pick up the whisk.
    goals: ["On(scoop, pass_position_3)", "Holding(whisk)"]

  # ---------------------------------------------------------------- chatty
  - id: restaurant_kitchen_ab_07_chatty
    steps: |
      Sure! Table 12's order is up, so here's how to get it onto the pass:

      1. Go to the heat lamp shelf. (The food is keeping warm there.)
      2. Pick up the basket of fries.
      3. Go to the pass.
      4. Place it on position 4 of the pass. (Right beside the red squeeze bottle.)
      5. Go to the heat lamp shelf.
      6. Pick up the burger.
      7. Go to the pass.
      8. Place it on position 3 of the pass. [next to the fries]

      Order up! Let me know if anything else needs to go out.
    goals: ["On(basket_of_fries, pass_position_4)", "On(burger, pass_position_3)"]

  - id: restaurant_kitchen_ab_08_chatty
    steps: |
      Here you go, this gets the prep table ready for the dinner service:

      1. Go to the walk-in fridge.
      2. Open the walk-in fridge.
      3. Pick up the butter.
      4. Go to the prep table.
      5. Place it on the top of the prep table.
      6. Go to the walk-in fridge.
      7. Pick up the cream.
      8. Go to the prep table.
      9. Place it on the top of the prep table.

      Correction: step 7 should be "Pick up the rack of lamb". The cream stays in the fridge; it's the lamb that needs prepping.
    goals: ["Open(walk_in_fridge)", "On(butter, prep_table_top)", "On(rack_of_lamb, prep_table_top)"]

  - id: restaurant_kitchen_ab_09_chatty
    steps: |
      Happy to help plate this up! One thing first: there are two plates in the kitchen, a white one on the plate shelf and a black one in the dish rack, and I'm not sure which one you want on the pass.

      QUESTION: Should I bring the white plate or the black plate to the pass?
    goals: []

  - id: restaurant_kitchen_ab_10_chatty_error
    errors: true
    steps: |
      No problem, mise en place coming right up!

      1. Go to the prep table.
      2. Pick up the spatula. (for flipping the burgers)
      3. Go to the pass.
      4. Place the spatula on position 6 of the pass.
      5. Go to the prep table.
      6. Pick up the ladle.
      7. Go to the stove.
      8. Place it on burner 3 of the stove. (next to the pan)

      Now the line cook has everything within reach. Good luck with the rush!
    goals: ["On(ladle, burner_3)"]

  - id: restaurant_kitchen_ab_11_chatty_error
    errors: true
    steps: |
      Sure thing! Here's the setup for the prep station:

      1. Go to the prep table.
      2. Pick up the cutting board. [the clean one]
      3. Go to the dish pit.
      4. Place the cutting board on slot 5 of the dish rack.
      5. Go to the walk-in fridge.
      6. Open the walk-in fridge.
      7. Pick up the rack of lamb.
      8. Go to the prep table.
      9. Place it on the top of the prep table. [ready for trimming]

      The lamb is ready for butchering whenever you are!
    goals: ["Open(walk_in_fridge)", "On(rack_of_lamb, prep_table_top)"]

  - id: restaurant_kitchen_ab_12_chatty
    steps: |
      Of course! Here's how to unload the dishwasher and set the pass:

      1. Go to the dishwasher. [it's in the dish pit]
      2. Open the dishwasher.
      3. Pick up the glass.
      4. Go to the pass.
      5. Place it on position 1 of the pass. (for the bar order)
      6. Go to the dish pit.
      7. Pick up the black plate. (from the dish rack)
      8. Go to the pass.
      9. Place it on position 6 of the pass.

      That's everything, the pass is set!
    goals: ["Open(dishwasher)", "On(glass, pass_position_1)", "On(plate_black, pass_position_6)"]

  # ---------------------------------------------------------------- markdown
  - id: restaurant_kitchen_ab_13_markdown
    steps: |
      ### Restock the salt at the pass

      **1. Go to** the spice cabinet
      **2. Open** the spice cabinet
      **3. Pick up** the salt
         - it is on the left side of the cabinet
      **4. Go to** the pass
      **5. Place** it on **position 3 of the pass**
    goals: ["Open(spice_cabinet)", "On(salt, pass_position_3)"]

  - id: restaurant_kitchen_ab_14_markdown
    steps: |
      | Step | Action   | Target                        |
      |:----:|----------|-------------------------------|
      | 1    | Go to    | plate shelf                   |
      | 2    | Pick up  | towel                         |
      | 3    | Go to    | pass                          |
      | 4    | Place on | position 1 of the pass        |
      | 5    | Go to    | heat lamp shelf               |
      | 6    | Pick up  | bowl of soup                  |
      | 7    | Place on | slot 3 of the heat lamp shelf |
    goals: ["On(towel, pass_position_1)", "On(bowl_of_soup, lamp_slot_3)"]

  - id: restaurant_kitchen_ab_15_markdown_error
    errors: true
    steps: |
      ```json
      [
        {"step": 1, "action": "go to", "target": "prep table"},
        {"step": 2, "action": "pick up", "target": "red cutting board"},
        {"step": 3, "action": "go to", "target": "dish pit"},
        {"step": 4, "action": "place", "target": "slot 5 of the dish rack"},
        {"step": 5, "action": "go to", "target": "prep table"},
        {"step": 6, "action": "pick up", "target": "box of eggs"},
        {"step": 7, "action": "go to", "target": "oven"},
        {"step": 8, "action": "place", "target": "oven"}
      ]
      ```
    goals: ["On(cutting_board_red, dish_rack_slot_5)"]

  - id: restaurant_kitchen_ab_16_markdown_error
    errors: true
    steps: |
      Here is the plan:

      ```
      1. Go to the heat lamp shelf.
      2. Turn on the heat lamp.
      3. Pick up the basket of fries.
      4. Go to the pass.
      5. Place it on position 1 of the pass.
      6. Go to the stove.
      7. Pick up the frying pan.
      8. Go to the dish pit.
      9. Place it on slot 4 of the dish rack.
      ```
    goals: ["On(basket_of_fries, pass_position_1)", "On(frying_pan, dish_rack_slot_4)"]

  - id: restaurant_kitchen_ab_17_markdown
    steps: |
      ## Task: prep the lamb

      1. **Go to** the walk-in fridge
      2. **Open** the walk-in fridge
      3. **Pick up** the rack of lamb
         - it is on shelf 3
      4. **Go to** the prep table
      5. **Place** it on the **top of the prep table**
      6. **Go to** the dish pit
      7. **Pick up** the tongs
         - from slot 2 of the dish rack
      8. **Go to** the prep table
      9. **Place** them on the **top of the prep table**
    goals: ["Open(walk_in_fridge)", "On(rack_of_lamb, prep_table_top)", "On(tongs, prep_table_top)"]

  # ---------------------------------------------------------------- drifting
  - id: restaurant_kitchen_ab_18_drifting
    steps: |
      1. go_to(heat_lamp_shelf)
      2. pick(bowl_of_soup)
      3. go_to(pass)
      4. place(bowl_of_soup, pass_position_4)
      5. go to [dish_pit]
    goals: ["On(bowl_of_soup, pass_position_4)", "Near(dish_pit)"]

  - id: restaurant_kitchen_ab_19_drifting_error
    errors: true
    steps: |
      1. go to the walk in fridge, open it
      2. take the cream and bring it to the prep table, set it down on top of the prep table
      3. then grab the plate n drop it on pass position 6
      4. open the spice cabinet n fetch the pepper grinder, put it on position 1 of the pass
    goals: ["Open(walk_in_fridge)", "On(cream, prep_table_top)", "Open(spice_cabinet)", "On(pepper_grinder, pass_position_1)"]

  - id: restaurant_kitchen_ab_20_drifting_error
    errors: true
    steps: |
      1. Go to teh prep table.
      2. Pick up teh wisk.
      3. Go to dish pit, open the dishwasher and put the wisk inside
      4. Pick up the lobster n put it on burner 3
    goals: ["Open(dishwasher)", "On(whisk, dishwasher)"]

  - id: restaurant_kitchen_ab_21_drifting
    steps: |
      1. Move the burger from slot 2 of the heat lamp shelf to position 3 of the pass.
      2. Move the bowl of soup from the heat lamp shelf to the pass, in the free spot between the burger and the red squeeze bottle.
      3. Both are ready to go out now. Go to the dish pit.
    goals: ["On(burger, pass_position_3)", "On(bowl_of_soup, pass_position_4)", "Near(dish_pit)"]

  - id: restaurant_kitchen_ab_22_drifting_error
    errors: true
    steps: |
      1. go to stove
      2. pick up [frying_pan]
      3. place on the dish rak -- hmm scratch that, let me start over:
      1. go to the pass
      2. take the red squeeze bottle, move it to position 6 of the pass
      3. go to the stove, pick up the frying pan
      4. put it in the sink
    goals: ["On(squeeze_bottle_red, pass_position_6)"]

  - id: restaurant_kitchen_ab_23_drifting
    steps: |
      step 1: open the spice cabinet
      step 2: grab the salt, set it down on the top of the prep table
      step 3: same with the pepper grinder
      step 4: then go back to hot line
    goals: ["Open(spice_cabinet)", "On(salt, prep_table_top)", "On(pepper_grinder, prep_table_top)", "Near(hot_line)"]

  # ---------------------------------------------------------------- reasoning
  - id: restaurant_kitchen_ab_24_reasoning
    steps: |
      <think>
      The chef wants the mustard-coloured squeeze bottle at the pass. There are two squeeze bottles: the red one is already on position 5 of the pass, the yellow one is on the prep table. So I need the yellow one.
      Draft:
      1. Go to the prep table.
      2. Pick up the yellow squeeze bottle.
      3. Go to the pass.
      4. Place it on position 4 of the pass.
      Position 6 is at the end of the pass, out of the way of the plates; better use that.
      </think>
      Final answer:
      1. Go to the prep table.
      2. Pick up the yellow squeeze bottle.
      3. Go to the pass.
      4. Place it on position 6 of the pass.
    goals: ["On(squeeze_bottle_yellow, pass_position_6)"]

  - id: restaurant_kitchen_ab_25_reasoning
    steps: |
      Analysis: The user says "put the cutting board in the dishwasher". There are two cutting boards on the prep table, a green one and a red one, and the request does not say which. The dishwasher is closed, which I could handle, but I cannot choose the board.
      Answer:
      QUESTION: Which cutting board should go in the dishwasher, the green one or the red one?
    goals: []

  - id: restaurant_kitchen_ab_26_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants the butter out for the sauce station and the dirty cutting board in the dishwasher. The butter is on shelf 1 of the walk-in fridge, which is closed. The dishwasher is closed too.
      </think>
      Plan:
      1. Go to the walk-in fridge.
      2. Open the walk-in fridge.
      3. Pick up the butter.
      4. Go to the prep table.
      5. Place it on the top of the prep table.
      6. Pick up the cutting board.
      7. Go to the dish pit.
      8. Open the dishwasher.
      9. Place the cutting board in the dishwasher.
    goals: ["Open(walk_in_fridge)", "On(butter, prep_table_top)", "Open(dishwasher)"]

  - id: restaurant_kitchen_ab_27_reasoning
    steps: |
      <think>
      "Bring a plate from the plate shelf to the pass, and get the frying pan off the stove into the dish rack." The only plate on the plate shelf is the white one; the black plate is in the dish rack. The frying pan is on burner 1.
      </think>
      Answer:
      1. Go to the plate shelf.
      2. Pick up the plate from the plate shelf.
      3. Go to the pass.
      4. Place it on position 3 of the pass.
      5. Go to the stove.
      6. Pick up the frying pan.
      7. Go to the dish pit.
      8. Place it on the dish rack.
    goals: ["On(plate_white, pass_position_3)", "On(frying_pan, dish_rack)"]

  - id: restaurant_kitchen_ab_28_reasoning_error
    errors: true
    steps: |
      Reasoning: The soup has been sitting under the heat lamp, so it should be stirred before it goes out. Stirring is not in my action list, but the chef asked for it. After that the soup goes to the end of the pass and I return to the line.
      Final answer:
      1. Go to the heat lamp shelf.
      2. Stir the bowl of soup.
      3. Pick up the bowl of soup.
      4. Go to the pass.
      5. Place it on position 6 of the pass.
      6. Go to the hot line.
    goals: ["On(bowl_of_soup, pass_position_6)", "Near(hot_line)"]
