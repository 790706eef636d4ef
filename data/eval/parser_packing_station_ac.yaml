scene: eval/parser_maps/packing_station.xml
lists:
  - id: packing_station_ac_01_terse
    steps: |
      1. Pick up the blue phone case.
      2. Place the blue phone case on position 3 of the packing table.
    goals: ["On(case_2, table_position_3)"]

  - id: packing_station_ac_02_terse_error
    errors: true
    steps: |
      1. Open the drawer.
      2. Pick up the box cutter.
      3. Place the box cutter on position 3 of the packing table.
      4. Pick up the marker.
    goals: ["Open(drawer)", "On(cutter, table_position_3)"]

  - id: packing_station_ac_03_terse
    steps: |
      1. Pick up case 1.
      2. Place case 1 on conveyor slot 1.
      3. Pick up socks.
      4. Place socks on conveyor slot 2.
    goals: ["On(case_1, conveyor_slot_1)", "On(socks, conveyor_slot_2)"]

  - id: packing_station_ac_04_terse
    steps: |
      1. Open the supply locker.
      2. Pick up the white tape.
      3. Place the white tape on bin 4.
      4. Pick up the pair of gloves.
    goals: ["Open(supply_locker)", "On(tape_2, bin_4)", "Holding(gloves)"]

  - id: packing_station_ac_05_terse_error
    errors: true
    steps: |
      1. Pick up the brown box.
      2. Place the brown box on the scale.
      3. Tape the brown box.
      4. Pick up the packing slip.
      5. Place the packing slip on position 1 of the packing table.
    goals: ["On(box_1, scale)", "On(packing_slip, table_position_1)"]

  - id: packing_station_ac_06_terse
    steps: |
      1. Open tote 3.
      2. Pick up the charger.
      3. Place the charger on bin 8.
      4. Pick up the water bottle.
      5. Place the water bottle in tote 1.
      6. Pick up the charger.
      7. Place the charger in tote 1.
    goals: ["Open(tote_3)", "On(bottle, tote_1)", "On(charger, tote_1)"]

  - id: packing_station_ac_07_chatty
    steps: |
      Sure! Here's how to get this order ready for packing:

      1. Pick up the red book. (It's in tote 2.)
      2. Place the red book on position 3 of the packing table. (That position is free.)
      3. Pick up the padded envelope. (from position 4 of the packing table)
      4. Place the padded envelope on slot 3 of the conveyor.

      Let me know when you want the envelope sealed!
    goals: ["On(book, table_position_3)", "On(envelope, conveyor_slot_3)"]

  - id: packing_station_ac_08_chatty
    steps: |
      Alright, let's restock the supplies:

      1. Open the supply locker. [it is closed]
      2. Pick up the pair of gloves. [on position 2 of the supply locker]
      3. Place the pair of gloves on bin 8.
      4. Pick up the weight. [from the scale]
      5. Place the weight on position 2 of the supply locker.

      Correction: step 3 should be "Place the pair of gloves on bin 4", since the lower shelf is for products.

      Done! The locker can stay open for now.
    goals: ["Open(supply_locker)", "On(gloves, bin_4)", "On(weight, locker_position_2)"]

  - id: packing_station_ac_09_chatty_error
    errors: true
    steps: |
      Happy to help! Here are the steps:

      1. Pick up the barcode scanner. (position 6 of the packing table)
      2. Place the barcode scanner on bin 8. (out of the way)
      3. Pick up the stapler. (for the packing slip)

      That's all, the station is ready for the next order.
    goals: ["On(scanner, bin_8)"]

  - id: packing_station_ac_10_chatty_error
    errors: true
    steps: |
      Of course! Here is the plan:

      1. Pick up the level. (from bin 7)
      2. Place the level on bin 9. (the next free bin)
      3. Pick up the ink pad. (bin 3)
      4. Place the ink pad in the reject bin. (it has dried out)

      Hope that works for you!
    goals: ["On(ink_pad, reject_bin)"]

  - id: packing_station_ac_11_chatty
    steps: |
      Thanks! Before I plan this I need one detail: there are two phone cases in the totes, a black one in tote 1 and a blue one in tote 2, and the order only says "the phone case".

      QUESTION: Which phone case should go to the conveyor, the black one or the blue one?
    goals: []

  - id: packing_station_ac_12_chatty
    steps: |
      Here's the packing sequence for the order:

      1. Pick up the black phone case. (tote 1)
      2. Place the black phone case on position 3 of the packing table.
      3. Pick up the shipping label. (fresh from the label printer)
      4. Place the shipping label on slot 2 of the conveyor.

      Correction: step 4 should be "Place the shipping label on slot 1 of the conveyor".

      That's everything. Happy packing!
    goals: ["On(case_1, table_position_3)", "On(label, conveyor_slot_1)"]

  - id: packing_station_ac_13_markdown
    steps: |
      ## Packing plan

      ### 1. Prepare
      1. **Open** the **drawer**.
      2. **Pick up** the **red marker**.
         - needed to write on the box
      3. **Place** the red marker on **position 3 of the packing table**.

      ### 2. Clean up
      4. **Pick up** the **weight**.
      5. **Place** the weight in the **drawer**.
    goals: ["Open(drawer)", "On(marker_2, table_position_3)", "On(weight, drawer)"]

  - id: packing_station_ac_14_markdown_error
    errors: true
    steps: |
      | Step | Action |
      |------|--------|
      | 1 | Pick up the white box. |
      | 2 | Place the white box on the scale. |
      | 3 | Weigh the white box. |
      | 4 | Pick up the pair of socks. |
      | 5 | Place the pair of socks on position 2 of the packing table. |
    goals: ["On(box_2, scale)", "On(socks, table_position_2)"]

  - id: packing_station_ac_15_markdown
    steps: |
      **Plan**

      ```json
      ["Open tote 3.", "Pick up the water bottle.", "Place the water bottle on slot 1 of the conveyor.", "Pick up the charger.", "Place the charger on slot 2 of the conveyor."]
      ```
    goals: ["Open(tote_3)", "On(bottle, conveyor_slot_1)", "On(charger, conveyor_slot_2)"]

  - id: packing_station_ac_16_markdown_error
    errors: true
    steps: |
      ### Steps

      ```
      1. Pick up the kraft paper.
      2. Place the kraft paper in the tote.
      3. Pick up the seal.
      4. Place the seal on bin 4.
      ```
    goals: ["On(seal, bin_4)"]

  - id: packing_station_ac_17_markdown
    steps: |
      # Swap the tape rolls

      - **Step 1:** Pick up the brown tape.
      - **Step 2:** Place the brown tape on bin 8.
      - **Step 3:** Open the supply locker.
      - **Step 4:** Pick up the white tape.
      - **Step 5:** Place the white tape on the tape dispenser.
    goals: ["On(tape_1, bin_8)", "Open(supply_locker)", "On(tape_2, tape_dispenser)"]

  - id: packing_station_ac_18_drifting
    steps: |
      1. pick(case_2)
      2. place(case_2, tote_1)
      3. pick(book)
      4. place(book, conveyor_slot_3)
    goals: ["On(case_2, tote_1)", "On(book, conveyor_slot_3)"]

  - id: packing_station_ac_19_drifting_error
    errors: true
    steps: |
      1. grab the packing slip and drop it on position 3 of the packing table
      2. stamp the packing slip
      3. take the stamp [stamp] out of bin 1 and put it in bin 4
    goals: ["On(packing_slip, table_position_3)", "On(stamp, bin_4)"]

  - id: packing_station_ac_20_drifting
    steps: |
      1. Pick up the bubble wrap [bubble_wrap] from bin 5
      2. Put it in the empty bin on the upper shelf
      3. grab the kraft papr (kraft_paper) and set it down where the bubble wrap was
      4. then pick the levle and place it on bin 6, no wait, on bin 8
    goals: ["On(bubble_wrap, bin_4)", "On(kraft_paper, bin_5)", "On(level, bin_8)"]

  - id: packing_station_ac_21_drifting_error
    errors: true
    steps: |
      ok. 1) open the drawer 2) take the black marker and the box cutter out and put them both in tote 2
      3) fetch the scissors and drop them in the reject bin
    goals: ["Open(drawer)", "On(marker_1, tote_2)", "On(cutter, tote_2)"]

  - id: packing_station_ac_22_drifting_error
    errors: true
    steps: |
      1. pick up the weight
      2. place it on
      Sorry, let me restart the list.
      1. Move the weight from the scale to the reject bin.
      2. Move the box to the scale.
      3. bring the seal over to conveyor slot 3.
    goals: ["On(weight, reject_bin)", "On(seal, conveyor_slot_3)"]

  - id: packing_station_ac_23_drifting
    steps: |
      Step 1 - grab the yellow seal from bin 2. Step 2 - set it down on the scale.
      Step 3 - grab the weight and stick it in bin 2 (where the seal used to be).
      Step 4 - take the envelope and hold onto it.
    goals: ["On(seal, scale)", "On(weight, bin_2)", "Holding(envelope)"]

  - id: packing_station_ac_24_reasoning
    steps: |
      <think>
      Order 4411 is the blue phone case and the red book, both in tote 2. Finished items go to the outbound conveyor, which has three free slots. Taping the parcel is not an action I can use, so I leave it out.
      </think>
      Final answer:
      1. Pick up the blue phone case.
      2. Place the blue phone case on slot 1 of the conveyor.
      3. Pick up the red book.
      4. Place the red book on slot 2 of the conveyor.
    goals: ["On(case_2, conveyor_slot_1)", "On(book, conveyor_slot_2)"]

  - id: packing_station_ac_25_reasoning_error
    errors: true
    steps: |
      Analysis: The charger is in tote 3, which has its lid closed, so the tote has to be opened first. The charger goes to the outbound conveyor. The padded envelope must be sealed before it leaves the station.

      Answer:
      1. Open tote 3.
      2. Pick up the charger.
      3. Place the charger on slot 3 of the conveyor.
      4. Seal the padded envelope.
      5. Pick up the padded envelope.
      6. Place the padded envelope on slot 2 of the conveyor.
    goals: ["Open(tote_3)", "On(charger, conveyor_slot_3)", "On(envelope, conveyor_slot_2)"]

  - id: packing_station_ac_26_reasoning
    steps: |
      Plan: The user wants the box cutter ready in the gripper, and the brown box moved to the free position so it can be opened. The box cutter is in the drawer, which is closed, so the drawer must be opened before the cutter can be picked up. The cutter is not placed anywhere; the robot keeps holding it.

      Final answer:
      1. Pick up the brown box.
      2. Place the brown box on position 3 of the packing table.
      3. Open the drawer.
      4. Pick up the box cutter.
    goals: ["On(box_1, table_position_3)", "Open(drawer)", "Holding(cutter)"]

  - id: packing_station_ac_27_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants the stamp and the ink pad next to each other on the packing table. Position 3 is free, so the stamp goes there, and the ink pad goes on position 7 next to it.
      </think>
      Final answer:
      1. Pick up the stamp.
      2. Place the stamp on position 3 of the packing table.
      3. Pick up the ink pad.
      4. Place the ink pad on position 7 of the packing table.
    goals: ["On(stamp, table_position_3)"]

  - id: packing_station_ac_28_reasoning
    steps: |
      Reasoning: The request says "put the marker in the tote". There are two markers in the drawer, a black one and a red one, and there are three totes. The tote could be chosen by me, but the marker changes what the customer gets, so I have to ask.

      QUESTION: Which marker should go into the tote, the black one or the red one?
    goals: []
