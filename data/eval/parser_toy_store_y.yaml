scene: eval/parser_maps/toy_store.xml
lists:
  - id: toy_store_y_01_terse
    steps: |
      1. Go to shelf A.
      2. Pick up the white teddy bear.
      3. Go to the window display.
      4. Place it on the window display.
    goals: ["On(teddy_bear_2, window_display)"]
  - id: toy_store_y_02_terse
    steps: |
      1. Go to shelf B.
      2. Pick up toy car 2.
      3. Place it on shelf b slot 3.
      4. Pick up puzzle cube.
      5. Go to the checkout counter.
      6. Place it on top of the checkout counter.
      7. Go to the train table.
    goals: ["On(toy_car_2, shelf_b_slot_3)", "On(puzzle_cube, checkout_top)", "Near(train_table)"]
  - id: toy_store_y_03_terse_error
    errors: true
    steps: |
      1. Go to the glass display cabinet.
      2. Open the glass display cabinet.
      3. Pick up the porcelain doll.
      4. Place it on position 3 of the display cabinet.
      5. Go to shelf B.
      6. Pick up the yo-yo.
    goals: ["Open(glass_cabinet)", "On(porcelain_doll, cabinet_position_3)"]
  - id: toy_store_y_04_terse
    steps: |
      1. Go to the window display.
      2. Pick up the spinning top.
      3. Go to the checkout counter.
      4. Place it on top of the checkout counter.
      5. Pick up the whistle.
    goals: ["On(spinning_top, checkout_top)", "Holding(whistle)"]
  - id: toy_store_y_05_terse_error
    errors: true
    steps: |
      1. Go to the ball bin.
      2. Pick up the bouncy ball.
      3. Go to shelf A.
      4. Place it on slot 6 of shelf A.
      5. Go to the train table.
      6. Pick up the toy train.
      7. Place it on slot 3.
    goals: ["On(bouncy_ball, shelf_a_slot_6)"]
  - id: toy_store_y_06_terse
    steps: |
      1. Go to the stockroom.
      2. Open the storage bin.
      3. Pick up the play dough.
      4. Go to the sales floor.
      5. Place it in the bargain bin.
      6. Go to the stockroom.
    goals: ["Open(storage_bin)", "On(play_dough, bargain_bin)", "Near(stockroom)"]
  - id: toy_store_y_07_chatty
    steps: |
      Sure! Let's get the rubber duck ready for the customer at the register:

      1. Go to the bargain bin. (The duck is in there.)
      2. Pick up the rubber duck.
      3. Go to the checkout counter.
      4. Place it on top of the checkout counter. (Next to the whistle.)

      The customer can pay for it there. Have a great day!
    goals: ["On(rubber_duck, checkout_top)"]
  - id: toy_store_y_08_chatty
    steps: |
      Here you go! Restocking the red toy car:

      1. Go to shelf B.
      2. Pick up the red toy car. [it's on slot 1 of shelf B]
      3. Go to shelf A.
      4. Place it on slot 6 of shelf A.
      5. Go to the train table.

      Correction: step 4 should be "Place it on slot 3 of shelf A", since slot 3 is at eye level for kids.
    goals: ["On(toy_car_1, shelf_a_slot_3)", "Near(train_table)"]
  - id: toy_store_y_09_chatty_error
    errors: true
    steps: |
      Sure thing! Here's a fun setup for the window:

      1. Go to shelf A.
      2. Pick up the rattle. (It's the pink one on the lower layer.)
      3. Go to the window display.
      4. Place it on the window display.
      5. Spin the spinning top. (It will catch people's eye!)
      6. Go to the checkout counter.

      Let me know if you'd like any other changes.
    goals: ["On(rattle, window_display)", "Near(checkout_counter)"]
  - id: toy_store_y_10_chatty_error
    errors: true
    steps: |
      Of course! I'll bring the kite out front and tidy the balls:

      1. Go to the stock rack. [it's in the stockroom]
      2. Pick up the kite.
      3. Go to the sales floor.
      4. Place it on the train table.
      5. Go to the ball bin.
      6. Pick up the beach ball.
      7. Place it on shelf C. [so it's easier to find]

      All done, the store will look great!
    goals: ["On(kite, train_table)"]
  - id: toy_store_y_11_chatty
    steps: |
      Thanks for the request! I want to be careful here, because the store has two teddy bears, a brown one and a white one.

      QUESTION: Which teddy bear should I put in the glass display cabinet, the brown one or the white one?
    goals: []
  - id: toy_store_y_12_markdown
    steps: |
      ## Restock the display cabinet

      1. **Go to** the glass display cabinet.
      2. **Open** the glass display cabinet.
      3. **Go to** the checkout counter.
      4. **Pick up** the stamp.
      5. **Go to** the glass display cabinet.
      6. **Place** it on **position 3 of the display cabinet**.
    goals: ["Open(glass_cabinet)", "On(stamp, cabinet_position_3)"]
  - id: toy_store_y_13_markdown
    steps: |
      | Step | Action | Target |
      |------|--------|--------|
      | 1 | Go to | toy chest |
      | 2 | Open | toy chest |
      | 3 | Pick up | building blocks |
      | 4 | Go to | train table |
      | 5 | Place | train table |
      | 6 | Go to | shelf B |
    goals: ["Open(toy_chest)", "On(building_blocks, train_table)", "Near(shelf_b)"]
  - id: toy_store_y_14_markdown
    steps: |
      ```json
      [
        {"step": 1, "action": "go to", "target": "packing table"},
        {"step": 2, "action": "pick up", "target": "tape"},
        {"step": 3, "action": "go to", "target": "checkout counter"},
        {"step": 4, "action": "place", "target": "top of the checkout counter"}
      ]
      ```
    goals: ["On(tape, checkout_top)"]
  - id: toy_store_y_15_markdown_error
    errors: true
    steps: |
      ### Steps

      - **Step 1**: Go to shelf B.
      - **Step 2**: Pick up the jump rope.
        - *it's on slot 5 of shelf B*
      - **Step 3**: Go to the window display.
      - **Step 4**: Place it on the window display.
        - next to the toy robot
      - **Step 5**: Pick up the toy car.
    goals: ["On(jump_rope, window_display)"]
  - id: toy_store_y_16_markdown
    steps: |
      ```
      1. Go to the window display.
      2. Pick up the toy robot.
      3. Go to shelf B.
      4. Place it on slot 3 of shelf B.
      5. Pick up the drum.
      6. Go to the stockroom.
      7. Place it on the packing table.
      ```
    goals: ["On(toy_robot, shelf_b_slot_3)", "On(drum, packing_table)"]
  - id: toy_store_y_17_markdown_error
    errors: true
    steps: |
      **Gift order**

      1. Go to the toy chest.
      2. Open the toy chest.
      3. Pick up the board game.
      4. Go to the checkout counter.
      5. Place it on top of the checkout counter.
      6. **Wrap** the board game in gift paper.
      7. Go to the stockroom.
    goals: ["Open(toy_chest)", "On(board_game, checkout_top)", "Near(stockroom)"]
  - id: toy_store_y_18_drifting
    steps: |
      teddy bears both go in the ball bin:
      1. go to shelf_a
      2. grab teddy_bear_1 and drop it in ball_bin
      3. go back to shelf_a, grab teddy_bear_2 and drop it in ball_bin too
      4. go to glass_cabinet
    goals: ["On(teddy_bear_1, ball_bin)", "On(teddy_bear_2, ball_bin)", "Near(glass_cabinet)"]
  - id: toy_store_y_19_drifting
    steps: |
      1. Open the glass cabinet [glass_cabinet]
      2. move the glass marbles [glass_marbles] from the cabinet to the train table [train_table]
      3. then bring the toy train over to the top of the checkout counter and leave it there
    goals: ["Open(glass_cabinet)", "On(glass_marbles, train_table)", "On(toy_train, checkout_top)"]
  - id: toy_store_y_20_drifting_error
    errors: true
    steps: |
      1. go too the shelf B and take the blu toy car
      2. put it onto slot 3 of shelf a
      3. fetch the dinosaur from the bargain bin
    goals: ["On(toy_car_2, shelf_a_slot_3)"]
  - id: toy_store_y_21_drifting
    steps: |
      1 - Go to the ball bin.
      2 - Pick up the beach ball.
      Sorry, scratch that, starting again:
      1 - Go to the checkout counter.
      2 - Take the whistle.
      3 - Put it in the bargain bin, I mean the ball bin.
      4 - Go to the stockroom and grab the kite, then drop it on the packing table.
    goals: ["On(whistle, ball_bin)", "On(kite, packing_table)"]
  - id: toy_store_y_22_drifting_error
    errors: true
    steps: |
      1. go to shelf b, grab the drum
      2. carry it to the window display and set it down there
      3. then grab the jump rope and put it in the bin
    goals: ["On(drum, window_display)"]
  - id: toy_store_y_23_drifting_error
    errors: true
    steps: |
      1. go to the packing table in the stockroom
      2. tape the storage bin shut
      3. pick up the tape and bring it to the checkout counter, place it on top of the checkout counter
      4. stamp the receipt
      5. go to the train table
    goals: ["On(tape, checkout_top)", "Near(train_table)"]
  - id: toy_store_y_24_reasoning
    steps: |
      <think>
      The customer wants the brown teddy bear in the glass display cabinet.
      Draft:
      1. Pick up the brown teddy bear.
      2. Place it on position 1 of the display cabinet.
      No: position 1 holds the glass marbles, and the cabinet is closed. Open it first and use
      position 3, which is free.
      </think>
      1. Go to the glass display cabinet.
      2. Open the glass display cabinet.
      3. Go to shelf A.
      4. Pick up the brown teddy bear.
      5. Go to the glass display cabinet.
      6. Place it on position 3 of the display cabinet.
    goals: ["Open(glass_cabinet)", "On(teddy_bear_1, cabinet_position_3)"]
  - id: toy_store_y_25_reasoning
    steps: |
      Analysis: The bouncy ball belongs back on shelf A, and the user wants the robot to bring the
      jigsaw puzzle to the checkout and hold it there.

      Plan: return the bouncy ball to slot 6 of shelf A, then pick up the jigsaw puzzle and go to the
      checkout counter.

      Answer:
      1. Go to the ball bin.
      2. Pick up the bouncy ball.
      3. Go to shelf A.
      4. Place it on slot 6 of shelf A.
      5. Pick up the jigsaw puzzle.
      6. Go to the checkout counter.
    goals: ["On(bouncy_ball, shelf_a_slot_6)", "Holding(jigsaw_puzzle)", "Near(checkout_counter)"]
  - id: toy_store_y_26_reasoning_error
    errors: true
    steps: |
      Reasoning: The toy robot and the spinning top should be moved towards the front. The train
      table is in the middle of the store and the gift wrap station is by the door.

      Final answer:
      1. Go to the window display.
      2. Pick up the toy robot.
      3. Go to the train table.
      4. Place it on the train table.
      5. Go to the window display.
      6. Pick up the spinning top.
      7. Place it on the gift wrap station.
    goals: ["On(toy_robot, train_table)"]
  - id: toy_store_y_27_reasoning_error
    errors: true
    steps: |
      <think>
      The beach ball should be stored in the toy chest, which is closed. After that the user wants
      the robot to hold a pink toy.
      </think>
      Final answer:
      1. Go to the toy chest.
      2. Open the toy chest.
      3. Go to the ball bin.
      4. Pick up the beach ball.
      5. Go to the toy chest.
      6. Place it in the toy chest.
      7. Go to the stockroom.
      8. Pick up the pink toy.
    goals: ["Open(toy_chest)", "On(beach_ball, toy_chest)"]
  - id: toy_store_y_28_reasoning
    steps: |
      Reasoning: The customer asked to "put the car in the window". There are two toy cars, a red
      one and a blue one, and nothing in the request says which one is meant.

      Answer:
      QUESTION: Which toy car should go on the window display, the red one or the blue one?
    goals: []
