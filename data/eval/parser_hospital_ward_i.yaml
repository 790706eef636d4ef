scene: eval/parser_maps/hospital_ward.xml
lists:
  - id: hospital_i_01_terse
    steps: |
      1. Go to the supply shelf.
      2. Pick up the box of bandages.
      3. Go to bed 1.
      4. Place the box of bandages on bed 1.
    goals: ["On(bandage_box, bed_1)"]

  - id: hospital_i_02_chatty
    steps: |
      Sure! I'll get the thermometer out of the medicine cabinet and bring it to the nurse desk.

      1. Go to the medicine cabinet.
      2. Open the medicine cabinet. (It's closed at the moment.)
      3. Pick up the thermometer.
      4. Go to the nurse desk.
      5. Place the thermometer on the top of the nurse desk. (It will be right next to the clipboard.)

      Let me know if you need anything else!
    goals: ["Open(medicine_cabinet)", "On(thermometer, desk_top)"]

  - id: hospital_i_03_markdown
    steps: |
      | # | Action | Object | Where |
      |---|--------|--------|-------|
      | 1 | Go to | - | supply shelf |
      | 2 | Pick up | purple box of gloves | bottom layer |
      | 3 | Place | purple box of gloves | position 3 of the top layer |
      | 4 | Go to | - | supply cart |
      | 5 | Pick up | bottle of water | top of the supply cart |
      | 6 | Go to | - | bedside table 2 |
      | 7 | Place | bottle of water | bedside table 2 |
    goals: ["On(gloves_purple, top_position_3)", "On(water_bottle, bedside_table_2)"]

  - id: hospital_i_04_drifting
    steps: |
      1. go to the supply cart, grab the tape and the bottle of water
      2. carry them to the ward -> put them on bedside table 1
      3. then back to the nurse station
    goals: ["On(tape, bedside_table_1)", "On(water_bottle, bedside_table_1)", "Near(nurse_station)"]

  - id: hospital_i_05_reasoning
    steps: |
      <think>
      The patient in bed 2 needs the orange vial. There are two vials in the medicine fridge, a blue one and an orange one, so I have to say "orange vial". The fridge is closed, so open it first. Bed 2 has bedside table 2 next to it; the vial should go there rather than on the bed itself.
      </think>
      1. Go to the medicine fridge.
      2. Open the medicine fridge.
      3. Pick up the orange vial.
      4. Go to bed 2.
      5. Place the orange vial on bedside table 2.
    goals: ["Open(fridge)", "On(vial_orange, bedside_table_2)"]

  - id: hospital_i_06_terse_error
    steps: |
      1. Go to the supply shelf.
      2. Pick up the syringe.
      3. Go to bed 1.
      4. Place the syringe on bedside table 1.
      5. Go to the supply shelf.
      6. Pick up the box of bandages.
      7. Go to bed 1.
      8. Place the box of bandages on bedside table 1.
    goals: ["On(bandage_box, bedside_table_1)"]
    errors: true

  - id: hospital_i_07_chatty_error
    steps: |
      Of course! I'll make a bit of room on bed 1 and then bring the book over.

      1. Go to bed 1.
      2. Fold the blanket on bed 1. (So the book doesn't get lost in it.)
      3. Go to the window sill.
      4. Pick up the book.
      5. Go to bed 1.
      6. Place the book on bed 1.

      The patient can reach it easily now. Anything else I can do?
    goals: ["On(book, bed_1)"]
    errors: true

  - id: hospital_i_08_markdown
    steps: |
      ```json
      [
        "Go to the nurse desk",
        "Open the desk drawer",
        "Pick up the blue pen",
        "Place the blue pen on the top of the nurse desk"
      ]
      ```
    goals: ["Open(desk_drawer)", "On(pen_blue, desk_top)"]

  - id: hospital_i_09_drifting_error
    steps: |
      1. head to the ward and grab the cup
      2. bring it to the supply room, stash it on the lower tray of the cart
      3. fetch the can from the window sill -> drop it on bedside table 2
    goals: ["On(can, bedside_table_2)"]
    errors: true

  - id: hospital_i_10_reasoning
    steps: |
      Plan: Both cups have to go back to the supply room to be cleaned. The green cup is on bedside table 2 and the red cup on bedside table 1. Used items go on the lower tray of the supply cart, and there is still room there beside the tray. I'll take the green one first, then the red one.

      1. Go to bedside table 2.
      2. Pick up the green cup.
      3. Go to the supply cart.
      4. Place the green cup on the lower tray of the supply cart.
      5. Go to bedside table 1.
      6. Pick up the red cup.
      7. Go to the supply cart.
      8. Place the red cup on the lower tray of the supply cart.
    goals: ["On(cup_green, cart_tray)", "On(cup_red, cart_tray)"]

  - id: hospital_i_11_terse
    steps: |
      1. Go to the nurse desk.
      2. Pick up the black pen.
      3. Go to the ward.
    goals: ["Holding(pen_black)", "Near(ward)"]

  - id: hospital_i_12_chatty
    steps: |
      Certainly! The patient's bag is kept in the patient locker, so I'll open that first.

      1. Go to the patient locker.
      2. Open the patient locker.
      3. Pick up the bag.
      4. Go to bed 2.
      5. Place the bag on bed 2. [Bed 2 is the patient's bed.]

      Hope this helps!
    goals: ["Open(patient_locker)", "On(bag, bed_2)"]

  - id: hospital_i_13_markdown_error
    steps: |
      ### 1. Fetch the clipboard
      - Go to the nurse desk
      - Pick up the clipboard

      ### 2. Deliver it
      - Go to bed 2
      - Place the clipboard on bed 2

      ### 3. Check the patient
      - Scan the wristband of the patient in bed 2

      ### 4. Return
      - Go to the nurse station
    goals: ["On(clipboard, bed_2)", "Near(nurse_station)"]
    errors: true

  - id: hospital_i_14_drifting
    steps: |
      1. go to the supply shelf, grab the blue box of gloves (gloves_blue)
      2. set it down on the bottom layer. Actually, make that the lower tray of the supply cart, so the nurses can wheel it around
      3. grab tape [tape] from the top of the cart and put it away on position 3 of the top layer
    goals: ["On(gloves_blue, cart_tray)", "On(tape, top_position_3)"]

  - id: hospital_i_15_reasoning_error
    steps: |
      Analysis: Bed 1 needs gloves and water. A box of gloves is kept on the supply shelf; the bottle of water is on the top of the supply cart. Only one object can be held at a time, so this takes two separate trips.

      Answer:
      1. Go to the supply shelf.
      2. Pick up the box of gloves.
      3. Go to bed 1.
      4. Place the box of gloves on bedside table 1.
      5. Go to the supply cart.
      6. Pick up the bottle of water.
      7. Go to bed 1.
      8. Place the bottle of water on bedside table 1.
    goals: ["On(water_bottle, bedside_table_1)"]
    errors: true

  - id: hospital_i_16_terse
    steps: |
      1. Go to the medicine cabinet.
      2. Open the medicine cabinet.
      3. Pick up the bottle of pills.
      4. Go to the nurse desk.
      5. Open the desk drawer.
      6. Place the bottle of pills in the desk drawer.
    goals: ["Open(medicine_cabinet)", "Open(desk_drawer)", "On(pill_bottle, desk_drawer)"]

  - id: hospital_i_17_chatty_error
    steps: |
      Sure, here's how I'll get the book to the patient in bed 2:

      1. Go to bed 2.
      2. Open the wardrobe next to bed 2. [To check whether the patient's things are in there.]
      3. Go to the window sill.
      4. Pick up the book.
      5. Go to bed 2.
      6. Place the book on bed 2.

      The book will be waiting on the bed. Have a good shift!
    goals: ["On(book, bed_2)"]
    errors: true

  - id: hospital_i_18_markdown
    steps: |
      **Steps**

      ```
      1. Go to the supply shelf
      2. Pick up the shelf label
      3. Place the shelf label on position 3 of the top layer
      4. Pick up the purple box of gloves
      5. Go to the supply cart
      6. Place the purple box of gloves on the top of the supply cart
      ```
    goals: ["On(shelf_label, top_position_3)", "On(gloves_purple, cart_top)"]

  - id: hospital_i_19_drifting_error
    steps: |
      1) fetch the red cup from bedside table 1; bring it to the supply room & wash it
      2) set it down on the lower tray of the supply cart
      3) grab the tray and take it to the nurse station, drop it on the nurse desk
    goals: ["On(cup_red, cart_tray)", "On(tray, nurse_desk)"]
    errors: true

  - id: hospital_i_20_reasoning
    steps: |
      Analysis: The user wants the bottle of pills on position 1 of the medicine cabinet, but the thermometer is there. Position 3 of the medicine cabinet is empty, so the thermometer can move there first. The cabinet is closed and has to be opened before anything inside can be reached.

      Final answer:
      1. Go to the medicine cabinet.
      2. Open the medicine cabinet.
      3. Pick up the thermometer.
      4. Place the thermometer on position 3 of the medicine cabinet.
      5. Pick up the bottle of pills.
      6. Place the bottle of pills on position 1 of the medicine cabinet.
    goals: ["Open(medicine_cabinet)", "On(thermometer, cabinet_position_3)", "On(pill_bottle, cabinet_position_1)"]

  - id: hospital_i_21_terse_error
    steps: |
      1. Go to the nurse desk.
      2. Pick up the pen.
      3. Go to bed 2.
      4. Place the pen on bed 2.
      5. Go to the nurse desk.
      6. Pick up the clipboard.
      7. Go to bed 2.
      8. Place the clipboard on bed 2.
    goals: ["On(clipboard, bed_2)"]
    errors: true

  - id: hospital_i_22_chatty
    steps: |
      Happy to help! This takes two short trips:

      1. Go to the supply cart.
      2. Pick up the bottle of water.
      3. Go to bedside table 2.
      4. Place the bottle of water on bedside table 2. (Within reach of the patient in bed 2.)
      5. Pick up the green cup.
      6. Go to the supply cart.
      7. Place the green cup on the top of the supply cart. [Someone can take it for cleaning from there.]

      Let me know if anything else is needed on the ward.
    goals: ["On(water_bottle, bedside_table_2)", "On(cup_green, cart_top)"]

  - id: hospital_i_23_markdown_error
    steps: |
      | Step | Instruction |
      |------|-------------|
      | 1 | Go to the supply shelf |
      | 2 | Pick up the IV bag |
      | 3 | Go to bed 1 |
      | 4 | Hang the IV bag on the IV pole next to bed 1 |
      | 5 | Go to the supply shelf |
      | 6 | Pick up the box of bandages |
      | 7 | Go to bed 1 |
      | 8 | Place the box of bandages on bed 1 |
    goals: ["On(bandage_box, bed_1)"]
    errors: true

  - id: hospital_i_24_drifting
    steps: |
      1. go to the fridge
      2. grab the blue vial... oops, the fridge is closed. let me start again:
      1. go to the medicine fridge
      2. open it
      3. grab the vial (the blue one)
      4. carry it to the nurse station -> set it down on top of the nurse desk
    goals: ["Open(fridge)", "On(vial_blue, desk_top)"]

  - id: hospital_i_25_reasoning_error
    steps: |
      <think>
      Bed 1's patient wants their phone charger from the patient locker and their book. The locker is closed, so open it. The book is on the window sill. Two objects, two trips, both go onto bedside table 1 so the patient can reach them.
      </think>

      **Final answer:**
      1. Go to the patient locker.
      2. Open the patient locker.
      3. Pick up the phone charger.
      4. Go to bed 1.
      5. Place the phone charger on bedside table 1.
      6. Go to the window sill.
      7. Pick up the book.
      8. Go to bed 1.
      9. Place the book on bedside table 1.
    goals: ["Open(patient_locker)", "On(book, bedside_table_1)"]
    errors: true

  - id: hospital_i_26_terse
    steps: |
      1. Go to the supply cart.
      2. Pick up the tray.
      3. Go to the nurse desk.
      4. Place the tray on the top of the nurse desk.
      5. Pick up the clipboard.
      6. Go to bed 1.
      7. Place the clipboard on bed 1.
    goals: ["On(tray, desk_top)", "On(clipboard, bed_1)"]

  - id: hospital_i_27_chatty_error
    steps: |
      Of course! I'll refill the patient's water and bring it over.

      1. Go to the supply cart.
      2. Pick up the bottle of water.
      3. Refill the bottle of water at the sink. [The one in the supply room.]
      4. Go to bed 1.
      5. Place the bottle of water on bedside table 1.

      The patient in bed 1 should have fresh water now.
    goals: ["On(water_bottle, bedside_table_1)"]
    errors: true

  - id: hospital_i_28_markdown
    steps: |
      ## Plan

      - **Nurse station**
        - Go to the nurse desk
        - Pick up the clipboard
        - Go to bedside table 2
        - Place the clipboard on bedside table 2
      - **Ward**
        - Go to the patient locker
        - Open the patient locker
        - Pick up the bag
        - Go to bed 2
        - Place the bag on bed 2
    goals: ["On(clipboard, bedside_table_2)", "Open(patient_locker)", "On(bag, bed_2)"]
