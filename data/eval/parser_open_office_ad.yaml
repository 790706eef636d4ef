scene: eval/parser_maps/open_office.xml
lists:
  - id: open_office_ad_01_terse
    steps: |
      1. Go to desk 3.
      2. Pick up the tape.
      3. Go to desk 2.
      4. Place the tape on position 3 of desk 2.
    goals: ["On(tape, desk_2_position_3)"]
  - id: open_office_ad_02_terse
    steps: |
      1. Go to the printer station.
      2. Pick up the printout.
      3. Go to desk 1.
      4. Place the printout on desk 1 top.
      5. Go to the kitchenette.
    goals: ["On(printout, desk_1_top)", "Near(kitchenette)"]
  - id: open_office_ad_03_terse
    steps: |
      1. Go to the supply cabinet.
      2. Open the supply cabinet.
      3. Pick up the toner cartridge.
      4. Go to desk 3.
      5. Place the toner cartridge on top of desk 3.
    goals: ["Open(supply_cabinet)", "On(toner, desk_3_top)"]
  - id: open_office_ad_04_terse
    steps: |
      1. Go to the round table.
      2. Pick up the place mat.
      3. Go to the kitchen counter.
      4. Place the place mat on top of the kitchen counter.
      5. Go to desk 2.
      6. Pick up the plant.
    goals: ["On(place_mat, counter_top)", "Holding(plant)"]
  - id: open_office_ad_05_terse_error
    errors: true
    steps: |
      1. Go to the kitchenette.
      2. Pick up the paper cup.
      3. Place the paper cup on position 3 of the round table.
      4. Go to desk 2.
      5. Pick up the folder.
    goals: ["On(paper_cup, round_table_position_3)"]
  - id: open_office_ad_06_terse_error
    errors: true
    steps: |
      1. Go to desk 1.
      2. Pick up the mouse.
      3. Go to desk 4.
      4. Place the mouse on top of desk 4.
      5. Go to desk 3.
      6. Pick up the box of pens.
      7. Place the box of pens in drawer 1 of desk 3.
    goals: ["On(box_of_pens, desk_3_drawer_1)"]
  - id: open_office_ad_07_chatty
    steps: |
      Sure! Here's how the robot can bring the sticky notes to desk 3:

      1. Go to the supply cabinet. (it is in the printer station)
      2. Open the supply cabinet. (it is closed right now)
      3. Pick up the sticky notes. (from slot 2 of the supply cabinet)
      4. Go to desk 3.
      5. Place the sticky notes on top of desk 3. (next to the tape)

      Let me know if you also want the toner cartridge moved!
    goals: ["Open(supply_cabinet)", "On(sticky_notes, desk_3_top)"]
  - id: open_office_ad_08_chatty
    steps: |
      Of course! Here is the plan:

      1. Go to desk 1.
      2. Pick up the red mug. (it's next to the mouse)
      3. Go to the kitchenette.
      4. Place the red mug on top of the kitchen counter. (so it can be washed)
      5. Go to the round table.
      6. Pick up the red marker.
      7. Go to desk 3.
      8. Place the red marker on top of desk 3.

      Correction: step 8 should be "Place the red marker in drawer 1 of desk 3."

      Have a productive day!
    goals: ["On(mug_red, counter_top)", "On(marker_red, desk_3_drawer_1)"]
  - id: open_office_ad_09_chatty
    steps: |
      I'd be glad to help with that! I see two folders on the map, a blue one on position 1 of desk 2 and a green one in drawer 1 of desk 2, so I'm not sure which one you mean.

      QUESTION: Which folder should I bring to the printer station, the blue one or the green one?
    goals: []
  - id: open_office_ad_10_chatty_error
    errors: true
    steps: |
      Here's what I came up with:

      1. Go to the printer station.
      2. Pick up the printout. (the freshly printed page)
      3. Go to desk 2.
      4. Place the printout on position 3 of desk 2.
      5. Tape the printout to desk 2. (so it doesn't blow away)
      6. Go to the kitchenette.

      That should do it, have a nice day!
    goals: ["On(printout, desk_2_position_3)", "Near(kitchenette)"]
  - id: open_office_ad_11_chatty_error
    errors: true
    steps: |
      Okay, here's the plan for you:

      1. Go to desk 1.
      2. Pick up the laptop. (it is usually on desk 1)
      3. Open drawer 1 of desk 1. (the usb stick is inside)
      4. Pick up the usb stick.
      5. Go to desk 3.
      6. Place the usb stick on top of desk 3.

      Let me know if the laptop is somewhere else!
    goals: ["Open(desk_1_drawer_1)", "On(usb_stick, desk_3_top)"]
  - id: open_office_ad_12_chatty
    steps: |
      Happy to help! Here are the steps:

      1. Go to the kitchenette.
      2. Open the fridge. (the lunch box is inside)
      3. Pick up the lunch box. (on the top shelf of the fridge)
      4. Go to desk 2.
      5. Place the lunch box on position 3 of desk 2.
      6. Go to desk 1.

      Correction: step 6 should be "Go to desk 2."

      Enjoy your lunch!
    goals: ["Open(fridge)", "On(lunch_box, desk_2_position_3)", "Near(desk_2)"]
  - id: open_office_ad_13_markdown
    steps: |
      ## Plan

      **Goal:** put the stationery back in the drawers.

      1. **Go to** desk 3
      2. **Pick up** the box of pens
         - it is on top of desk 3, next to the tape
      3. **Place** the box of pens in **drawer 1 of desk 3**
      4. **Go to** desk 2
      5. **Pick up** the stapler
         - it is on position 2 of desk 2
      6. **Place** the stapler in **drawer 2 of desk 2**
    goals: ["On(box_of_pens, desk_3_drawer_1)", "On(stapler, desk_2_drawer_2)"]
  - id: open_office_ad_14_markdown
    steps: |
      ### Steps

      | Step | Action | Target |
      |------|--------|--------|
      | 1 | Go to | the kitchenette |
      | 2 | Pick up | the white mug |
      | 3 | Place | position 3 of the round table |
      | 4 | Go to | the printer station |
    goals: ["On(mug_white, round_table_position_3)", "Near(printer_station)"]
  - id: open_office_ad_15_markdown
    steps: |
      ```json
      ["Go to the printer table.", "Pick up the printout.", "Go to the recycling bin.", "Place the printout in the recycling bin.", "Go to the work area."]
      ```
    goals: ["On(printout, recycling_bin)", "Near(work_area)"]
  - id: open_office_ad_16_markdown_error
    errors: true
    steps: |
      Here are the steps:

      ```
      1. Go to the round table.
      2. Pick up the red marker.
      3. Go to the whiteboard.
      4. Place the red marker on the whiteboard ledge.
      5. Go to desk 2.
      6. Pick up the keys.
      7. Place the keys on position 3 of desk 2.
      ```
    goals: ["On(keys, desk_2_position_3)"]
  - id: open_office_ad_17_markdown_error
    errors: true
    steps: |
      ### Steps
      - **1.** Go to desk 1.
      - **2.** Pick up the stamp.
      - **3.** Go to the printer table.
      - **4.** Stamp the printout.
      - **5.** Place the stamp on the tray.
      - **6.** Go to desk 2.
    goals: ["Near(desk_2)"]
  - id: open_office_ad_18_drifting
    steps: |
      1. goto desk_3, grab tape + bring it to desk_2_position_3
      2. then go to kitchenette
    goals: ["On(tape, desk_2_position_3)", "Near(kitchenette)"]
  - id: open_office_ad_19_drifting
    steps: |
      1. move the plnat from desk 2 to the top of desk 1
      2. move the blue folder from position 1 of desk 2 to position 4 of desk 2 (where the plant was)
      3. go to desk one
    goals: ["On(plant, desk_1_top)", "On(folder_blue, desk_2_position_4)", "Near(desk_1)"]
  - id: open_office_ad_20_drifting
    steps: |
      1. Take the thing next to the mouse on desk 1 (the red mug).
      2. Carry it to the kitchenette and set it down on top of the kitchen counter, sorry, on position 3 of the round table.
      3. open the fridge first, then fetch the water bottle and bring it to desk 3, put it on top of desk 3
    goals: ["On(mug_red, round_table_position_3)", "Open(fridge)", "On(water_bottle, desk_3_top)"]
  - id: open_office_ad_21_drifting_error
    errors: true
    steps: |
      1. go to desk_2
      2. pick [keys]
      oops, let me redo the list:
      1. go to [desk_2]
      2. pick [keys] from desk_2_drawer_2 and put on [desk_1_top]
      3. pick [phone_charger]
    goals: ["On(keys, desk_1_top)"]
  - id: open_office_ad_22_drifting_error
    errors: true
    steps: |
      1. go to desk 1, open drawer 1 of desk 1
      2. take the usb stick out and put it in the drawer below (drawer 2 of desk 1)
      3. grab the marker and drop it in the recycling bin
      4. pick up the stamp and the mouse and put both on top of desk 3
    goals: ["Open(desk_1_drawer_1)", "On(usb_stick, desk_1_drawer_2)", "On(stamp, desk_3_top)", "On(mouse, desk_3_top)"]
  - id: open_office_ad_23_drifting_error
    errors: true
    steps: |
      - go to desk 2
      - water the plant
      - grab the stapler and put it on the position next to the plant
      - then go to the printer station
    goals: ["On(stapler, desk_2_position_3)", "Near(printer_station)"]
  - id: open_office_ad_24_reasoning
    steps: |
      <think>
      The user wants the green folder at the printer so they can scan it. The green folder is in drawer 1 of desk 2, which is open. The output tray only holds the printout, so there is room.
      </think>
      1. Go to desk 2.
      2. Pick up the green folder.
      3. Go to the printer table.
      4. Place the green folder on the output tray.
    goals: ["On(folder_green, output_tray)"]
  - id: open_office_ad_25_reasoning
    steps: |
      Analysis: The usb stick is in drawer 1 of desk 1, which is closed. The user wants it stored in the supply cabinet, which is closed too; slot 3 of the supply cabinet is empty.
      Plan: open the drawer, take the usb stick, open the supply cabinet, put the stick on slot 3, then return to the work area.

      Final answer:
      1. Go to desk 1.
      2. Open drawer 1 of desk 1.
      3. Pick up the usb stick.
      4. Go to the supply cabinet.
      5. Open the supply cabinet.
      6. Place the usb stick on slot 3 of the supply cabinet.
      7. Go to the work area.
    goals: ["Open(desk_1_drawer_1)", "Open(supply_cabinet)", "On(usb_stick, cabinet_slot_3)", "Near(work_area)"]
  - id: open_office_ad_26_reasoning
    steps: |
      <think>
      "Bring me the marker" - there are two markers: a black one in drawer 1 of desk 3 and a red one on position 2 of the round table. I should not guess.
      </think>
      QUESTION: Do you want the black marker or the red marker?
    goals: []
  - id: open_office_ad_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The user wants the scissors and the tape on desk 1. The scissors are probably in the supply cabinet, the tape is on desk 3.

      Answer:
      1. Go to the supply cabinet.
      2. Open the supply cabinet.
      3. Pick up the scissors.
      4. Go to desk 3.
      5. Pick up the tape.
      6. Go to desk 1.
      7. Place the tape on top of desk 1.
    goals: ["Open(supply_cabinet)", "On(tape, desk_1_top)"]
  - id: open_office_ad_28_reasoning_error
    errors: true
    steps: |
      Plan: clear the round table. The place mat is on position 1 of the round table and the red marker on position 2 of the round table.

      Final answer:
      1. Go to the round table.
      2. Pick up the red marker.
      3. Go to desk 2.
      4. Place the red marker in the drawer.
      5. Go to the round table.
      6. Pick up the place mat.
      7. Place the place mat on top of the kitchen counter.
    goals: ["On(place_mat, counter_top)"]
