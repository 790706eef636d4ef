scene: eval/parser_maps/cafe_counter.xml
lists:
  # ---------------------------------------------------------------- terse
  - id: cafe_counter_v_01_terse
    steps: |
      1. Go to the espresso machine.
      2. Pick up the espresso cup.
      3. Go to the pickup counter.
      4. Place it on position 3 of the pickup counter.
    goals: ["On(object_3, pickup_3)"]
  - id: cafe_counter_v_02_terse
    steps: |
      1. Go to the milk fridge.
      2. Open the milk fridge.
      3. Pick up the milk.
      4. Go to the counter.
      5. Place it on the counter.
      6. Go to the milk fridge.
      7. Pick up the oat milk.
      8. Go to the counter.
      9. Place it on the counter.
    goals: ["Open(milk_fridge)", "On(object_12, counter)", "On(object_13, counter)"]
  - id: cafe_counter_v_03_terse
    steps: |
      1. Go to table 1.
      2. Pick up object 14.
      3. Go to the dish cart.
      4. Place it on the dish cart.
      5. Go to table 3.
      6. Pick up object 15.
      7. Go to the dish cart.
      8. Place it on the dish cart.
      9. Go to the counter area.
    goals: ["On(object_14, dish_cart)", "On(object_15, dish_cart)", "Near(counter_area)"]
  - id: cafe_counter_v_04_terse_error
    errors: true
    steps: |
      1. Go to the display case.
      2. Open the display case.
      3. Pick up the croissant.
      4. Place it on slot 4 of the display case.
      5. Pick up the muffin.
    goals: ["Open(display_case)", "On(object_9, case_slot_4)"]
  - id: cafe_counter_v_05_terse_error
    errors: true
    steps: |
      1. Go to the counter.
      2. Pick up the milk jug.
      3. Go to the espresso machine.
      4. Place it on position 2 of the drip tray.
      5. Go to the counter.
      6. Pick up the press.
      7. Go to the dishwasher.
      8. Place it in the dishwasher.
    goals: ["On(object_4, drip_2)"]
  - id: cafe_counter_v_06_terse
    steps: |
      1. Go to the counter.
      2. Pick up the open sign.
      3. Go to the pickup counter.
      4. Place it on position 4 of the pickup counter.
      5. Go to table 2.
      6. Pick up the place mat.
      7. Go to table 1.
      8. Place it on position 2 of table 1.
    goals: ["On(object_6, pickup_4)", "On(object_16, t1_pos_2)"]
  # ---------------------------------------------------------------- chatty
  - id: cafe_counter_v_07_chatty
    steps: |
      Sure! Let's get a pastry over to the customer at table 1:

      1. Go to the display case. (The pastries are kept there.)
      2. Open the display case. (It's closed right now.)
      3. Pick up the brown muffin. (That's the chocolate one.)
      4. Go to table 1.
      5. Place it on position 2 of table 1. (Right next to their mug.)

      Enjoy!
    goals: ["Open(display_case)", "On(object_11, t1_pos_2)"]
  - id: cafe_counter_v_08_chatty
    steps: |
      Here's what the robot should do to stock the condiment station with straws:

      1. Go to the storage room.
      2. Go to the cupboard.
      3. Open the cupboard.
      4. Pick up the box of straws.
      5. Go to the seating area.
      6. Go to the condiment station.
      7. Place it on the condiment station.
      8. Go to the counter area.

      Correction: step 8 should be "Go to the storage room." so the robot is ready to fetch more supplies.
    goals: ["Open(cupboard)", "On(object_24, condiment_station)", "Near(storage_room)"]
  - id: cafe_counter_v_09_chatty
    steps: |
      Happy to help! There are two cups on the cup warmer, a white one and a red one, and I'm not
      sure which one you'd like for the latte.

      QUESTION: Should I bring the white cup or the red cup?
    goals: []
  - id: cafe_counter_v_10_chatty_error
    errors: true
    steps: |
      Okay, here's the plan:

      1. Go to the espresso machine.
      2. Pick up the red cup. (From the cup warmer.)
      3. Go to the pickup counter.
      4. Place it on position 3 of the pickup counter. (Ready for the customer.)
      5. Ring the counter bell. (So the customer knows the order is ready.)

      That's it!
    goals: ["On(object_2, pickup_3)"]
  - id: cafe_counter_v_11_chatty_error
    errors: true
    steps: |
      Sure thing! Here's how to tidy table 2:

      1. Go to table 2.
      2. Pick up the menu. (It's on position 2.)
      3. Go to the counter.
      4. Place it on the counter. (Menus live at the counter.)
      5. Go to table 2.
      6. Pick up the salt shaker. (A customer left it there.)

      Let me know if there's anything else!
    goals: ["On(object_17, counter)"]
  - id: cafe_counter_v_12_chatty
    steps: |
      Of course! The tray and the plate should go back to the storage room:

      1. Go to table 3.
      2. Pick up the tray. (It's next to the green mug.)
      3. Go to the storage room.
      4. Go to the sink.
      5. Place it on the sink. (It needs washing.)
      6. Go to the seating area.
      7. Go to the dish cart.
      8. Pick up the plate.
      9. Go to the storage room.
      10. Go to the sink.
      11. Place it on the sink.

      Oops, one fix: step 5 should be "Place it on layer 1 of the storage shelf.", the tray is already clean.
    goals: ["On(object_18, storage_layer_1)", "On(object_21, sink)"]
  # ---------------------------------------------------------------- markdown
  - id: cafe_counter_v_13_markdown
    steps: |
      ## Morning setup

      ### Open sign
      1. **Go to** the counter.
      2. **Pick up** the open sign.
      3. **Go to** table 3.
      4. **Place** it on table 3.

      ### Coffee beans
      5. **Go to** the storage room.
      6. **Go to** the storage shelf.
      7. **Pick up** the bag of coffee beans.
      8. **Go to** the counter area.
      9. **Go to** the counter.
      10. **Place** it on the counter.
    goals: ["On(object_6, table_3)", "On(object_23, counter)"]
  - id: cafe_counter_v_14_markdown
    steps: |
      | Step | Action  | Target                              |
      |:----:|---------|-------------------------------------|
      | 1    | Go to   | the pickup counter                  |
      | 2    | Pick up | the tip jar                         |
      | 3    | Go to   | the counter                         |
      | 4    | Place   | on the counter                      |
      | 5    | Pick up | the press                           |
      | 6    | Go to   | the pickup counter                  |
      | 7    | Place   | on position 1 of the pickup counter |
    goals: ["On(object_8, counter)", "On(object_5, pickup_1)"]
  - id: cafe_counter_v_15_markdown_error
    errors: true
    steps: |
      Here are the steps as JSON:

      ```json
      [
        {"step": 1, "action": "go to", "target": "the storage shelf"},
        {"step": 2, "action": "pick up", "target": "the scoop"},
        {"step": 3, "action": "go to", "target": "the espresso machine"},
        {"step": 4, "action": "place", "target": "the grinder"},
        {"step": 5, "action": "go to", "target": "the counter"}
      ]
      ```
    goals: ["Near(counter)"]
  - id: cafe_counter_v_16_markdown_error
    errors: true
    steps: |
      # Plan

      - **Napkins**
        1. Go to the condiment station.
        2. Pick up the stack of napkins.
        3. Go to the counter.
        4. Place it on the counter.
      - **Sugar**
        5. Go to the condiment station.
        6. Pick up the sugar jar.
        7. Place it on the table.
           - *note:* the guests asked for it
    goals: ["On(object_20, counter)"]
  - id: cafe_counter_v_17_markdown
    steps: |
      **Plan**

      ```
      1. Go to the espresso machine.
      2. Pick up the white cup.
      3. Place it on position 2 of the drip tray.
      4. Go to the pickup counter.
      5. Pick up the counter bell.
      ```
    goals: ["On(object_1, drip_2)", "Holding(object_7)"]
  # ---------------------------------------------------------------- drifting
  - id: cafe_counter_v_18_drifting
    steps: |
      1. open(display_case)
      2. pick_up(object_10)
      3. place(object_10, case_slot_4)
      4. pick_up(object_9)
      5. go_to(pickup_counter)
      6. place(object_9, pickup_4)
    goals: ["Open(display_case)", "On(object_10, case_slot_4)", "On(object_9, pickup_4)"]
  - id: cafe_counter_v_19_drifting
    steps: |
      1. move the green mugg from table 3 to the dish kart
      2. move the plate from the dish cart to the sink in the storage room
      3. go to the storage rom, both are put away
    goals: ["On(object_15, dish_cart)", "On(object_21, sink)", "Near(storage_room)"]
  - id: cafe_counter_v_20_drifting_error
    errors: true
    steps: |
      1. go to the espresso machine, pick up the espresso cup, put it on the drip tray position 2 - actually no, put it on position 3 of the pickup counter
      2. then fetch the cup from the cup warmer
    goals: ["On(object_3, pickup_3)"]
  - id: cafe_counter_v_21_drifting_error
    errors: true
    steps: |
      1) go to the pickup counter and grab the tip jar
      2) set it down on the last position of the pickup counter
      3) wipe down position 1 of the pickup counter
      4) fetch the menu from table 2 and drop it on the counter
    goals: ["On(object_8, pickup_4)", "On(object_17, counter)"]
  - id: cafe_counter_v_22_drifting
    steps: |
      1. Go to table 2
      2. Pick up the place mat
      3. Go to

      Let me start over, I forgot the menu:

      1. Go to table 2.
      2. Pick up the menu.
      3. Go to the counter.
      4. Place it on the counter.
      5. Go to table 2.
      6. Pick up the place mat.
      7. Go to table 3.
      8. Place it on table 3.
      9. go to the counter area, done with them both
    goals: ["On(object_17, counter)", "On(object_16, table_3)", "Near(counter_area)"]
  - id: cafe_counter_v_23_drifting_error
    errors: true
    steps: |
      Step1: Go to milk fridge and open it.
      Step2: take out the oat milk, carry it to the counter and put it there.
      Step3: grab the almond milk too.
      Step4: go to the kitchen.
    goals: ["Open(milk_fridge)", "On(object_13, counter)"]
  # ---------------------------------------------------------------- reasoning
  - id: cafe_counter_v_24_reasoning
    steps: |
      <think>
      The customer at table 1 wants a blueberry muffin. The blue muffin is the blueberry one, in
      slot 2 of the display case. The display case is closed, so it has to be opened first.
      Position 1 of table 1 holds the blue mug, so I'll use position 2.
      </think>

      1. Go to the display case.
      2. Open the display case.
      3. Pick up the blue muffin.
      4. Go to table 1.
      5. Place it on position 2 of table 1.
    goals: ["Open(display_case)", "On(object_10, t1_pos_2)"]
  - id: cafe_counter_v_25_reasoning
    steps: |
      <think>
      The user says "bring me the mug". There is a blue mug on position 1 of table 1 and a green
      mug on table 3. Nothing in the request tells them apart, so I should ask instead of guessing.
      </think>

      QUESTION: Which mug should I bring, the blue one on table 1 or the green one on table 3?
    goals: []
  - id: cafe_counter_v_26_reasoning
    steps: |
      Plan: The red cup should go under the machine, and the espresso cup moves up to the cup
      warmer to stay warm. Position 1 of the drip tray holds the espresso cup now, so it moves
      first.

      Final answer:
      1. Go to the espresso machine.
      2. Pick up the espresso cup.
      3. Place it on the cup warmer.
      4. Pick up the red cup.
      5. Place it on position 1 of the drip tray.
    goals: ["On(object_3, cup_warmer)", "On(object_2, drip_1)"]
  - id: cafe_counter_v_27_reasoning_error
    errors: true
    steps: |
      Analysis: To serve a coffee the robot needs a cup under the machine and the machine has to
      brew. The white cup is free on the cup warmer and position 2 of the drip tray is empty.

      Reasoning: after brewing, the robot should wait at the pickup counter for the next order.

      Answer:
      1. Go to the espresso machine.
      2. Pick up the white cup.
      3. Place it on position 2 of the drip tray.
      4. Press the brew button on the espresso machine.
      5. Go to the pickup counter.
    goals: ["On(object_1, drip_2)", "Near(pickup_counter)"]
  - id: cafe_counter_v_28_reasoning_error
    errors: true
    steps: |
      <think>
      The guests at table 4 asked for sugar, and the guest at table 1 wants napkins. Both are on
      the condiment station.
      </think>

      Final answer:
      1. Go to the condiment station.
      2. Pick up the sugar jar.
      3. Go to table 4.
      4. Place it on table 4.
      5. Go to the condiment station.
      6. Pick up the stack of napkins.
      7. Go to table 1.
      8. Place it on position 2 of table 1.
    goals: ["On(object_20, t1_pos_2)"]
