scene: eval/parser_maps/bike_workshop.xml
lists:
  - id: bike_workshop_af_01_terse
    steps: |
      1. Pick up the chain.
      2. Place it on position 6 of the workbench.
    goals: ["On(chain, bench_position_6)"]
  - id: bike_workshop_af_02_terse
    steps: |
      1. Go to the storeroom.
      2. Pick up the blue water bottle.
      3. Go to the workshop.
      4. Place it on the tray of the work stand.
    goals: ["On(bottle_blue, stand_tray)"]
  - id: bike_workshop_af_03_terse_error
    errors: true
    steps: |
      1. Pick up the lock.
      2. Place it on hook 6.
      3. Pick up the brush.
      4. Place it on hook 4.
    goals: ["On(brush, hook_4)"]
  - id: bike_workshop_af_04_terse
    steps: |
      1. Open the tool cabinet.
      2. Pick up the torque wrench.
      3. Place it on the tray of the work stand.
      4. Pick up the file.
      5. Place it on position 3 of the tool cabinet.
    goals: ["Open(tool_cabinet)", "On(torque_wrench, stand_tray)", "On(file, cabinet_position_3)"]
  - id: bike_workshop_af_05_terse_error
    errors: true
    steps: |
      1. Pick up the yellow tire lever.
      2. Place it on slot 4 of bin row 1.
      3. Pick up the derailleur.
    goals: ["On(lever_yellow, bin_14)"]
  - id: bike_workshop_af_06_terse
    steps: |
      1. Pick up the light.
      2. Place it on hook 5.
      3. Pick up the spoke wrench.
      4. Place it on bin 24.
      5. Go to the storeroom.
    goals: ["On(light, hook_5)", "On(spoke_wrench, bin_24)", "Near(storeroom)"]
  - id: bike_workshop_af_07_chatty
    steps: |
      Sure! Here's how the robot can get the repair started:

      1. Pick up the inner tube. (It's in slot 1 of bin row 2.)
      2. Place it on the tray of the work stand. (So it's ready for the mechanic.)
      3. Pick up the blue tire lever.
      4. Place it on position 6 of the workbench.

      That's everything you need to fix the flat. Good luck!
    goals: ["On(inner_tube, stand_tray)", "On(lever_blue, bench_position_6)"]
  - id: bike_workshop_af_08_chatty
    steps: |
      No problem, here's the plan:

      1. Go to the storeroom.
      2. Pick up the grease. (It's on the top shelf.)
      3. Go to the workshop.
      4. Place it on hook 3.

      Correction: step 4 should be "Place it on position 6 of the workbench."

      Let me know if you need anything else!
    goals: ["On(grease, bench_position_6)"]
  - id: bike_workshop_af_09_chatty
    steps: |
      Happy to help! There are two water bottles in the workshop, though, and I don't want to grab the wrong one.

      QUESTION: Which water bottle do you mean, the red one or the blue one?
    goals: []
  - id: bike_workshop_af_10_chatty_error
    errors: true
    steps: |
      Sure, here's what I'd do:

      1. Pick up the chain checker. (It's in slot 2 of bin row 1.)
      2. Place it on slot 4 of bin row 2.
      3. Pick up the tire lever. (The one we used last time.)

      That should do it!
    goals: ["On(chain_checker, bin_24)"]
  - id: bike_workshop_af_11_chatty_error
    errors: true
    steps: |
      Great, let's tidy up and service the bike:

      1. Pick up the bell. (From slot 3 of bin row 2.)
      2. Place it on hook 3.
      3. Lubricate the chain. (Use plenty of grease.)

      Your bike should run smoothly now!
    goals: ["On(bell, hook_3)"]
  - id: bike_workshop_af_12_chatty
    steps: |
      Of course! Here are the steps:

      1. Pick up the blue water bottle.
      2. Place it on hook 4.
      3. Go to the storeroom.

      Correction: step 1 should be "Pick up the red water bottle."

      Have a great ride!
    goals: ["On(bottle_red, hook_4)", "Near(storeroom)"]
  - id: bike_workshop_af_13_markdown
    steps: |
      ## Plan

      1. **Go to** the **storeroom**.
      2. **Open** the **spare parts box**.
      3. **Pick up** the **brake cable**.
      4. **Go to** the **workshop**.
      5. **Place** it on the **tray of the work stand**.
    goals: ["Open(parts_box)", "On(brake_cable, stand_tray)"]
  - id: bike_workshop_af_14_markdown
    steps: |
      | Step | Action |
      |------|--------|
      | 1 | Pick up the hex key set |
      | 2 | Place it on slot 4 of bin row 1 |
      | 3 | Pick up the file |
      | 4 | Place it on hook 3 |
    goals: ["On(hex_keys, bin_14)", "On(file, hook_3)"]
  - id: bike_workshop_af_15_markdown
    steps: |
      ```json
      [
        "Go to the storeroom",
        "Pick up the saddle",
        "Go to the workshop",
        "Place it on the tray of the work stand",
        "Pick up the rag",
        "Place it on position 6 of the workbench"
      ]
      ```
    goals: ["On(saddle, stand_tray)", "On(rag, bench_position_6)"]
  - id: bike_workshop_af_16_markdown_error
    errors: true
    steps: |
      # Steps

      - **1.** Open the tool cabinet.
      - **2.** Pick up the cassette tool.
        - it is on position 2 of the tool cabinet
      - **3.** Place it on hook 5.
      - **4.** Pick up the brake pads.
        - from slot 2 of bin row 2
      - **5.** Place them in the parts drawer.
    goals: ["Open(tool_cabinet)", "On(cassette_tool, hook_5)"]
  - id: bike_workshop_af_17_markdown_error
    errors: true
    steps: |
      ```
      1. Go to the storeroom.
      2. Pick up the tire.
      3. Go to the workshop.
      4. Place it on the tray of the work stand.
      5. Inflate the tire with the stand pump.
      ```
    goals: ["On(tire, stand_tray)"]
  - id: bike_workshop_af_18_drifting
    steps: |
      1. grab chain_checker -> put on [bench_position_6]
      2. take lever_blue and drop it in bin_14
    goals: ["On(chain_checker, bench_position_6)", "On(lever_blue, bin_14)"]
  - id: bike_workshop_af_19_drifting
    steps: |
      1. pick up the fiel (the grey one on the workbench)
      2. put it in the scrap bin
      3. grab the lock off hook 2 and set it down on hook 3
    goals: ["On(file, scrap_bin)", "On(lock, hook_3)"]
  - id: bike_workshop_af_20_drifting
    steps: |
      1. move the bell from slot 3 of bin row 2 to the work stand tray
      2. bring the red water bottle over to the storeroom and put it on the bottom shelf
      3. go back to the workshop
    goals: ["On(bell, stand_tray)", "On(bottle_red, bottom_shelf)", "Near(workshop)"]
  - id: bike_workshop_af_21_drifting_error
    errors: true
    steps: |
      1. take the tire levers (both of them) and put them in slot 4 of bin row 2
      2. grab the light, drop it on hook 4
    goals: ["On(light, hook_4)"]
  - id: bike_workshop_af_22_drifting_error
    errors: true
    steps: |
      1. Pick up the torque wrench
      2. Place it on hook 3
      hmm wait, the cabinet is closed. starting again:
      1. open tool cabinet
      2. take the torque wrench
      3. put it on the free hook
      4. grab the spoke wrench, put it on position 3 of the tool cabinet
    goals: ["Open(tool_cabinet)", "On(spoke_wrench, cabinet_position_3)"]
  - id: bike_workshop_af_23_drifting_error
    errors: true
    steps: |
      1. go 2 the storeroom, take the grease + drop it on the tire rack
      2. fetch the helmet
    goals: ["On(grease, tire_rack)"]
  - id: bike_workshop_af_24_reasoning
    steps: |
      <think>
      The torque wrench is in the tool cabinet, which is closed. Open it first, then move
      the wrench to the free position 6 of the workbench.
      </think>
      1. Open the tool cabinet.
      2. Pick up the torque wrench.
      3. Place it on position 6 of the workbench.
    goals: ["Open(tool_cabinet)", "On(torque_wrench, bench_position_6)"]
  - id: bike_workshop_af_25_reasoning
    steps: |
      Plan: the brush goes to the work stand so the mechanic can clean the chain; then the
      robot should bring the stand pump and keep holding it until the mechanic takes it.

      Final answer:
      1. Pick up the brush.
      2. Place it on the tray of the work stand.
      3. Pick up the stand pump.
    goals: ["On(brush, stand_tray)", "Holding(stand_pump)"]
  - id: bike_workshop_af_26_reasoning
    steps: |
      <think>
      The user says "put the tire lever away". There are two tire levers: a yellow one on
      the workbench and a blue one in slot 1 of bin row 1. I can't tell which is meant.
      </think>
      QUESTION: Which tire lever should I put away, the yellow one on the workbench or the blue one in the parts bins?
    goals: []
  - id: bike_workshop_af_27_reasoning_error
    errors: true
    steps: |
      Analysis: the saddle and the spare pedal belong in the spare parts box, which is
      closed, in the storeroom.

      Answer:
      1. Go to the storeroom.
      2. Open the spare parts box.
      3. Pick up the saddle.
      4. Place it in the spare parts box.
      5. Pick up the pedal.
    goals: ["Open(parts_box)", "On(saddle, parts_box)"]
  - id: bike_workshop_af_28_reasoning_error
    errors: true
    steps: |
      Reasoning: the brake pads must be fitted on the work stand, then the hex key set
      should hang on a free hook.

      Final answer:
      1. Pick up the brake pads.
      2. Place them on the tray of the work stand.
      3. Tighten the brake pads.
      4. Pick up the hex key set.
      5. Place it on hook 3.
    goals: ["On(brake_pads, stand_tray)", "On(hex_keys, hook_3)"]
