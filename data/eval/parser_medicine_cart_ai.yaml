scene: eval/parser_maps/medicine_cart.xml
lists:
  - id: medicine_cart_ai_01_terse
    steps: |
      1. Open the top drawer.
      2. Pick up the red pill bottle.
      3. Place the red pill bottle on the top of the bedside table.
      4. Pick up the white pill bottle.
      5. Place the white pill bottle on cup 3.
    goals: ["Open(top_drawer)", "On(pill_bottle_red, bedside_top)", "On(pill_bottle_white, cup_3)"]
  - id: medicine_cart_ai_02_terse
    steps: |
      1. Open the sharps bin.
      2. Pick up the used needle.
      3. Place the used needle in the sharps bin.
      4. Pick up the lancet.
      5. Place the lancet in the sharps bin.
    goals: ["Open(sharps_bin)", "On(used_needle, sharps_bin)", "On(lancet, sharps_bin)"]
  - id: medicine_cart_ai_03_terse
    steps: |
      1. Pick up the tablet.
      2. Place the tablet on cup 5.
      3. Pick up the patch.
      4. Place the patch on cup 6.
      5. Pick up the spray.
      6. Place the spray on position 4 of the upper shelf.
    goals: ["On(tablet, cup_5)", "On(patch, cup_6)", "On(spray, position_14)"]
  - id: medicine_cart_ai_04_terse_error
    errors: true
    steps: |
      1. Pick up the glucose meter.
      2. Place the glucose meter on position 5 of the lower shelf.
      3. Pick up the blister pack.
    goals: ["On(glucose_meter, position_25)"]
  - id: medicine_cart_ai_05_terse_error
    errors: true
    steps: |
      1. Open the top drawer.
      2. Pick up the morphine vial.
      3. Place the morphine vial on slot 4 of the top drawer.
      4. Pick up the insulin pen.
      5. Place the insulin pen on slot 4 of the top drawer.
    goals: ["Open(top_drawer)", "On(insulin_pen, top_drawer_slot_4)"]
  - id: medicine_cart_ai_06_terse
    steps: |
      1. Pick up the saline bag.
      2. Place the saline bag on position 15.
      3. Pick up the ointment tube.
      4. Place the ointment tube on cup 8.
      5. Pick up the saline bag.
      6. Place the saline bag on the top of the cart.
    goals: ["On(ointment, cup_8)", "On(saline_bag, cart_top)"]
  - id: medicine_cart_ai_07_chatty
    steps: |
      Sure! Here's how I'd set up the tray:

      1. Pick up the green blister pack. (It's in cup 1.)
      2. Place the green blister pack on cup 9.
      3. Pick up the thermometer. (From the top of the cart.)
      4. Place the thermometer on the top of the bedside table. (So the nurse can reach it.)

      Let me know if anything else is needed!
    goals: ["On(blister_green, cup_9)", "On(thermometer, bedside_top)"]
  - id: medicine_cart_ai_08_chatty
    steps: |
      Here are the steps for the dressing change:

      1. Open the bottom drawer.
      2. Pick up the tape.
      3. Place the tape on cup 10.
      4. Pick up the bandage.
      5. Place the bandage on cup 3.

      Correction: step 5 should be "Place the bandage on the top of the cart."
    goals: ["Open(bottom_drawer)", "On(tape, cup_10)", "On(bandage, cart_top)"]
  - id: medicine_cart_ai_09_chatty_error
    errors: true
    steps: |
      Of course! I'll tidy up the cart for you.

      1. Pick up the scissors. (They are on the top of the cart.)
      2. Place the scissors on position 5 of the upper shelf.
      3. Pick up the patch. (It's in cup 4.)
      4. Place the patch on an empty cup. (Any free one works.)

      All done, the cart should be tidier now!
    goals: ["On(scissors, position_15)"]
  - id: medicine_cart_ai_10_chatty_error
    errors: true
    steps: |
      Happy to help!

      1. Pick up the drawer key. (It's on the bedside table.)
      2. Unlock the top drawer with the drawer key.
      3. Place the drawer key on the top of the cart.
      4. Pick up the inhaler.
      5. Place the inhaler on cup 6. (For the patient in bed 2.)

      Have a good shift!
    goals: ["On(drawer_key, cart_top)", "On(inhaler, cup_6)"]
  - id: medicine_cart_ai_11_chatty
    steps: |
      I'd be glad to help with the medication round! The map has two pill bottles in the top drawer, a red one and a white one.

      QUESTION: Which pill bottle should I put on the tray, the red one or the white one?
    goals: []
  - id: medicine_cart_ai_12_markdown
    steps: |
      ## Morning round

      1. **Open** the **bottom drawer**.
      2. **Pick up** the **gauze pad**.
      3. **Place** the gauze pad on **the top of the cart**.
      4. **Pick up** the **tape**.
      5. **Place** the tape on **cup 5**.
    goals: ["Open(bottom_drawer)", "On(gauze_pad, cart_top)", "On(tape, cup_5)"]
  - id: medicine_cart_ai_13_markdown
    steps: |
      | Step | Action |
      |------|--------|
      | 1 | Pick up the yellow blister pack |
      | 2 | Place the yellow blister pack on cup 10 |
      | 3 | Pick up the eye drops |
      | 4 | Place the eye drops on cup 2 |
    goals: ["On(blister_yellow, cup_10)", "On(eye_drops, cup_2)"]
  - id: medicine_cart_ai_14_markdown
    steps: |
      ```json
      [
        "Open the sharps bin.",
        "Pick up the syringe.",
        "Place the syringe in the sharps bin.",
        "Pick up the box of gloves.",
        "Place the box of gloves on the top of the bedside table."
      ]
      ```
    goals: ["Open(sharps_bin)", "On(syringe, sharps_bin)", "On(glove_box, bedside_top)"]
  - id: medicine_cart_ai_15_markdown
    steps: |
      ### Plan

      - **Step 1:** Open the top drawer.
        - it is closed
      - **Step 2:** Pick up the insulin pen.
        - it is in slot 3 of the top drawer
      - **Step 3:** Place the insulin pen on cup 3.
      - **Step 4:** Pick up the glucose meter.
        - on position 4 of the lower shelf
        - hold it for the nurse
    goals: ["Open(top_drawer)", "On(insulin_pen, cup_3)", "Holding(glucose_meter)"]
  - id: medicine_cart_ai_16_markdown_error
    errors: true
    steps: |
      ```
      1. Pick up the thermometer.
      2. Place the thermometer in the third drawer.
      3. Pick up the tablet.
      4. Place the tablet on cup 9.
      ```
    goals: ["On(tablet, cup_9)"]
  - id: medicine_cart_ai_17_markdown_error
    errors: true
    steps: |
      **Steps:**

      | # | Step |
      |---|------|
      | 1 | Pick up the blue one |
      | 2 | Crush the tablet |
      | 3 | Pick up the spray |
      | 4 | Place the spray on cup 8 |
    goals: ["On(spray, cup_8)"]
  - id: medicine_cart_ai_18_drifting
    steps: |
      1. pick [patch] from [cup_4]
      2. place [patch] on [bedside_top]
      3. pick eye_drops, place on cup_3
    goals: ["On(patch, bedside_top)", "On(eye_drops, cup_3)"]
  - id: medicine_cart_ai_19_drifting
    steps: |
      1. Grab the eye drops and drop them in cup 5.
      2. Take the scissors, set them down on cup 6.
      3. Move the inhaler from position 3 of the upper shelf to position 4 of the upper shelf.
    goals: ["On(eye_drops, cup_5)", "On(scissors, cup_6)", "On(inhaler, position_14)"]
  - id: medicine_cart_ai_20_drifting
    steps: |
      1. pick up the glucse meter
      2. put it on cup 3 - actually no, cup 8
      3. fetch the lancet (its right next to where the glucose meter was) and bring it to the top of the bedside table
    goals: ["On(glucose_meter, cup_8)", "On(lancet, bedside_top)"]
  - id: medicine_cart_ai_21_drifting_error
    errors: true
    steps: |
      ok here goes
      1. open the top drawer
      2. grab the pill bottle from the drawer and put it on cup 9
      3. take the white tablet and drop it on cup 10
    goals: ["Open(top_drawer)", "On(tablet, cup_10)"]
  - id: medicine_cart_ai_22_drifting_error
    errors: true
    steps: |
      1. Pick up the used needle
      2. Pla-

      sorry, restarting.
      1. open the sharps bin
      2. take the syringe and drop it in the sharps bin
      3. get the saline bag, set it down on position 5 of the lower shelf
      4. grab the morphine, put it in cup 3
    goals: ["Open(sharps_bin)", "On(syringe, sharps_bin)", "On(saline_bag, position_25)"]
  - id: medicine_cart_ai_23_drifting_error
    errors: true
    steps: |
      1. grab the thermometer
      2. shake it down
      3. put it on cup 9
      4. wipe the tray with the gauze pad
      5. pick up the box of gloves and set it down on top of the bedside table
    goals: ["On(thermometer, cup_9)", "On(glove_box, bedside_top)"]
  - id: medicine_cart_ai_24_reasoning
    steps: |
      <think>
      The nurse wants the morning medication on the tray. The red pill bottle is in slot 1 of the
      top drawer, which is closed; the insulin pen is in slot 3. Free cups: 3, 5, 6, 8, 9, 10.
      </think>
      1. Open the top drawer.
      2. Pick up the red pill bottle.
      3. Place the red pill bottle on cup 3.
      4. Pick up the insulin pen.
      5. Place the insulin pen on cup 5.
    goals: ["Open(top_drawer)", "On(pill_bottle_red, cup_3)", "On(insulin_pen, cup_5)"]
  - id: medicine_cart_ai_25_reasoning
    steps: |
      Analysis: The used needle lies on the top of the cart. Sharps must go into the sharps bin,
      which is closed. The nurse also asked for the drawer key.
      Plan: open the bin, dispose of the needle, then pick up the drawer key and hold it.

      Final answer:
      1. Open the sharps bin.
      2. Pick up the used needle.
      3. Place the used needle in the sharps bin.
      4. Pick up the drawer key.
    goals: ["Open(sharps_bin)", "On(used_needle, sharps_bin)", "Holding(drawer_key)"]
  - id: medicine_cart_ai_26_reasoning_error
    errors: true
    steps: |
      Reasoning: Saline should be kept cool, so it goes to the fridge. The spray belongs on the
      upper shelf at the free end.

      Answer:
      1. Pick up the saline bag.
      2. Place the saline bag in the fridge.
      3. Pick up the spray.
      4. Place the spray on position 5 of the upper shelf.
    goals: ["On(spray, position_15)"]
  - id: medicine_cart_ai_27_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants the blue item off the upper shelf and the spray thrown away.
      </think>
      Answer:
      1. Pick up the blue item on the upper shelf.
      2. Pick up the spray.
      3. Place the spray in the waste bin.
    goals: ["On(spray, waste_bin)"]
  - id: medicine_cart_ai_28_reasoning
    steps: |
      <think>
      "Give the patient his pills." There are two pill bottles, a red one and a white one, and the
      blister packs hold pills too. I can't tell which one is meant.
      </think>
      Plan: ask before moving anything.

      QUESTION: Which pills should I give the patient: the red pill bottle, the white pill bottle or a blister pack?
    goals: []
