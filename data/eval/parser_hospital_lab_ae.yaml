scene: eval/parser_maps/hospital_lab.xml
lists:
  # ---------------- terse ----------------
  - id: hospital_lab_ae_01_terse
    steps: |
      1. Open the centrifuge.
      2. Pick up the red blood tube.
      3. Place the red blood tube on position 3 of the centrifuge.
      4. Pick up the blue blood tube.
      5. Place the blue blood tube on position 2 of the centrifuge.
    goals: ["Open(centrifuge)", "On(tube_3, centrifuge_position_3)", "On(tube_4, centrifuge_position_2)"]
  - id: hospital_lab_ae_02_terse
    steps: |
      1. Pick up tube 1.
      2. Place tube 1 on rack b slot 2.
      3. Pick up tube 2.
      4. Place tube 2 on rack b slot 3.
    goals: ["On(tube_1, rack_b_slot_2)", "On(tube_2, rack_b_slot_3)"]
  - id: hospital_lab_ae_03_terse
    steps: |
      1. Open the sample fridge.
      2. Pick up the green blood tube.
      3. Place the green blood tube on slot 4 of rack A.
      4. Pick up the urine sample cup.
    goals: ["Open(fridge)", "On(tube_5, rack_a_slot_4)", "Holding(urine_cup)"]
  - id: hospital_lab_ae_04_terse
    steps: |
      1. Pick up the tape.
      2. Place the tape on the right tray.
      3. Pick up the spray.
      4. Place the spray on the left tray.
      5. Pick up the label.
      6. Place the label on position 3 of the sorting tray.
    goals: ["On(tape, right_tray)", "On(spray, left_tray)", "On(label, sorting_tray_position_3)"]
  - id: hospital_lab_ae_05_terse_error
    errors: true
    steps: |
      1. Pick up the swab.
      2. Place the swab in the biohazard bin.
      3. Pick up the purple blood tube in slot 1 of rack A.
      4. Place the purple blood tube on slot 2 of rack C.
    goals: ["On(swab, biohazard_bin)"]
  - id: hospital_lab_ae_06_terse_error
    errors: true
    steps: |
      1. Pick up the red marker.
      2. Place the red marker on position 3 of the sorting tray.
      3. Label the red blood tube.
      4. Pick up the box of slides.
      5. Place the box of slides on the microscope stage.
    goals: ["On(marker_red, sorting_tray_position_3)", "On(slide_box, microscope_stage)"]
  # ---------------- chatty ----------------
  - id: hospital_lab_ae_07_chatty
    steps: |
      Sure! Here's a plan to get the samples ready for spinning:

      1. Open the centrifuge. (The lid is closed right now.)
      2. Pick up the purple blood tube in slot 1 of rack A.
      3. Place it on position 3 of the centrifuge. (Opposite the orange centrifuge tube, for balance.)
      4. Pick up the purple blood tube in slot 2 of rack A.
      5. Place it on position 2 of the centrifuge.

      Once these are loaded, the centrifuge is ready to go. Let me know if you want me to add more tubes!
    goals: ["Open(centrifuge)", "On(tube_1, centrifuge_position_3)", "On(tube_2, centrifuge_position_2)"]
  - id: hospital_lab_ae_08_chatty
    steps: |
      Happy to help! Here are the steps:

      1. Pick up the brown reagent bottle. (it's on the scale)
      2. Place the brown reagent bottle on the left tray.
      3. Open the sample fridge.
      4. Pick up the white reagent bottle.
      5. Place the white reagent bottle on the scale. (so it can be weighed)

      Correction: step 5 should be "Place the white reagent bottle on the right tray."
    goals: ["On(bottle_brown, left_tray)", "Open(fridge)", "On(bottle_white, right_tray)"]
  - id: hospital_lab_ae_09_chatty
    steps: |
      Thanks for the request! There are two purple blood tubes in rack A (in slot 1 and in slot 2), so I'm not sure which one should go into the centrifuge.

      QUESTION: Which purple blood tube do you want in the centrifuge, the one in slot 1 or the one in slot 2 of rack A?
    goals: []
  - id: hospital_lab_ae_10_chatty_error
    errors: true
    steps: |
      Of course! Let me set up the bench for the next patient.

      1. Pick up the pipette. (from the pipette stand)
      2. Place the pipette on the right tray.
      3. Pick up the yellow blood tube. (the serum tube)
      4. Pick up the box of gloves.
      5. Place the box of gloves on the left tray. (so it's within easy reach)

      That's everything, the bench is ready!
    goals: ["On(pipette, right_tray)", "On(glove_box, left_tray)"]
  - id: hospital_lab_ae_11_chatty_error
    errors: true
    steps: |
      Sure thing! Here's the plan:

      1. Open the cool box.
      2. Pick up the ice pack.
      3. Place the ice pack on the right tray. (it will keep the samples cool there)
      4. Pick up the blue blood tube.
      5. Place the blue blood tube on slot 5. (next to the other tubes)

      I hope that helps!
    goals: ["Open(cool_box)", "On(ice_pack, right_tray)"]
  - id: hospital_lab_ae_12_chatty
    steps: |
      Here you go:

      1. Pick up tube 4. (the blue blood tube)
      2. Place tube 4 on rack a slot 5. (next to the other tubes)
      3. Pick up the black marker. (on position 1 of the sorting tray)
      4. Place the black marker on the left tray.

      Done, everything is now grouped by type. Let me know if you need any changes!
    goals: ["On(tube_4, rack_a_slot_5)", "On(marker_black, left_tray)"]
  # ---------------- markdown ----------------
  - id: hospital_lab_ae_13_markdown
    steps: |
      # Plan: swap the slide and its box

      **Steps**

      1. **Pick up** the *microscope slide*.
      2. **Place** the microscope slide on **position 3 of the sorting tray**.
      3. **Pick up** the *box of slides*.
      4. **Place** the box of slides on the **microscope stage**.
    goals: ["On(slide, sorting_tray_position_3)", "On(slide_box, microscope_stage)"]
  - id: hospital_lab_ae_14_markdown
    steps: |
      | Step | Action | Object | Target |
      |------|--------|--------|--------|
      | 1 | Open | centrifuge | - |
      | 2 | Pick up | centrifuge tube | - |
      | 3 | Place | centrifuge tube | slot 6 of rack A |
    goals: ["Open(centrifuge)", "On(centrifuge_tube, rack_a_slot_6)"]
  - id: hospital_lab_ae_15_markdown
    steps: |
      Here is the plan as a JSON array:

      ```json
      [
        "Pick up the timer.",
        "Place the timer on the right tray.",
        "Pick up the urine sample cup.",
        "Place the urine sample cup on the scale."
      ]
      ```
    goals: ["On(timer, right_tray)", "On(urine_cup, scale)"]
  - id: hospital_lab_ae_16_markdown_error
    errors: true
    steps: |
      ## Centrifuge run

      - **Load**
        1. Open the centrifuge.
        2. Pick up the red blood tube.
        3. Place the red blood tube on position 3 of the centrifuge.
      - **Run**
        4. Start the centrifuge for 10 minutes.
        5. Pick up the timer.
    goals: ["Open(centrifuge)", "On(tube_3, centrifuge_position_3)", "Holding(timer)"]
  - id: hospital_lab_ae_17_markdown_error
    errors: true
    steps: |
      ```
      1. Open the cool box.
      2. Pick up the ice pack.
      3. Place the ice pack in the freezer.
      4. Pick up the sample bag.
      5. Place the sample bag in the cool box.
      ```
    goals: ["Open(cool_box)", "On(sample_bag, cool_box)"]
  # ---------------- drifting ----------------
  - id: hospital_lab_ae_18_drifting
    steps: |
      1. pick tube_2
      2. put tube_2 -> rack_b_slot_4
      3. grab swab, drop in biohazard_bin
    goals: ["On(tube_2, rack_b_slot_4)", "On(swab, biohazard_bin)"]
  - id: hospital_lab_ae_19_drifting
    steps: |
      1. Move the tape [tape] from the left tray to the right tray [right_tray].
      2. Take the spray and set it down on the scale.
      3. Bring the label over to the microscope stage.
    goals: ["On(tape, right_tray)", "On(spray, scale)", "On(label, microscope_stage)"]
  - id: hospital_lab_ae_20_drifting_error
    errors: true
    steps: |
      1. open the centrifudge
      2. pick up the orange centrifuge tube and put it on slot 3 of rack b.. no actually slot 2 of rack B
      3. fetch the syringe
    goals: ["Open(centrifuge)", "On(centrifuge_tube, rack_b_slot_2)"]
  - id: hospital_lab_ae_21_drifting
    steps: |
      1. Pick up the red marker.
      2. Place it next to the timer.
      Let me redo this properly:
      1. Pick up the red marker.
      2. Place it on the right tray.
      3. Pick up the purple blood tube from slot 2 of rack A.
      4. Put it in the last slot of rack A.
    goals: ["On(marker_red, right_tray)", "On(tube_2, rack_a_slot_6)"]
  - id: hospital_lab_ae_22_drifting_error
    errors: true
    steps: |
      1. take the blood culture bottle off the sorting tray and put it on the right tray
      2. move the purple tube to slot 3 of rack B
      3. grab the pipette, it goes on the left tray
    goals: ["On(culture_bottle, right_tray)", "On(pipette, left_tray)"]
  - id: hospital_lab_ae_23_drifting_error
    errors: true
    steps: |
      1. grab tube_4 and put it on position 3 of the sorting tray
      2. shake the green spray well
      3. then pick up the box of gloves and set it down on the left tray
    goals: ["On(tube_4, sorting_tray_position_3)", "On(glove_box, left_tray)"]
  # ---------------- reasoning ----------------
  - id: hospital_lab_ae_24_reasoning
    steps: |
      <think>
      The user wants the urine sample refrigerated. The green blood tube is already in the fridge on position 1, the white reagent bottle on position 2, so position 3 of the fridge is free. The fridge is closed, so open it first.
      </think>
      1. Open the sample fridge.
      2. Pick up the urine sample cup.
      3. Place the urine sample cup on position 3 of the fridge.
    goals: ["Open(fridge)", "On(urine_cup, fridge_position_3)"]
  - id: hospital_lab_ae_25_reasoning
    steps: |
      Analysis: The user wants the pipette moved out of the way and the timer handed over. Position 3 of the sorting tray is free.

      Plan: move the pipette first, then pick up the timer and keep holding it.

      Final answer:
      1. Pick up the pipette.
      2. Place the pipette on position 3 of the sorting tray.
      3. Pick up the timer.
    goals: ["On(pipette, sorting_tray_position_3)", "Holding(timer)"]
  - id: hospital_lab_ae_26_reasoning
    steps: |
      <think>
      "Put the marker away." There is a red marker on the left tray and a black marker on position 1 of the sorting tray. I cannot tell which one is meant.
      </think>
      Final answer:
      QUESTION: Which marker should I put away, the red one or the black one?
    goals: []
  - id: hospital_lab_ae_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The spin is finished. The orange centrifuge tube should go back to a rack, and the blue blood tube should be spun next, in the position the centrifuge tube leaves free.

      Answer:
      1. Open the centrifuge.
      2. Pick up the centrifuge tube.
      3. Place the centrifuge tube on slot 4.
      4. Pick up the blue blood tube.
      5. Place the blue blood tube on position 1 of the centrifuge.
    goals: ["Open(centrifuge)", "On(tube_4, centrifuge_position_1)"]
  - id: hospital_lab_ae_28_reasoning_error
    errors: true
    steps: |
      <think>
      The red blood tube must be registered before it goes to rack B. Slots 5 and 6 of rack B are free.
      </think>
      Plan: first scan the red blood tube, then move it and the blood culture bottle to rack B.

      Final answer:
      1. Scan the barcode of the red blood tube.
      2. Pick up the red blood tube.
      3. Place the red blood tube on slot 6 of rack B.
      4. Pick up the blood culture bottle.
      5. Place the blood culture bottle on slot 5 of rack B.
    goals: ["On(tube_3, rack_b_slot_6)", "On(culture_bottle, rack_b_slot_5)"]
