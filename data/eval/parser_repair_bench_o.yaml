scene: eval/parser_maps/repair_bench.xml
lists:
  - id: repair_bench_o_01_terse
    steps: |
      1. Pick up the red screwdriver.
      2. Place the red screwdriver on position 3 of the mat.
      3. Pick up the capacitor.
      4. Place the capacitor on slot 4 of the parts tray.
    goals: ["On(red_screwdriver, mat_position_3)", "On(capacitor, tray_slot_4)"]

  - id: repair_bench_o_02_terse
    steps: |
      1. Open the bottom drawer.
      2. Pick up the flux pen.
      3. Place the flux pen on mat position 6.
      4. Pick up the battery.
      5. Place the battery on tray slot 7.
    goals: ["Open(bottom_drawer)", "On(flux_pen, mat_position_6)", "On(battery, tray_slot_7)"]

  - id: repair_bench_o_03_terse_error
    errors: true
    steps: |
      1. Pick up the soldering iron.
      2. Place the soldering iron on position 6 of the mat.
      3. Pick up the multimeter.
      4. Place the multimeter on position 3 of the mat.
      5. Pick up the sponge.
      6. Place the sponge on slot 8 of the parts tray.
    goals: ["On(soldering_iron, mat_position_6)", "On(sponge, tray_slot_8)"]

  - id: repair_bench_o_04_terse
    steps: |
      1. Pick up the pick.
      2. Place the pick on slot 4 of the parts tray.
      3. Pick up the file.
      4. Place the file on slot 4 of the lower rack.
      5. Pick up the tape.
    goals: ["On(pick, tray_slot_4)", "On(file, rack_slot_4)", "Holding(tape)"]

  - id: repair_bench_o_05_terse_error
    errors: true
    steps: |
      1. Turn on the soldering iron.
      2. Pick up the roll of solder.
      3. Place the roll of solder on position 3 of the mat.
      4. Pick up the circuit board.
      5. Place the circuit board on position 6 of the mat.
    goals: ["On(solder_roll, mat_position_3)", "On(circuit_board, mat_position_6)"]

  - id: repair_bench_o_06_terse
    steps: |
      1. Pick up the resistor.
      2. Place the resistor on slot 7 of the parts tray.
      3. Pick up the fuse.
      4. Place the fuse in the scrap bin.
      5. Pick up the resistor.
      6. Place the resistor on slot 8 of the parts tray.
    goals: ["On(fuse, scrap_bin)", "On(resistor, tray_slot_8)"]

  - id: repair_bench_o_07_chatty
    steps: |
      Sure! Here's how the robot can get the test probes ready for you:

      1. Open the top drawer. (The test probes are kept there.)
      2. Pick up the red test probe. (It's in compartment 1.)
      3. Place the red test probe on position 3 of the mat.
      4. Pick up the black test probe.
      5. Place the black test probe on position 6 of the mat. (Next to the red one.)

      Now both probes are on the mat, ready for measuring. Good luck with the repair!
    goals: ["Open(top_drawer)", "On(red_probe, mat_position_3)", "On(black_probe, mat_position_6)"]

  - id: repair_bench_o_08_chatty
    steps: |
      Happy to help! Here are the steps:

      1. Pick up the desoldering pump. (from the lower rack)
      2. Place the desoldering pump on position 3 of the mat.
      3. Pick up the soldering iron. (It's on the iron stand.)
      4. Place the soldering iron on position 3 of the mat.

      That's everything you need for desoldering.

      Correction: step 4 should be "Place the soldering iron on position 6 of the mat." because position 3 of the mat is already taken by the pump.
    goals: ["On(desoldering_pump, mat_position_3)", "On(soldering_iron, mat_position_6)"]

  - id: repair_bench_o_09_chatty
    steps: |
      Sure, I can hand you a screwdriver, but there are two of them on the bench: a red one on the mat and a yellow one on the lower rack.

      QUESTION: Which screwdriver do you want, the red one or the yellow one?
    goals: []

  - id: repair_bench_o_10_chatty_error
    errors: true
    steps: |
      Of course! To get ready for rewiring the board:

      1. Pick up the circuit board. (It's on position 1 of the mat.)
      2. Place the circuit board on position 3 of the mat.
      3. Pick up the wire spool. (from the upper rack)

      That's it, the robot will hold the wire ready for you!
    goals: ["On(circuit_board, mat_position_3)"]

  - id: repair_bench_o_11_chatty_error
    errors: true
    steps: |
      No problem! Here's the plan:

      1. Pick up the yellow screwdriver. (It's on slot 1 of the lower rack.)
      2. Place the yellow screwdriver on the pegboard. (That's where tools belong.)
      3. Pick up the brush.
      4. Place the brush on slot 1 of the lower rack. (That slot is free now.)

      Let me know if anything else needs tidying!
    goals: ["On(brush, rack_slot_1)"]

  - id: repair_bench_o_12_chatty
    steps: |
      Sure! Here you go:

      1. Pick up the red wire spool.
      2. Place it on slot 4 of the lower rack. (It's the only free slot there.)
      3. Open the parts bin. (The screws are stored inside.)
      4. Pick up the box of screws.
      5. Place the box of screws on position 3 of the mat.

      Hope this helps!

      Correction: step 1 should be "Pick up the black wire spool." The red one is still needed on the upper rack.
    goals: ["On(black_wire_spool, rack_slot_4)", "Open(parts_bin)", "On(screw_box, mat_position_3)"]

  - id: repair_bench_o_13_markdown
    steps: |
      ## Prepare the soldering station

      1. **Pick up** the sponge.
         - It sits in the sponge holder.
      2. **Place** the sponge on **slot 8 of the parts tray**.
      3. **Pick up** the *soldering iron*.
      4. **Place** the soldering iron on **position 6 of the mat**.
         - The iron stand is now free.
    goals: ["On(sponge, tray_slot_8)", "On(soldering_iron, mat_position_6)"]

  - id: repair_bench_o_14_markdown
    steps: |
      ### Steps

      | Step | Action |
      |------|--------|
      | 1 | Open the bottom drawer |
      | 2 | Pick up the red screwdriver |
      | 3 | Place the red screwdriver in the bottom drawer |
      | 4 | Pick up the magnifying glass |
      | 5 | Place the magnifying glass on the upper rack |
    goals: ["Open(bottom_drawer)", "On(red_screwdriver, bottom_drawer)", "On(magnifier, upper_rack)"]

  - id: repair_bench_o_15_markdown
    steps: |
      ### Steps (JSON)

      ```json
      [
        "Pick up the switch.",
        "Place the switch on slot 7 of the parts tray.",
        "Pick up the plug.",
        "Place the plug on slot 8 of the parts tray."
      ]
      ```
    goals: ["On(switch, tray_slot_7)", "On(plug, tray_slot_8)"]

  - id: repair_bench_o_16_markdown_error
    errors: true
    steps: |
      **Plan**

      - **1.** Pick up the magnifying glass.
      - **2.** Place the magnifying glass on slot 4.
      - **3.** Pick up the pick.
      - **4.** Place the pick on position 3 of the mat.
    goals: ["On(pick, mat_position_3)"]

  - id: repair_bench_o_17_markdown_error
    errors: true
    steps: |
      Here are the steps:

      ```
      1. Pick up the file.
      2. File the edges of the circuit board.
      3. Place the file on slot 4 of the lower rack.
      4. Pick up the tape.
      5. Place the tape on position 6 of the mat.
      ```
    goals: ["On(file, rack_slot_4)", "On(tape, mat_position_6)"]

  - id: repair_bench_o_18_drifting
    steps: |
      1. open top_drawer
      2. grab [black_probe] and put it in [drawer_compartment_3]
      3. take the switch, drop it at tray_slot_4
      4. fetch solder_roll -> mat_position_3
    goals: ["Open(top_drawer)", "On(black_probe, drawer_compartment_3)", "On(switch, tray_slot_4)", "On(solder_roll, mat_position_3)"]

  - id: repair_bench_o_19_drifting
    steps: |
      1. move the yelow screwdriver from the lower rack to the mat, position 3 - no wait, position 6
      2. then the capacitor: move it to the empty slot right after it in the parts tray (slot 4)
      3. carry the magnifing glass over to the upper rack
    goals: ["On(yellow_screwdriver, mat_position_6)", "On(capacitor, tray_slot_4)", "On(magnifier, upper_rack)"]

  - id: repair_bench_o_20_drifting_error
    errors: true
    steps: |
      1. pick up the black one from the mat and put it on the upper rack
      2. grab the screwdriver and drop it into the scrap bin
      3. take the sponge, set it down on position 5 of the mat (free now)
    goals: ["On(magnifier, upper_rack)", "On(sponge, mat_position_5)"]

  - id: repair_bench_o_21_drifting
    steps: |
      1. Pick up the brush
      2. Place the brush on position 3 of the mat
      Actually, let me redo this, I forgot the bin is closed.
      1. open the parts bin
      2. pick up the brush
      3. place the brush in the parts bin
      4. pick up the pick, put it on position 3 of the mat
    goals: ["Open(parts_bin)", "On(brush, parts_bin)", "On(pick, mat_position_3)"]

  - id: repair_bench_o_22_drifting_error
    errors: true
    steps: |
      ok!!
      1. open bottom drawer n grab the battery
      2. put battery on the charger
      3. grab the hot glue gun and stick the wire to the board
      4. take the fuse and drop it on slot 8 of the parts tray
    goals: ["Open(bottom_drawer)", "On(fuse, tray_slot_8)"]

  - id: repair_bench_o_23_drifting_error
    errors: true
    steps: |
      step 1 - plug the plug into the power strip
      step 2 - pick up the plug and move it to the upper rack
      step 3 - take the tape and put it on slot 7 of the parts tray
      step 4 - pick up the iron and set it on position 3 of the mat
    goals: ["On(plug, upper_rack)", "On(tape, tray_slot_7)", "On(soldering_iron, mat_position_3)"]

  - id: repair_bench_o_24_reasoning
    steps: |
      <think>
      The user wants the circuit board moved off the mat into the parts tray, with the red wire
      spool next to it. Free tray slots are 4, 7 and 8. Slots 7 and 8 are next to each other.
      </think>
      1. Pick up the circuit board.
      2. Place the circuit board on slot 7 of the parts tray.
      3. Pick up the red wire spool.
      4. Place the red wire spool on slot 8 of the parts tray.
    goals: ["On(circuit_board, tray_slot_7)", "On(red_wire_spool, tray_slot_8)"]

  - id: repair_bench_o_25_reasoning
    steps: |
      Analysis: The test probes are in the top drawer, which is closed. The user wants the red
      test probe on the mat and the pick stored away in the drawer.
      Plan: Open the top drawer, move the red test probe to the mat, then put the pick into the
      compartment the probe leaves free.
      Final answer:
      1. Open the top drawer.
      2. Pick up the red test probe.
      3. Place the red test probe on position 6 of the mat.
      4. Pick up the pick.
      5. Place the pick in compartment 1 of the top drawer.
    goals: ["Open(top_drawer)", "On(red_probe, mat_position_6)", "On(pick, drawer_compartment_1)"]

  - id: repair_bench_o_26_reasoning
    steps: |
      <think>
      The user asks me to "put the probe away". There are two test probes, a red one and a black
      one, both in the top drawer. I can't tell which one is meant.
      </think>
      QUESTION: Which test probe should I put away, the red one or the black one?
    goals: []

  - id: repair_bench_o_27_reasoning_error
    errors: true
    steps: |
      Reasoning: Small parts belong in the top drawer. Its compartments hold the probes, but
      there is room for the resistor and the fuse.
      Answer:
      1. Open the top drawer.
      2. Pick up the resistor.
      3. Place the resistor in compartment 4 of the top drawer.
      4. Pick up the fuse.
      5. Place the fuse in compartment 3 of the top drawer.
    goals: ["Open(top_drawer)", "On(fuse, drawer_compartment_3)"]

  - id: repair_bench_o_28_reasoning_error
    errors: true
    steps: |
      <think>
      The iron tip should be cleaned before it goes back on its stand, and the black wire spool
      is needed on the mat for the next repair.
      </think>
      Final answer:
      1. Pick up the soldering iron.
      2. Wipe the tip of the soldering iron on the sponge.
      3. Place the soldering iron on the iron stand.
      4. Pick up the black wire spool.
      5. Place the black wire spool on position 3 of the mat.
    goals: ["On(soldering_iron, iron_stand)", "On(black_wire_spool, mat_position_3)"]
