scene: eval/parser_maps/electronics_bench.xml
lists:
  # ---------------------------------------------------------------- terse
  - id: electronics_bench_x_01_terse
    steps: |
      1. Pick up the red wire spool.
      2. Place it on slot 5 of the left tray.
      3. Pick up the black capacitor.
      4. Place it on slot 6 of the right tray.
    goals: ["On(item_1, slot_15)", "On(item_5, slot_26)"]

  - id: electronics_bench_x_02_terse
    steps: |
      1. Pick up item 6.
      2. Place item 6 on mat position 4.
      3. Pick up item 9.
      4. Place item 9 on slot 16.
    goals: ["On(item_6, mat_position_4)", "On(item_9, slot_16)"]

  - id: electronics_bench_x_03_terse
    steps: |
      1. Open the top drawer.
      2. Pick up the bag of screws.
      3. Place it on position 4 of the assembly mat.
      4. Pick up the fuse.
      5. Place it on position 2 of the top drawer.
    goals: ["Open(top_drawer)", "On(item_13, mat_position_4)", "On(item_9, top_drawer_2)"]

  - id: electronics_bench_x_04_terse_error
    errors: true
    steps: |
      1. Pick up the capacitor.
      2. Place the capacitor on slot 15.
      3. Pick up the switch.
      4. Place it on slot 16.
    goals: ["On(item_7, slot_16)"]

  - id: electronics_bench_x_05_terse
    steps: |
      1. Pick up the pick.
      2. Place it on the test pad.
      3. Pick up the soldering iron.
    goals: ["On(item_18, test_pad)", "Holding(item_23)"]

  - id: electronics_bench_x_06_terse_error
    errors: true
    steps: |
      1. Pick up the circuit board.
      2. Place it on position 4 of the assembly mat.
      3. Solder the LED onto the circuit board.
      4. Pick up the tape.
      5. Place it in the scrap bin.
    goals: ["On(item_22, mat_position_4)", "On(item_12, scrap_bin)"]

  # ---------------------------------------------------------------- chatty
  - id: electronics_bench_x_07_chatty
    steps: |
      Sure! Here's how to get the tools ready for soldering:

      1. Pick up the flux pen. (It's on position 2 of the assembly mat.)
      2. Place it on the test pad. [there is room next to the multimeter]
      3. Pick up the tweezers. (They hang on hook 1.)
      4. Place the tweezers on position 4 of the assembly mat.

      That should make soldering a lot more comfortable. Happy building!
    goals: ["On(item_11, test_pad)", "On(item_16, mat_position_4)"]

  - id: electronics_bench_x_08_chatty
    steps: |
      Here's the plan:

      1. Pick up the black wire spool.
      2. Place it on slot 5 of the left tray.
      3. Pick up the red clip.
      4. Place it on slot 6 of the left tray.

      Correction: step 4 should be "Place it on slot 6 of the right tray", so the clip stays with the other small parts on the right.
    goals: ["On(item_2, slot_15)", "On(item_8, slot_26)"]

  - id: electronics_bench_x_09_chatty
    steps: |
      Good idea to tidy up! There are two wire spools on the left tray, a red one and a black one, so I'm not sure which one you mean.

      QUESTION: Which wire spool should I put in the storage box, the red one or the black one?
    goals: []

  - id: electronics_bench_x_10_chatty_error
    errors: true
    steps: |
      Okay, here's what I'd do:

      1. Pick up the multimeter. (It's on the test pad.)
      2. Place it on the shelf above the bench.
      3. Pick up the brush.
      4. Place the brush on slot 6 of the left tray.

      Let me know if you want the multimeter somewhere else!
    goals: ["On(item_21, slot_16)"]

  - id: electronics_bench_x_11_chatty_error
    errors: true
    steps: |
      Alright! Steps below:

      1. Open the storage box. (It's closed right now.)
      2. Pick up the heat shrink tube.
      3. Place it on position 4 of the assembly mat.
      4. Move the red one from the trays into the storage box.
      5. Pick up the fan.
      6. Place the fan on slot 5 of the left tray.

      Done! The storage box is left open so you can check its contents.
    goals: ["Open(storage_box)", "On(item_15, mat_position_4)", "On(item_10, slot_15)"]

  - id: electronics_bench_x_12_chatty
    steps: |
      No problem! Here's the sequence:

      1. Pick up the blue capacitor.
      2. Place the capacitor on slot 16.
      3. Pick up the USB cable. (from the cable tray)
      4. Place it on slot 3 of the left tray.

      All done, the cable is now with the other parts.
    goals: ["On(item_3, slot_16)", "On(item_19, slot_13)"]

  # ---------------------------------------------------------------- markdown
  - id: electronics_bench_x_13_markdown
    steps: |
      ## Prepare the board for soldering

      ### Steps
      1. **Pick up** the circuit board.
         - it is in the board holder
      2. **Place** it on **position 4 of the assembly mat**.
      3. **Pick up** the soldering iron.
         - careful, the tip may still be hot
      4. **Place** it on the **test pad**.
    goals: ["On(item_22, mat_position_4)", "On(item_23, test_pad)"]

  - id: electronics_bench_x_14_markdown
    steps: |
      | Step | Action  | Object        | Place                        |
      |------|---------|---------------|------------------------------|
      | 1    | Open    | top drawer    |                              |
      | 2    | Pick up | bag of screws |                              |
      | 3    | Place   | bag of screws | slot 5 of the left tray      |
      | 4    | Open    | bottom drawer |                              |
      | 5    | Pick up | battery       |                              |
      | 6    | Place   | battery       | position 1 of the top drawer |
    goals: ["Open(top_drawer)", "On(item_13, slot_15)", "Open(bottom_drawer)", "On(item_14, top_drawer_1)"]

  - id: electronics_bench_x_15_markdown_error
    errors: true
    steps: |
      **Steps**

      ```json
      ["Pick up the oscilloscope probe.", "Place the oscilloscope probe on the test pad.", "Pick up the LED.", "Place the LED on slot 26."]
      ```
    goals: ["On(item_6, slot_26)"]

  - id: electronics_bench_x_16_markdown
    steps: |
      Here are the steps:

      ```
      1. Pick up item 12.
      2. Place item 12 on slot 15.
      3. Pick up item 24.
      4. Place item 24 on mat position 3.
      ```
    goals: ["On(item_12, slot_15)", "On(item_24, mat_position_3)"]

  - id: electronics_bench_x_17_markdown_error
    errors: true
    steps: |
      **Task:** check the fuse

      - **Step 1:** Pick up the fuse.
      - **Step 2:** Place it on the test pad.
      - **Step 3:** Measure the fuse with the multimeter.
      - **Step 4:** Pick up the multimeter.
      - **Step 5:** Place it on slot 6 of the right tray.
    goals: ["On(item_9, test_pad)", "On(item_20, slot_26)"]

  # ---------------------------------------------------------------- drifting
  - id: electronics_bench_x_18_drifting
    steps: |
      1. grab item_10 (fan) and drop it on slot_16
      2. take the tape [item_12] -> mat_position_4
      done!
    goals: ["On(item_10, slot_16)", "On(item_12, mat_position_4)"]

  - id: electronics_bench_x_19_drifting_error
    errors: true
    steps: |
      1. pick up the swich, put it on the tray
      2. grab the wire cuter and set it down on positon 4 of the assembly mat
      3. fetch teh fuse [item_9] and drop it in the scrap bin
    goals: ["On(item_17, mat_position_4)", "On(item_9, scrap_bin)"]

  - id: electronics_bench_x_20_drifting
    steps: |
      1. Take the fan off the mat and put it in the scrap bin.
      2. Move the LED from slot 2 of the right tray to where the fan was.
      3. Then the pack of resistors: put it on slot 5 of the left tray, no, slot 6 of the left tray.
    goals: ["On(item_10, scrap_bin)", "On(item_6, mat_position_1)", "On(item_4, slot_16)"]

  - id: electronics_bench_x_21_drifting_error
    errors: true
    steps: |
      1. Pick up the desoldering pump
      Hmm, I don't see a desoldering pump on the map. Let me start over:
      1. Pick up the tweezers.
      2. Place them on slot 5 of the left tray.
      3. Pick up the hot air gun.
      4. Pick up the pick, place it on slot 6 of the left tray.
    goals: ["On(item_16, slot_15)", "On(item_18, slot_16)"]

  - id: electronics_bench_x_22_drifting
    steps: |
      1. take the usb cable off the cable tray and put it on slot 16, then grab the black capacitor and set it down on the cable tray
      2. now both wire spools go in the scrap bin: the red one first, then the black one
    goals: ["On(item_19, slot_16)", "On(item_5, cable_tray)", "On(item_1, scrap_bin)", "On(item_2, scrap_bin)"]

  - id: electronics_bench_x_23_drifting_error
    errors: true
    steps: |
      Steps:
      1. [item_23] soldering iron -> turn it on and heat it to 350 °C
      2. pick up [item_24] the solder reel, place on [mat_position_4]
      3. carry the flux pen over to slot 6 of the right tray
    goals: ["On(item_24, mat_position_4)", "On(item_11, slot_26)"]

  # ---------------------------------------------------------------- reasoning
  - id: electronics_bench_x_24_reasoning
    steps: |
      <think>
      The user wants the parts for the fan repair on the assembly mat. The fan is already on position 1 of the assembly mat. I also need the switch and the black wire spool. The only free position on the mat is position 4, so the switch goes there and the wire spool goes to the test pad next to the mat.
      </think>
      1. Pick up the switch.
      2. Place it on position 4 of the assembly mat.
      3. Pick up the black wire spool.
      4. Place it on the test pad.
    goals: ["On(item_7, mat_position_4)", "On(item_2, test_pad)"]

  - id: electronics_bench_x_25_reasoning
    steps: |
      <think>
      "Put the capacitor away." There are two capacitors: a blue one on slot 3 of the left tray and a black one on slot 1 of the right tray. "Away" could also mean the top drawer, the bottom drawer or the storage box, but the first thing to know is which capacitor is meant.
      </think>
      QUESTION: Which capacitor should I put away, the blue one or the black one?
    goals: []

  - id: electronics_bench_x_26_reasoning_error
    errors: true
    steps: |
      Reasoning: The battery is in the bottom drawer, which is closed, so it must be opened first. The user wants the battery on a tray and the brush put away in its place.

      Final answer:
      1. Open the bottom drawer.
      2. Pick up the battery.
      3. Place it on slot 1.
      4. Pick up the brush.
      5. Place the brush in the bottom drawer.
    goals: ["Open(bottom_drawer)", "On(item_21, bottom_drawer)"]

  - id: electronics_bench_x_27_reasoning
    steps: |
      Plan: Clear the soldering station. All three hooks of the tool rack are taken, so the soldering iron goes into the storage box, which has to be opened first. The solder reel goes to the free slot 6 of the right tray.

      Answer:
      1. Open the storage box.
      2. Pick up the soldering iron.
      3. Place it in the storage box.
      4. Pick up the solder reel.
      5. Place it on slot 6 of the right tray.
    goals: ["Open(storage_box)", "On(item_23, storage_box)", "On(item_24, slot_26)"]

  - id: electronics_bench_x_28_reasoning_error
    errors: true
    steps: |
      <think>
      The tweezers, the wire cutter and the pick hang on the tool rack. The user wants the wire cutter and the tweezers stored in drawers. The top drawer is closed and position 2 of it is free.
      </think>
      Final answer:
      1. Open the top drawer.
      2. Pick up the wire cutter.
      3. Place it on position 2 of the top drawer.
      4. Pick up the tweezers.
      5. Place them in the third drawer.
    goals: ["Open(top_drawer)", "On(item_17, top_drawer_2)"]
