scene: eval/parser_maps/science_lab.xml
lists:
  # ---------------- terse ----------------
  - id: science_lab_z_01_terse
    steps: |
      1. Pick up the red test tube.
      2. Place it on slot 3 of the test tube rack.
    goals: ["On(tube_1, rack_slot_3)"]
  - id: science_lab_z_02_terse
    steps: |
      1. Pick up tube 2.
      2. Place tube 2 on rack slot 6.
      3. Pick up beaker 1.
      4. Place beaker 1 on tray position 4.
    goals: ["On(tube_2, rack_slot_6)", "On(beaker_1, tray_position_4)"]
  - id: science_lab_z_03_terse_error
    errors: true
    steps: |
      1. Pick up the microscope.
      2. Place it on the bench mat.
      3. Pick up the funnel.
      4. Place it on position 4 of the beaker tray.
    goals: ["On(funnel, tray_position_4)"]
  - id: science_lab_z_04_terse
    steps: |
      1. Open the top drawer.
      2. Pick up the brush.
      3. Place the brush on the bench mat.
      4. Pick up the spatula.
    goals: ["Open(drawer_top)", "On(brush, bench_mat)", "Holding(spatula)"]
  - id: science_lab_z_05_terse_error
    errors: true
    steps: |
      1. Pick up the thermometer.
      2. Place it in the sink.
      3. Turn on the hot plate.
      4. Pick up the conical flask.
      5. Place it on the hot plate.
    goals: ["On(thermometer, sink)", "On(flask, hot_plate)"]
  - id: science_lab_z_06_terse
    steps: |
      1. Pick up the scoop.
      2. Place the scoop on position 4 of shelf 1.
      3. Pick up the water bottle.
      4. Place the water bottle in the water bath.
    goals: ["On(scoop, position_14)", "On(water_bottle, water_bath)"]

  # ---------------- chatty ----------------
  - id: science_lab_z_07_chatty
    steps: |
      Sure! Here is how the robot can get the bench ready for the experiment:

      1. Open the fume cupboard. (The petri dish and the bunsen burner are kept inside.)
      2. Pick up the petri dish.
      3. Place it on the bench mat. (Keep it away from the edge.)
      4. Pick up the safety goggles.
      5. Place them on the bench mat.

      Good luck with the experiment!
    goals: ["Open(fume_cupboard)", "On(petri_dish, bench_mat)", "On(goggles, bench_mat)"]
  - id: science_lab_z_08_chatty
    steps: |
      Here are the steps:

      1. Pick up the green test tube.
      2. Place it on slot 6 of the test tube rack.
      3. Pick up the yellow test tube.
      4. Place it on slot 6 of the test tube rack.

      Correction: step 4 should be "Place it on slot 3 of the test tube rack", since slot 6 is already taken by the green test tube at that point.
    goals: ["On(tube_3, rack_slot_6)", "On(tube_4, rack_slot_3)"]
  - id: science_lab_z_09_chatty_error
    errors: true
    steps: |
      Happy to help with that! Here's the plan:

      1. Pick up the brown bottle. (It's on shelf 1.)
      2. Place it on position 4 of shelf 1.
      3. Pick up the funnel.
      4. Place it on position 3 of shelf 2.

      That's everything - the reagent shelf is now in order.
    goals: ["On(funnel, position_23)"]
  - id: science_lab_z_10_chatty_error
    errors: true
    steps: |
      Okay! To sort the tools:

      1. Open the bottom drawer.
      2. Pick up the clamp. (It's lying in the bottom drawer.)
      3. Place it in the middle drawer.
      4. Pick up the tape.
      5. Place it on the bench mat.

      All done!
    goals: ["Open(drawer_bottom)", "On(tape, bench_mat)"]
  - id: science_lab_z_11_chatty
    steps: |
      I'd love to help, but there are four test tubes in the rack (red, blue, green and yellow), so I can't tell which one you mean.

      QUESTION: Which test tube should go into the water bath?
    goals: []
  - id: science_lab_z_12_chatty
    steps: |
      Of course! Here's the plan to clear the bench mat:

      1. Pick up the pipette. (It's on the bench mat.)
      2. Place it in the glass waste bin.
      3. Pick up the measuring cylinder.
      4. Place it in the sink. (It needs washing.)

      Correction: step 2 should be "Place it on position 4 of the beaker tray" - the pipette is reused, not thrown away.
    goals: ["On(pipette, tray_position_4)", "On(measuring_cylinder, sink)"]

  # ---------------- markdown ----------------
  - id: science_lab_z_13_markdown
    steps: |
      ## Steps

      1. **Open** the *bottom drawer*.
      2. **Pick up** the **clamp**.
      3. **Place** the clamp on **position 3 of shelf 2**.
    goals: ["Open(drawer_bottom)", "On(clamp, position_23)"]
  - id: science_lab_z_14_markdown
    steps: |
      ### Heating set-up

      | Step | Instruction |
      |------|-------------|
      | 1 | Pick up the blue beaker. |
      | 2 | Place it on the hot plate. |
      | 3 | Pick up the thermometer. |
      | 4 | Place it on position 4 of the beaker tray. |
    goals: ["On(beaker_2, hot_plate)", "On(thermometer, tray_position_4)"]
  - id: science_lab_z_15_markdown_error
    errors: true
    steps: |
      ```json
      [
        {"step": 1, "action": "open", "target": "top drawer"},
        {"step": 2, "action": "pick up", "object": "rubber stopper"},
        {"step": 3, "action": "place", "target": "bench mat"},
        {"step": 4, "action": "pick up", "object": "bottle of ethanol"},
        {"step": 5, "action": "place", "target": "position 4 of the reagent shelf"}
      ]
      ```
    goals: ["Open(drawer_top)", "On(stopper, bench_mat)"]
  - id: science_lab_z_16_markdown_error
    errors: true
    steps: |
      ### Clean-up plan

      - **Glassware**
        1. Pick up the conical flask.
        2. Rinse the conical flask.
        3. Place it on position 4 of the beaker tray.
      - **Tools**
        4. Pick up the scoop.
        5. Place it on position 4 of shelf 2.
    goals: ["On(flask, tray_position_4)", "On(scoop, position_24)"]
  - id: science_lab_z_17_markdown
    steps: |
      **Plan:**

      ```
      1. Open the fume cupboard.
      2. Pick up the conical flask.
      3. Place it on position 3 of the fume cupboard.
      4. Pick up the bottle of iodine.
      5. Place it on position 4 of the beaker tray.
      ```
    goals: ["Open(fume_cupboard)", "On(flask, fume_position_3)", "On(iodine, tray_position_4)"]

  # ---------------- drifting ----------------
  - id: science_lab_z_18_drifting
    steps: |
      1. pick_up(tube_3)
      2. place(tube_3, rack_slot_3)
      3. pick up [goggles]
      4. put [goggles] on [bench_mat]
    goals: ["On(tube_3, rack_slot_3)", "On(goggles, bench_mat)"]
  - id: science_lab_z_19_drifting
    steps: |
      1. open the top drawer and grab the rubber stopper
      2. drop it on the bench mat
      3. then fetch the red beaker and set it down on the hot plate
    goals: ["Open(drawer_top)", "On(stopper, bench_mat)", "On(beaker_1, hot_plate)"]
  - id: science_lab_z_20_drifting_error
    errors: true
    steps: |
      1. pick up the meausring cylinder
      2. put it in the sink
      3. pick up the green beakr
      4. put it on the hot plate
    goals: ["On(measuring_cylinder, sink)"]
  - id: science_lab_z_21_drifting_error
    errors: true
    steps: |
      1. Move the bottle of iodine from shelf 1 to position 4 of shelf 2.
      2. Take the test tube to the water bath.
      3. Bring the funnel over to the sink.
    goals: ["On(iodine, position_24)", "On(funnel, sink)"]
  - id: science_lab_z_22_drifting
    steps: |
      Sure
      1. Pick up the yellow test tube
      2. Place it on slot 6 of the rack

      wait, I'll redo this properly:

      1. Pick up the yellow test tube.
      2. Place it on slot 3 of the test tube rack - no, slot 6 of the test tube rack.
      3. Pick up the flask next to the blue beaker.
      4. Place it on the last position of the beaker tray.
    goals: ["On(tube_4, rack_slot_6)", "On(flask, tray_position_4)"]
  - id: science_lab_z_23_drifting_error
    errors: true
    steps: |
      1. open the fume cupboard 2. light the bunsen burner 3. grab the petri dish and put it on the bench mat 4. take the water bottle, drop it on position 3 of the fume cupboard
    goals: ["Open(fume_cupboard)", "On(petri_dish, bench_mat)", "On(water_bottle, fume_position_3)"]

  # ---------------- reasoning ----------------
  - id: science_lab_z_24_reasoning
    steps: |
      <think>
      The user wants the red beaker and the thermometer on the bench mat for the heating experiment. The red beaker is on position 1 of the beaker tray; the thermometer is in the water bath, which is open.
      </think>
      1. Pick up the red beaker.
      2. Place it on the bench mat.
      3. Pick up the thermometer.
      4. Place it on the bench mat.
    goals: ["On(beaker_1, bench_mat)", "On(thermometer, bench_mat)"]
  - id: science_lab_z_25_reasoning
    steps: |
      Analysis: The tape and the clamp are in the bottom drawer, which is closed. The user wants the tape on the reagent shelf and the clamp ready in the gripper.
      Plan: open the bottom drawer, put the tape on the free position 4 of shelf 1, then pick up the clamp and keep it.

      Final answer:
      1. Open the bottom drawer.
      2. Pick up the tape.
      3. Place the tape on position 4 of shelf 1.
      4. Pick up the clamp.
    goals: ["Open(drawer_bottom)", "On(tape, position_14)", "Holding(clamp)"]
  - id: science_lab_z_26_reasoning_error
    errors: true
    steps: |
      Reasoning: The blue and the green test tube should both go back into the rack. Slot 3 is free; I will use slot 7 for the other one.

      Answer:
      1. Pick up the blue test tube.
      2. Place it on slot 7 of the test tube rack.
      3. Pick up the green test tube.
      4. Place it on slot 3 of the test tube rack.
    goals: ["On(tube_3, rack_slot_3)"]
  - id: science_lab_z_27_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants the solution in the red beaker stirred. There is no stirring rod, but the spatula in the top drawer will do. The drawer is closed, so it must be opened first.
      </think>
      Final answer:
      1. Open the top drawer.
      2. Pick up the spatula.
      3. Stir the red beaker with the spatula.
      4. Place the spatula on the bench mat.
    goals: ["Open(drawer_top)", "On(spatula, bench_mat)"]
  - id: science_lab_z_28_reasoning
    steps: |
      <think>
      "Put the bottle away." There are three bottles: the water bottle on the bench mat, the bottle of ethanol and the bottle of iodine on shelf 1. I can't tell which one is meant.
      </think>
      Answer:
      QUESTION: Which bottle should I put away: the water bottle, the bottle of ethanol or the bottle of iodine?
    goals: []
