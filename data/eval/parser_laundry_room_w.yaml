scene: eval/parser_maps/laundry_room.xml
lists:
  - id: laundry_room_w_01_terse
    steps: |
      1. Go to the laundry basket.
      2. Pick up the blue towel.
      3. Go to the towel rail.
      4. Place it on the towel rail.
    goals: ["On(towel_1, towel_rail)"]

  - id: laundry_room_w_02_terse_error
    errors: true
    steps: |
      1. Go to the folding table.
      2. Pick up the black sock.
      3. Place it in the basket.
      4. Pick up the white sock.
      5. Place it on position 5 of the folding table.
    goals: ["On(sock_2, table_position_5)"]

  - id: laundry_room_w_03_terse
    steps: |
      1. Pick up sock 2.
      2. Place it on table position 6.
      3. Pick up lint roller.
      4. Place it on bottom shelf slot 3.
      5. Go to hall table.
    goals: ["On(sock_2, table_position_6)", "On(lint_roller, bottom_shelf_slot_3)", "Near(hall_table)"]

  - id: laundry_room_w_04_terse_error
    errors: true
    steps: |
      1. Go to the ironing board.
      2. Iron the pillowcase.
      3. Pick up the pillowcase.
      4. Place it on position 5 of the folding table.
    goals: ["On(pillowcase, table_position_5)"]

  - id: laundry_room_w_05_terse
    steps: |
      1. Open the dryer.
      2. Pick up the white towel.
      3. Place it on the towel rail.
      4. Open the washer.
      5. Pick up the shirt.
      6. Place it in the dryer.
    goals: ["Open(dryer)", "On(towel_2, towel_rail)", "Open(washer)", "On(shirt, dryer)"]

  - id: laundry_room_w_06_terse
    steps: |
      1. Go to the wall shelf.
      2. Pick up the brush.
      3. Go to the hall table.
      4. Place it on the hall table.
      5. Pick up the scoop.
    goals: ["On(brush, hall_table)", "Holding(scoop)"]

  - id: laundry_room_w_07_chatty
    steps: |
      Sure thing! Here's how the robot can get the ironing set up:

      1. Go to the hallway. (the press cloth is on the hall table)
      2. Pick up the press cloth.
      3. Go to the ironing board.
      4. Place it on the top of the ironing board. (next to the pillowcase)
      5. Go to the wall shelf.
      6. Pick up the starch spray.
      7. Go to the ironing board.
      8. Place it on the top of the ironing board.

      Happy ironing!
    goals: ["On(press_cloth, ironing_board_top)", "On(starch_spray, ironing_board_top)"]

  - id: laundry_room_w_08_chatty_error
    errors: true
    steps: |
      Okay! Here's a plan to freshen up the sweater:

      1. Go to the hallway.
      2. Pick up the wool sweater. (it's in the wicker basket)
      3. Go to the folding table.
      4. Place it on position 6 of the folding table.
      5. Brush the wool sweater. (gently, to lift the lint)
      6. Pick up the lint roller.
      7. Place it on position 5 of the folding table.

      That should keep it looking nice!
    goals: ["On(sweater, table_position_6)", "On(lint_roller, table_position_5)"]

  - id: laundry_room_w_09_chatty
    steps: |
      Here you go! Steps to put the supplies away:

      1. Open the supply cupboard. (it's closed)
      2. Go to the folding table.
      3. Pick up the stain remover.
      4. Go to the supply cupboard.
      5. Place it on position 3 of the supply cupboard.
      6. Go to the wall shelf.
      7. Pick up the fabric softener.
      8. Place it on slot 3 of the bottom shelf.

      Correction: step 8 should be "Place it on slot 4 of the top shelf."

      Let me know if there's anything else!
    goals: ["Open(supply_cupboard)", "On(stain_remover, cupboard_position_3)", "On(softener, top_shelf_slot_4)"]

  - id: laundry_room_w_10_chatty
    steps: |
      I'd love to help with that! There are two towels, though, a blue one in the laundry basket and a white one in the dryer, and I don't want to grab the wrong one.

      QUESTION: Which towel should I hang on the towel rail, the blue one or the white one?
    goals: []

  - id: laundry_room_w_11_chatty_error
    errors: true
    steps: |
      Absolutely, here is the plan for the wash:

      1. Open the washer.
      2. Go to the laundry basket.
      3. Pick up the jeans.
      4. Go to the washer.
      5. Place them in the washer. (together with the green shirt)
      6. Go to the wall shelf.
      7. Pick up the bottle of vinegar. (for softer jeans)

      That's everything for a fresh load!
    goals: ["Open(washer)", "On(jeans, washer)"]

  - id: laundry_room_w_12_chatty
    steps: |
      No problem, here's what the robot should do:

      1. Go to the drying rack.
      2. Pick up the red hanger.
      3. Go to the towel rail.
      4. Place it on the towel rail. (it's easier to reach there)
      5. Go to the folding table.

      Hope that helps!
    goals: ["On(hanger_1, towel_rail)", "Near(folding_table)"]

  - id: laundry_room_w_13_markdown
    steps: |
      ## Start a wash

      **Steps:**

      1. **Open** the washer.
      2. **Go to** the wall shelf.
      3. **Pick up** the **laundry detergent**.
      4. **Go to** the folding table.
      5. **Place** it on **position 6 of the folding table**.
      6. **Go to** the washer.
    goals: ["Open(washer)", "On(detergent, table_position_6)", "Near(washer)"]

  - id: laundry_room_w_14_markdown_error
    errors: true
    steps: |
      ### Steps

      | # | Step |
      |---|------|
      | 1 | Go to the hallway |
      | 2 | Pick up the scoop |
      | 3 | Go to the laundry room |
      | 4 | Place the scoop in the detergent drawer |
      | 5 | Pick up the box of clothespins |
      | 6 | Place it on the drying rack |
    goals: ["On(clothespins, drying_rack)"]

  - id: laundry_room_w_15_markdown
    steps: |
      ```json
      ["Go to the drying rack.", "Pick up hanger 2.", "Place it on the towel rail.", "Pick up towel 1.", "Place it on the drying rack."]
      ```
    goals: ["On(hanger_2, towel_rail)", "On(towel_1, drying_rack)"]

  - id: laundry_room_w_16_markdown_error
    errors: true
    steps: |
      # Tidy the drying rack

      - **Hangers**
        - Move the hanger from the drying rack to the towel rail.
      - **Pillowcase**
        - Go to the ironing board.
        - Pick up the pillowcase.
        - Place it on the drying rack.
    goals: ["On(pillowcase, drying_rack)"]

  - id: laundry_room_w_17_markdown
    steps: |
      Plan:

      ```
      1. Go to the hallway.
      2. Pick up the wool sweater.
      3. Go to the laundry room.
      4. Place it on position 5 of the folding table.
      5. Go to the hallway.
      ```
    goals: ["On(sweater, table_position_5)", "Near(hallway)"]

  - id: laundry_room_w_18_drifting
    steps: |
      1. goto laundry_basket
      2. grab towel_1
      3. drop it on [drying_rack]
      4. take jeans -> drying_rack too
      5. fetch press_cloth from hall_table and set it down on ironing_board_top
    goals: ["On(towel_1, drying_rack)", "On(jeans, drying_rack)", "On(press_cloth, ironing_board_top)"]

  - id: laundry_room_w_19_drifting_error
    errors: true
    steps: |
      1. move the white sock from the folding table to the laundry basket
      2. move the red sock to the laundry basket
      3. move the stain remover from position 4 of the folding table to slot 4 of the top shelf
    goals: ["On(sock_2, laundry_basket)", "On(stain_remover, top_shelf_slot_4)"]

  - id: laundry_room_w_20_drifting
    steps: |
      1. open the supply cuboard
      2. pick up the bottle of bleech
      3. put it in the empty slot next to the fabric softner on the top shelf
      4. take the box of dryer sheets and put it in the free spot right beside the stain remover on the folding table
    goals: ["Open(supply_cupboard)", "On(bleach, top_shelf_slot_4)", "On(dryer_sheets, table_position_5)"]

  - id: laundry_room_w_21_drifting_error
    errors: true
    steps: |
      1. Open the washer
      2. Pick up the shirt and put it in the dryer, no wait, put it on the drying rack
      3. Pick up the black sock and put it in the washer
      4. Start the washer on a cold cycle
    goals: ["Open(washer)", "On(shirt, drying_rack)", "On(sock_1, washer)"]

  - id: laundry_room_w_22_drifting
    steps: |
      1. go to the ironing board
      2. pick up the iron
      3.

      sorry, let me redo that:
      1. go to the ironing board
      2. pick up the iron
      3. put it on slot 3 of the bottom shelf
      4. go back to the ironing board
    goals: ["On(iron, bottom_shelf_slot_3)", "Near(ironing_board)"]

  - id: laundry_room_w_23_drifting_error
    errors: true
    steps: |
      1. grab the box of clothespins, carry it to the hallway and set it down on the hall table
      2. bring the towel to the towel rail
      3. fetch the measuring cup and drop it in the wicker basket
    goals: ["On(clothespins, hall_table)", "On(measuring_cup, wicker_basket)"]

  - id: laundry_room_w_24_reasoning
    steps: |
      <think>
      The user wants the iron moved off the ironing board onto the folding table, and then a hanger in hand for the shirt. The black hanger is on the drying rack. Positions 5 and 6 of the folding table are free.
      </think>

      Final answer:
      1. Go to the ironing board.
      2. Pick up the iron.
      3. Go to the folding table.
      4. Place it on position 6 of the folding table.
      5. Go to the drying rack.
      6. Pick up the black hanger.
    goals: ["On(iron, table_position_6)", "Holding(hanger_2)"]

  - id: laundry_room_w_25_reasoning_error
    errors: true
    steps: |
      Analysis: The user wants the cleaning supplies stored away. The supply cupboard is closed and has three positions; positions 1 and 2 hold the bottle of bleach and the box of dryer sheets, so only position 3 is free. The stain remover goes there. The starch spray can go in the cabinet under the sink.

      Final answer:
      1. Open the supply cupboard.
      2. Pick up the stain remover.
      3. Place it on position 3 of the supply cupboard.
      4. Pick up the starch spray.
      5. Place it in the cabinet under the sink.
    goals: ["Open(supply_cupboard)", "On(stain_remover, cupboard_position_3)"]

  - id: laundry_room_w_26_reasoning
    steps: |
      <think>
      "Put the sock away": there is a black sock on position 1 and a white sock on position 2 of the folding table. I can't tell which one the user means, so I should ask rather than guess.
      </think>

      QUESTION: Which sock should I put away, the black one or the white one?
    goals: []

  - id: laundry_room_w_27_reasoning
    steps: |
      <think>
      1. Go to the hallway.
      2. Pick up the wool sweater.
      3. Open the dryer.
      4. Place it in the dryer.
      No: wool shrinks in a dryer. It should air-dry on the drying rack instead.
      </think>

      Final answer:
      1. Go to the hallway.
      2. Pick up the wool sweater.
      3. Go to the drying rack.
      4. Place it on the drying rack.
    goals: ["On(sweater, drying_rack)"]

  - id: laundry_room_w_28_reasoning_error
    errors: true
    steps: |
      Plan: first put the pillowcase into the laundry basket, then take the blue item from the laundry basket for the user.

      Answer:
      1. Go to the ironing board.
      2. Pick up the pillowcase.
      3. Go to the laundry basket.
      4. Place it in the laundry basket.
      5. Pick up the blue item in the laundry basket.
    goals: ["On(pillowcase, laundry_basket)"]
