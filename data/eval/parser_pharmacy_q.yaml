scene: eval/parser_maps/pharmacy.xml
lists:
  - id: pharmacy_q_01_terse
    steps: |
      1. Pick up the orange pill bottle.
      2. Place it on slot 2 of the pickup tray.
      3. Pick up the blue inhaler.
      4. Place it on slot 3 of the pickup tray.
    goals: ["On(pill_bottle_orange, tray_slot_2)", "On(inhaler_blue, tray_slot_3)"]

  - id: pharmacy_q_02_terse_error
    errors: true
    steps: |
      1. Open the drawer.
      2. Pick up the tin of lozenges.
      3. Place it on position 4 of the middle shelf.
    goals: ["On(lozenges, middle_shelf_4)"]

  - id: pharmacy_q_03_terse
    steps: |
      1. Open the vaccine fridge.
      2. Pick up the yellow vaccine vial.
      3. Place it on slot 3 of the pickup tray.
    goals: ["Open(vaccine_fridge)", "On(vaccine_vial_yellow, tray_slot_3)"]

  - id: pharmacy_q_04_terse
    steps: |
      1. Pick up inhaler red.
      2. Place inhaler red on top shelf 3.
      3. Pick up measuring cup.
      4. Place measuring cup on counter position 4.
    goals: ["On(inhaler_red, top_shelf_3)", "On(measuring_cup, counter_position_4)"]

  - id: pharmacy_q_05_terse_error
    errors: true
    steps: |
      1. Pick up the spray.
      2. Place the spray on position 4 of the bottom shelf.
      3. Pick up the box of aspirin.
    goals: ["On(spray, bottom_shelf_4)"]

  - id: pharmacy_q_06_terse
    steps: |
      1. Open the upper drawer.
      2. Pick up the drops.
      3. Place the drops on position 3 of the counter.
      4. Pick up the counting tray.
      5. Place the counting tray on slot 2 of the pickup tray.
      6. Pick up the drops.
      7. Place the drops on position 1 of the counter.
    goals: ["Open(upper_drawer)", "On(counting_tray, tray_slot_2)", "On(drops, counter_position_1)"]

  - id: pharmacy_q_07_chatty
    steps: |
      Certainly! Here's how to get the order ready for pickup:

      1. Pick up the prescription bag. (it's on slot 1 of the pickup tray)
      2. Place it on position 3 of the counter. (to make room on the tray)
      3. Pick up the bottle of cough syrup. [top shelf, far right]
      4. Place it on slot 1 of the pickup tray.
      5. Pick up the tube of ointment.
      6. Place it on slot 2 of the pickup tray.

      The customer's order is now waiting on the pickup tray. 😊
    goals: ["On(prescription_bag, counter_position_3)", "On(cough_syrup, tray_slot_1)", "On(ointment, tray_slot_2)"]

  - id: pharmacy_q_08_chatty_error
    errors: true
    steps: |
      Sure, here's the plan:

      1. Open the vaccine fridge. (vaccines must stay cold, so be quick)
      2. Pick up the green vaccine vial.
      3. Place it on slot 3 of the pickup tray.
      4. Scan the barcode on the green vaccine vial. [for the records]
      5. Pick up the insulin pen.
      6. Place it on slot 4 of the vaccine fridge.

      Let me know if you also need the yellow vial!

      Correction: step 6 should be "Place it on slot 2 of the vaccine fridge".
    goals: ["Open(vaccine_fridge)", "On(vaccine_vial_green, tray_slot_3)", "On(insulin_pen, fridge_slot_2)"]

  - id: pharmacy_q_09_chatty
    steps: |
      Happy to help with that order! There are two inhalers on the middle shelf, a blue one and a red one, and the request doesn't say which one the customer gets.

      QUESTION: Which inhaler should go on the pickup tray, the blue one or the red one?
    goals: []

  - id: pharmacy_q_10_chatty
    steps: |
      Of course! Steps:

      1. Pick up the counting tray. (the blue one on position 1 of the counter)
      2. Place it on slot 3 of the pickup tray.
      3. Pick up the rub. [the red jar on the bottom shelf]
      4. Place it on position 1 of the counter.

      That's everything. Have a nice shift!
    goals: ["On(counting_tray, tray_slot_3)", "On(rub, counter_position_1)"]

  - id: pharmacy_q_11_chatty_error
    errors: true
    steps: |
      Alright! Here is what I'd do:

      1. Open the controlled drugs safe. (in case the patch is kept there)
      2. Open the upper drawer.
      3. Pick up the patch.
      4. Place it on slot 2 of the pickup tray.
      5. Pick up the white pill bottle.
      6. Place it on position 4 of the counter.

      Hope that helps!

      Correction: step 6 should be "Place it on slot 3 of the pickup tray".
    goals: ["Open(upper_drawer)", "On(patch, tray_slot_2)", "On(pill_bottle_white, tray_slot_3)"]

  - id: pharmacy_q_12_chatty
    steps: |
      No problem, let's put the first-aid supplies in the returns:

      1. Open the lower drawer. (it holds the first-aid supplies)
      2. Pick up the tape.
      3. Place it in the returns box. [the open box next to the fridge]
      4. Pick up the gauze.
      5. Place it in the returns box.

      That should be all of them. Thanks!
    goals: ["Open(lower_drawer)", "On(tape, returns_box)", "On(gauze, returns_box)"]

  - id: pharmacy_q_13_markdown
    steps: |
      ## Restock the shelves

      - **Step 1:** Pick up the **tin of lozenges**.
      - **Step 2:** Place it on **position 3 of the top shelf**.
      - **Step 3:** Pick up the **thermometer**.
        - *(it's on the top of the side table)*
      - **Step 4:** Place it on **position 4 of the middle shelf**.
    goals: ["On(lozenges, top_shelf_3)", "On(thermometer, middle_shelf_4)"]

  - id: pharmacy_q_14_markdown_error
    errors: true
    steps: |
      | # | Step |
      |---|------|
      | 1 | Pick up the box of plasters |
      | 2 | Place it on position 4 of the bottom shelf |
      | 3 | Pick up the spray |
      | 4 | Place it on the top of the side table |
      | 5 | Pick up the pill bottle |
    goals: ["On(plasters, bottom_shelf_4)", "On(spray, side_table_top)"]

  - id: pharmacy_q_15_markdown
    steps: |
      ```json
      [
        "Open the lower drawer",
        "Pick up the gauze",
        "Place the gauze on position 3 of the counter",
        "Pick up the blood pressure monitor",
        "Place the blood pressure monitor on position 4 of the counter"
      ]
      ```
    goals: ["Open(lower_drawer)", "On(gauze, counter_position_3)", "On(bp_monitor, counter_position_4)"]

  - id: pharmacy_q_16_markdown_error
    errors: true
    steps: |
      ### Steps

      ```
      1. Pick up the measuring cup.
      2. Place it on the top of the side table.
      3. Print a label for the prescription bag.
      4. Pick up the prescription bag.
      5. Place it on position 3 of the counter.
      ```
    goals: ["On(measuring_cup, side_table_top)", "On(prescription_bag, counter_position_3)"]

  - id: pharmacy_q_17_markdown
    steps: |
      # Vaccine handover

      **1.** Open the **vaccine fridge**.
      **2.** Pick up the **insulin pen**.
      **3.** Place it on **slot 4 of the vaccine fridge**.
      **4.** Pick up the **yellow vaccine vial**.
    goals: ["Open(vaccine_fridge)", "On(insulin_pen, fridge_slot_4)", "Holding(vaccine_vial_yellow)"]

  - id: pharmacy_q_18_drifting_error
    errors: true
    steps: |
      1. grab pill_bottle_white, drop it on tray_slot_2
      2. open the freezer
      3. take [rub] -> counter_position_3
    goals: ["On(pill_bottle_white, tray_slot_2)", "On(rub, counter_position_3)"]

  - id: pharmacy_q_19_drifting
    steps: |
      1. open upper drawer
      2. take the drops out
      3. drop them on postion 4 of the counter
      4. grab the pach too and set it down on slot 3 of the pickup tray
    goals: ["Open(upper_drawer)", "On(drops, counter_position_4)", "On(patch, tray_slot_3)"]

  - id: pharmacy_q_20_drifting_error
    errors: true
    steps: |
      1. Pick up the inhaler
      2. Place it on...
      hmm let me redo this properly:
      1. pick up the red inhaler
      2. put it on position 4 of the middle shelf
      3. fetch the blue inhaler, place on position 3 of the top shelf
      4. grab the vaccine vial
    goals: ["On(inhaler_red, middle_shelf_4)", "On(inhaler_blue, top_shelf_3)"]

  - id: pharmacy_q_21_drifting
    steps: |
      1. move the tin of lozenges from the side table to the empty spot on the top shelf
      2. take the white pill bottle [pill_bottle_white] and put it on slot 1 of the pickup tray - no wait, slot 1 has the bag, use slot 2
      3. carry the tube of ointment to the spot where the white pill bottle was
    goals: ["On(lozenges, top_shelf_3)", "On(pill_bottle_white, tray_slot_2)", "On(ointment, top_shelf_1)"]

  - id: pharmacy_q_22_drifting_error
    errors: true
    steps: |
      1 - grab the thermometer, put it on counter position 3
      2 - shake the spray well
      3 - bring the blood presure monitor over and set it on counter position 4
      both are on the counter now
    goals: ["On(thermometer, counter_position_3)", "On(bp_monitor, counter_position_4)"]

  - id: pharmacy_q_23_drifting
    steps: |
      - open the vaccine fridge
      - take out the green vaccine vial and put it on slot 2 of the pickup tray (next to the bag)
      - grab the insulin pen
    goals: ["Open(vaccine_fridge)", "On(vaccine_vial_green, tray_slot_2)", "Holding(insulin_pen)"]

  - id: pharmacy_q_24_reasoning
    steps: |
      <think>
      The customer needs the orange pill bottle and the spray. Both go on the pickup tray. Slot 1 of the pickup tray has the prescription bag; slots 2 and 3 are free.
      </think>
      1. Pick up the orange pill bottle.
      2. Place it on slot 2 of the pickup tray.
      3. Pick up the spray.
      4. Place it on slot 3 of the pickup tray.
    goals: ["On(pill_bottle_orange, tray_slot_2)", "On(spray, tray_slot_3)"]

  - id: pharmacy_q_25_reasoning_error
    errors: true
    steps: |
      Plan: The customer sprained a wrist and needs plasters and an arm sling on the counter.
      Reasoning: The box of plasters is on position 1 of the bottom shelf. The arm sling should be in the lower drawer with the other first-aid supplies.

      Answer:
      1. Pick up the box of plasters.
      2. Place it on position 3 of the counter.
      3. Open the lower drawer.
      4. Pick up the arm sling.
    goals: ["On(plasters, counter_position_3)", "Open(lower_drawer)"]

  - id: pharmacy_q_26_reasoning
    steps: |
      <think>
      "Put the vaccine on the tray." There are two vaccine vials in the vaccine fridge, a yellow one and a green one. "The tray" is most likely the pickup tray, but I cannot tell which vial is meant.
      </think>
      Final answer:
      QUESTION: Which vaccine vial should I put on the pickup tray, the yellow one or the green one?
    goals: []

  - id: pharmacy_q_27_reasoning_error
    errors: true
    steps: |
      <think>
      First draft:
      1. Pick up the white pill bottle.
      2. Place it on the counting tray.
      No: the counting tray is an object, not a place. Put the bottle on the counter next to it instead. Position 2 of the counter holds the measuring cup, position 3 is free.
      </think>
      Final answer:
      1. Pick up the white pill bottle.
      2. Place it on position 3 of the counter.
      3. Count 20 tablets from the white pill bottle into the counting tray.
      4. Pick up the measuring cup.
      5. Place it on position 4 of the counter.
    goals: ["On(pill_bottle_white, counter_position_3)", "On(measuring_cup, counter_position_4)"]

  - id: pharmacy_q_28_reasoning
    steps: |
      Analysis: The upper drawer holds the drops and the patch; the customer only wants the drops. The red inhaler was returned and belongs in the returns box.
      Plan: open the upper drawer, take the drops to the pickup tray, then put the red inhaler in the returns box.

      Answer:
      1. Open the upper drawer.
      2. Pick up the drops.
      3. Place them on slot 2 of the pickup tray.
      4. Pick up the red inhaler.
      5. Place it in the returns box.
    goals: ["Open(upper_drawer)", "On(drops, tray_slot_2)", "On(inhaler_red, returns_box)"]
