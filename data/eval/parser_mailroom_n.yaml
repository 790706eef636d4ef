scene: eval/parser_maps/mailroom.xml
lists:
  # ---------------------------------------------------------------- terse
  - id: mailroom_n_01_terse
    steps: |
      1. Go to the pigeonhole rack.
      2. Pick up the registered letter.
      3. Place the registered letter in pigeonhole 3.
      4. Pick up the stack of postcards.
      5. Place the stack of postcards in pigeonhole 7.
      6. Go to the front office.
    goals: ["On(registered_letter, pigeonhole_3)", "On(postcards, pigeonhole_7)", "Near(front_office)"]
  - id: mailroom_n_02_terse
    steps: |
      1. Go to the front counter.
      2. Pick up the open sign.
      3. Go to the sorting table.
      4. Place the open sign on sorting table slot 3.
      5. Go to the front counter.
    goals: ["On(open_sign, sorting_table_slot_3)", "Near(front_counter)"]
  - id: mailroom_n_03_terse_error
    errors: true
    steps: |
      1. Go to the front counter.
      2. Pick up the stapler.
      3. Pick up the stamp.
      4. Go to the sorting table.
      5. Place the stamp on slot 3 of the sorting table.
    goals: ["On(stamp, sorting_table_slot_3)"]
  - id: mailroom_n_04_terse
    steps: |
      1. Go to parcel locker 1.
      2. Open parcel locker 1.
      3. Pick up the gift box.
      4. Go to the sorting table.
      5. Place the gift box on slot 3 of the sorting table.
    goals: ["Open(parcel_locker_1)", "On(gift_box, sorting_table_slot_3)"]
  - id: mailroom_n_05_terse_error
    errors: true
    steps: |
      1. Go to parcel locker 2.
      2. Open parcel locker 2.
      3. Go to the front counter.
      4. Pick up the express parcel.
      5. Go to parcel locker 2.
      6. Place the express parcel in parcel locker 2.
      7. Lock parcel locker 2.
    goals: ["Open(parcel_locker_2)", "On(express_parcel, parcel_locker_2)"]
  - id: mailroom_n_06_terse
    steps: |
      1. Go to the sorting shelf.
      2. Pick up the tape.
      3. Place the tape on the bottom shelf.
      4. Pick up the locker key.
      5. Go to the front counter.
    goals: ["On(tape, bottom_shelf)", "Holding(locker_key)", "Near(front_counter)"]
  # ---------------------------------------------------------------- chatty
  - id: mailroom_n_07_chatty
    steps: |
      Sure thing! Here's how the robot can get the envelopes sorted:

      1. Go to the pigeonhole rack. (It's in the sorting room.)
      2. Pick up the white envelope. (It's in pigeonhole 1.)
      3. Place the white envelope in pigeonhole 5. (The top row is for outgoing mail.)
      4. Pick up the yellow envelope.
      5. Place the yellow envelope in pigeonhole 8.

      Let me know if anything else needs sorting!
    goals: ["On(envelope_white, pigeonhole_5)", "On(envelope_yellow, pigeonhole_8)"]
  - id: mailroom_n_08_chatty
    steps: |
      Happy to help! Here are the steps:

      1. Go to the sorting table.
      2. Pick up the grey mail tray.
      3. Go to the loading dock.
      4. Place the grey mail tray on the mail cart.
      5. Go to the sorting room.

      Correction: step 4 should be "Place the grey mail tray on the pallet."

      That should keep the table clear!
    goals: ["On(mail_tray_grey, pallet)", "Near(sorting_room)"]
  - id: mailroom_n_09_chatty_error
    errors: true
    steps: |
      Of course! Here's a plan to get things ready at the dock:

      1. Go to the sorting table.
      2. Pick up the pen. (It's in slot 5.)
      3. Place the pen on slot 3 of the sorting table.
      4. Pick up the mail tray and place it on the mail cart. (It's needed at the dock.)

      Hope that helps!
    goals: ["On(pen, sorting_table_slot_3)"]
  - id: mailroom_n_10_chatty_error
    errors: true
    steps: |
      Alright! To hand the customer their watch:

      1. Go to parcel locker 2. (The watch was left there.)
      2. Open parcel locker 2.
      3. Pick up the watch.
      4. Go to the customer window. (So the customer can take it.)
      5. Go to the front counter.

      Here you go, the customer will have their watch in a moment!
    goals: ["Open(parcel_locker_2)", "Holding(watch)", "Near(front_counter)"]
  - id: mailroom_n_11_chatty
    steps: |
      I'd be glad to help, but I'm not sure which envelope you mean: there is a white one and a
      yellow one in the pigeonholes.

      QUESTION: Which envelope should the robot bring to the front counter, the white one or the yellow one?
    goals: []
  # ---------------------------------------------------------------- markdown
  - id: mailroom_n_12_markdown
    steps: |
      ## Plan: weigh the small parcel

      1. **Go to** the front counter.
      2. **Pick up** the express parcel.
      3. **Go to** the sorting table.
      4. **Place** the express parcel on **slot 3 of the sorting table**.
      5. **Pick up** the small parcel.
      6. **Go to** the front counter.
      7. **Place** the small parcel on the **scale**.
    goals: ["On(express_parcel, sorting_table_slot_3)", "On(small_parcel, scale)"]
  - id: mailroom_n_13_markdown
    steps: |
      | Step | Instruction |
      |-----:|-------------|
      | 1 | Go to the supply cabinet. |
      | 2 | Open the supply cabinet. |
      | 3 | Pick up the roll of labels. |
      | 4 | Go to the sorting table. |
      | 5 | Place the roll of labels on slot 3 of the sorting table. |
      | 6 | Go to the front office. |
    goals: ["Open(supply_cabinet)", "On(label_roll, sorting_table_slot_3)", "Near(front_office)"]
  - id: mailroom_n_14_markdown
    steps: |
      ```json
      [
        {"step": 1, "action": "go to", "place": "mail cart"},
        {"step": 2, "action": "pick up", "object": "bubble wrap"},
        {"step": 3, "action": "go to", "place": "sorting shelf"},
        {"step": 4, "action": "place", "object": "bubble wrap", "place": "bottom shelf"},
        {"step": 5, "action": "go to", "place": "pigeonhole rack"}
      ]
      ```
    goals: ["On(bubble_wrap, bottom_shelf)", "Near(pigeonhole_rack)"]
  - id: mailroom_n_15_markdown_error
    errors: true
    steps: |
      ### Steps

      - **1. Go to the sorting shelf.**
        - the customs form is on the middle shelf
      - **2. Pick up the customs form.**
      - **3. Place the customs form on the top shelf.**
      - **4. Pick up the scissors.**
        - they are needed to open the parcel later
    goals: ["On(customs_form, top_shelf)"]
  - id: mailroom_n_16_markdown_error
    errors: true
    steps: |
      ```
      1. Go to the front counter.
      2. Weigh the express parcel.
      3. Pick up the express parcel.
      4. Go to the loading dock.
      5. Place the express parcel on the pallet.
      6. Go to the front office.
      ```
    goals: ["On(express_parcel, pallet)", "Near(front_office)"]
  - id: mailroom_n_17_markdown
    steps: |
      **Steps**

      1. Go to the front counter.
      2. Pick up the stamp.
         - *location:* position 1 of the front counter
      3. Go to the sorting table.
      4. Place the stamp on slot 3 of the sorting table.
      5. Pick up the file.
         - *location:* slot 6 of the sorting table
      6. Go to the front counter.
      7. Place the file on position 1 of the front counter.
    goals: ["On(stamp, sorting_table_slot_3)", "On(file, counter_position_1)"]
  # ---------------------------------------------------------------- drifting
  - id: mailroom_n_18_drifting
    steps: |
      go to front_counter -> grab the counter bell -> take it to the sorting room -> set it down on sorting_table_slot_3 -> go back to front office
    goals: ["On(counter_bell, sorting_table_slot_3)", "Near(front_office)"]
  - id: mailroom_n_19_drifting
    steps: |
      1. go to [pigeonhole_rack]
      2. move [envelope_yellow] from [pigeonhole_4] to [pigeonhole_7]
      3. move the postcards from pigeonhole 2 to pigeonhole 4 (the one envelope_yellow just left)
      4. go to [loading_dock]
    goals: ["On(envelope_yellow, pigeonhole_7)", "On(postcards, pigeonhole_4)", "Near(loading_dock)"]
  - id: mailroom_n_20_drifting_error
    errors: true
    steps: |
      1. go to the pigeonhole rack
      2. take the registered letter out of pigeonhole 6
      3. stamp the registered letter
      4. put the registered letter in pigeonhole 3
    goals: ["On(registered_letter, pigeonhole_3)"]
  - id: mailroom_n_21_drifting_error
    errors: true
    steps: |
      1. go to sorting table
      2. pick up the pen and drop it on slot 3 of the sorting table
      3. go to the pigeonhole rack
      4. grab the envelope and stick it in pigeonhole 5
      5. go to the front office
    goals: ["On(pen, sorting_table_slot_3)", "Near(front_office)"]
  - id: mailroom_n_22_drifting_error
    errors: true
    steps: |
      Ok here are the steps:
      1. go to the front counter
      2. pick up the open sign
      hmm wait, let me redo that
      1. go to the front counter
      2. grab the open sign and put it on the empty slot of the sorting table (slot 3)
      3. go to the staff kitchen
      4. go back to the front office
    goals: ["On(open_sign, sorting_table_slot_3)", "Near(front_office)"]
  - id: mailroom_n_23_drifting
    steps: |
      1. go to teh supply cabinet, open it
      2. pick up the roll of lables and put it in cabinet position 2
      3. go to the palet and grab the large parcel
      4. go to the front office
    goals: ["Open(supply_cabinet)", "On(label_roll, cabinet_position_2)", "Holding(large_parcel)", "Near(front_office)"]
  # ---------------------------------------------------------------- reasoning
  - id: mailroom_n_24_reasoning
    steps: |
      <think>
      The user wants the gift box moved from parcel locker 1 to parcel locker 2. Both lockers are
      closed, so both have to be opened. The watch is in parcel locker 2, but there is room beside it.
      Opening parcel locker 2 first means the robot never has to open a door with the box in hand.
      </think>

      1. Go to parcel locker 2.
      2. Open parcel locker 2.
      3. Go to parcel locker 1.
      4. Open parcel locker 1.
      5. Pick up the gift box.
      6. Go to parcel locker 2.
      7. Place the gift box in parcel locker 2.
    goals: ["Open(parcel_locker_2)", "Open(parcel_locker_1)", "On(gift_box, parcel_locker_2)"]
  - id: mailroom_n_25_reasoning
    steps: |
      Plan: The locker key should be kept in a pigeonhole where the staff can find it; pigeonhole 5
      is free. The box of rubber bands should be moved up from the bottom shelf to the middle shelf.
      Afterwards the robot returns to the front office.

      Reasoning: The key is on the middle shelf of the sorting shelf, so the robot starts there. Both
      tasks are in the sorting room.

      Final answer:
      1. Go to the sorting shelf.
      2. Pick up the locker key.
      3. Go to the pigeonhole rack.
      4. Place the locker key in pigeonhole 5.
      5. Go to the sorting shelf.
      6. Pick up the box of rubber bands.
      7. Place the box of rubber bands on the middle shelf.
      8. Go to the front office.
    goals: ["On(locker_key, pigeonhole_5)", "On(rubber_bands, middle_shelf)", "Near(front_office)"]
  - id: mailroom_n_26_reasoning_error
    errors: true
    steps: |
      Analysis: The user wants packing supplies at the sorting table. The tape is on the top shelf,
      and slot 3 of the sorting table is free. A box cutter would also help.

      Answer:
      1. Go to the sorting shelf.
      2. Pick up the tape.
      3. Go to the sorting table.
      4. Place the tape on slot 3 of the sorting table.
      5. Pick up the box cutter.
    goals: ["On(tape, sorting_table_slot_3)"]
  - id: mailroom_n_27_reasoning_error
    errors: true
    steps: |
      <think>
      The yellow mail should go to the top row of the pigeonhole rack, and the white envelope too.
      Pigeonholes 5 and 8 are free.
      </think>

      Final answer:
      1. Go to the pigeonhole rack.
      2. Pick up the yellow one and place it in pigeonhole 8.
      3. Pick up the white envelope.
      4. Place the white envelope in pigeonhole 5.
      5. Go to the front counter.
    goals: ["On(envelope_white, pigeonhole_5)", "Near(front_counter)"]
  - id: mailroom_n_28_reasoning
    steps: |
      Analysis: The user asked to "put the parcel in a locker". There are three parcels (the small
      parcel, the large parcel and the express parcel) and the request does not say which one.

      Final answer:
      QUESTION: Which parcel should go into the locker: the small parcel, the large parcel or the express parcel?
    goals: []
