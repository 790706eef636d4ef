scene: eval/parser_maps/greenhouse.xml
lists:
  - id: greenhouse_k_01_terse
    steps: |
      1. Go to the potting bench.
      2. Pick up the green watering can.
      3. Go to the growing table.
      4. Place the green watering can on slot 6 of the growing table.
    goals: ["On(green_can, grow_slot_6)"]

  - id: greenhouse_k_02_terse
    steps: |
      1. Go to the tool cabinet.
      2. Open the tool cabinet.
      3. Pick up the pruning shears.
      4. Go to the greenhouse.
    goals: ["Open(tool_cabinet)", "Holding(shears)", "Near(greenhouse)"]

  - id: greenhouse_k_03_terse_error
    errors: true
    steps: |
      1. Pick up the watering can.
      2. Go to the greenhouse.
      3. Place the watering can on slot 6 of the growing table.
      4. Go to the tray rack.
      5. Pick up the spray bottle.
      6. Place the spray bottle on slot 3 of layer 1.
    goals: ["On(spray_bottle, rack_slot_13)"]

  - id: greenhouse_k_04_terse
    steps: |
      1. Go to the growing table.
      2. Pick up red pot.
      3. Go to the tray rack.
      4. Place red pot on rack slot 13.
      5. Pick up black tray.
      6. Go to the potting bench.
      7. Place black tray on bench top.
    goals: ["On(red_pot, rack_slot_13)", "On(black_tray, bench_top)"]

  - id: greenhouse_k_05_terse
    steps: |
      QUESTION: Which seed tray should I bring to the potting bench: the black one on the tray rack or the green one in the propagator?
    goals: []

  - id: greenhouse_k_06_terse_error
    errors: true
    steps: |
      1. Go to the propagator.
      2. Open the propagator.
      3. Go to the growing table.
      4. Pick up the basil plant.
      5. Go to the propagator.
      6. Place the basil plant in the propagator.
      7. Go to the growing table.
      8. Pick up the mint plant.
      9. Go to the propagator.
      10. Place the mint plant in the propagator.
    goals: ["Open(propagator)", "On(basil, propagator)"]

  - id: greenhouse_k_07_chatty
    steps: |
      Of course! Let's get everything ready for watering the seedlings 🌱

      1. Go to the patio.
      2. Pick up the grey watering can (it's on the garden table).
      3. Go to the greenhouse.
      4. Place the grey watering can on slot 6 of the growing table (right next to the thermometer).
      5. Go to the tray rack.
      6. Pick up the fertilizer.
      7. Go to the potting shed.
      8. Place the fertilizer on the top of the potting bench.

      Now everything is where you need it — happy gardening!
    goals: ["On(grey_can, grow_slot_6)", "On(fertilizer, bench_top)"]

  - id: greenhouse_k_08_chatty_error
    errors: true
    steps: |
      Sure! Here's how the robot can water the tomato seedling for you:

      1. Go to the potting bench.
      2. Pick up the green watering can.
      3. Go to the growing table.
      4. Water the tomato seedling with the green watering can.
      5. Place the green watering can on slot 6 of the growing table.

      Your tomato will thank you! 🍅
    goals: ["On(green_can, grow_slot_6)"]

  - id: greenhouse_k_09_chatty
    steps: |
      Good thinking — the cover belongs with the seed trays, and the seeds should be at the bench for sowing!

      1. Go to the tray rack.
      2. Pick up the cover [it's on slot 1 of layer 2].
      3. Place the cover on slot 3 of layer 1.
      4. Pick up the packet of seeds.
      5. Go to the potting bench.
      6. Place the packet of seeds on the top of the potting bench.

      Let me know if you'd like the plant labels brought over too!
    goals: ["On(cover, rack_slot_13)", "On(seed_packet, bench_top)"]

  - id: greenhouse_k_10_chatty_error
    errors: true
    steps: |
      Happy to help! To refill the watering can and bring it inside:

      1. Go to the garden table.
      2. Pick up the grey watering can.
      3. Go to the water tap. (to fill it up)
      4. Go to the greenhouse.
      5. Place the grey watering can on slot 6 of the growing table.

      Then it's ready whenever you need it.
    goals: ["On(grey_can, grow_slot_6)"]

  - id: greenhouse_k_11_chatty
    steps: |
      Sure thing! Here's how to get the gardening gloves out to the patio for you:

      1. Go to the tool cabinet.
      2. Open the tool cabinet.
      3. Pick up the gardening gloves.
      4. Go to the garden bench.
      5. Place the gardening gloves on the garden bench.

      (The kneeling pad is already on the garden table, so you're all set.) Have fun in the garden!
    goals: ["Open(tool_cabinet)", "On(gloves, garden_bench)"]

  - id: greenhouse_k_12_markdown
    steps: |
      ## Re-potting prep on the patio

      **1. Potting soil**
      - Go to the potting bench.
      - Pick up the bag of potting soil.
      - Go to the patio.
      - Place the bag of potting soil on the garden table.

      **2. Pot**
      - Go to the growing table.
      - Pick up the blue flower pot.
      - Go to the garden table.
      - Place the blue flower pot on the garden table.
    goals: ["On(soil_bag, garden_table)", "On(blue_pot, garden_table)"]

  - id: greenhouse_k_13_markdown
    steps: |
      | Step | Action  | Object           | Destination              |
      |------|---------|------------------|--------------------------|
      | 1    | Go to   |                  | tray rack                |
      | 2    | Pick up | black seed tray  |                          |
      | 3    | Go to   |                  | potting bench            |
      | 4    | Place   | black seed tray  | top of the potting bench |
      | 5    | Go to   |                  | propagator               |
      | 6    | Open    | propagator       |                          |
      | 7    | Pick up | green seed tray  |                          |
      | 8    | Go to   |                  | tray rack                |
      | 9    | Place   | green seed tray  | slot 1 of layer 1        |
    goals: ["On(black_tray, bench_top)", "Open(propagator)", "On(green_tray, rack_slot_11)"]

  - id: greenhouse_k_14_markdown_error
    errors: true
    steps: |
      ```json
      [
        "Go to the growing table",
        "Pick up the flower pot",
        "Go to the potting shed",
        "Place the flower pot on the top of the potting bench",
        "Go to the growing table",
        "Pick up the thermometer",
        "Go to the tray rack",
        "Place the thermometer on slot 3 of layer 1"
      ]
      ```
    goals: ["On(thermometer, rack_slot_13)"]

  - id: greenhouse_k_15_markdown
    steps: |
      ```
      1. Go to the tray rack.
      2. Pick up the spray bottle.
      3. Go to the growing table.
      4. Place the spray bottle on slot 6 of the growing table.
      5. Go to the potting shed.
      ```
    goals: ["On(spray_bottle, grow_slot_6)", "Near(potting_shed)"]

  - id: greenhouse_k_16_markdown
    steps: |
      **Steps**

      | Step |
      |------|
      | Go to the garden bench |
      | Pick up the stand |
      | Go to the garden table |
      | Place the stand on the garden table |
      | Pick up the hose nozzle |
      | Go to the potting shed |
      | Place the hose nozzle on the top of the potting bench |
    goals: ["On(stand, garden_table)", "On(hose_nozzle, bench_top)"]

  - id: greenhouse_k_17_markdown_error
    errors: true
    steps: |
      ### Tidy the garden table

      1. **Go to** the garden table.
      2. **Pick up** the hose nozzle.
      3. **Go to** the tool cabinet.
      4. **Open** the tool cabinet.
      5. **Place** the hose nozzle in the tool cabinet.
      6. **Go to** the garden table.
      7. **Wipe** the garden table.
    goals: ["Open(tool_cabinet)", "On(hose_nozzle, tool_cabinet)"]

  - id: greenhouse_k_18_drifting
    steps: |
      1. go to propagator and open it
      2. go to growing table, grab tomato seedling [tomato_seedling]
      3. bring the seedling back to the propagator and drop it in
    goals: ["Open(propagator)", "On(tomato_seedling, propagator)"]

  - id: greenhouse_k_19_drifting
    steps: |
      1. go to tool cabinet, open it
      2. take the trowel and the plant labels off the potting bench and put them both in the tool cabinet
    goals: ["Open(tool_cabinet)", "On(trowel, tool_cabinet)", "On(plant_labels, tool_cabinet)"]

  - id: greenhouse_k_20_drifting_error
    errors: true
    steps: |
      1. take the kneeling pad off the garden table
      2. set it down on the garden bench
      3. then go to the table
    goals: ["On(kneeling_pad, garden_bench)"]

  - id: greenhouse_k_21_drifting_error
    errors: true
    steps: |
      1. go to tray_rack -> pick seed_packet -> go to growing_table -> place on grow_slot_6
      2. pick seed_tray_2 -> place on rack_slot_13
    goals: ["On(seed_packet, grow_slot_6)"]

  - id: greenhouse_k_22_drifting
    steps: |
      1. get the blue flower pot (blue_pot)
      2. set it down on the empty spot next to the thermometer
      3. grab red pot, move it to slot 2 of the growing table
    goals: ["On(blue_pot, grow_slot_6)", "On(red_pot, grow_slot_2)"]

  - id: greenhouse_k_23_drifting_error
    errors: true
    steps: |
      1. Go to the tray rack.
      2. Pick up the cover.
      3. Go to the growing table.
      4. Place the cover on slot 6 of the growing table.

      Oops, let me start again:

      1. go to tray rack, pick up cover
      2. go to potting bench, place cover on top of the potting bench
      3. mist the seedlings with the spray bottle
    goals: ["On(cover, bench_top)"]

  - id: greenhouse_k_24_reasoning
    steps: |
      <think>
      Sowing needs a seed tray and seeds at the potting bench. The plant labels and the trowel are already on the potting bench. The black seed tray and the packet of seeds are on the tray rack in the greenhouse; the green seed tray is shut inside the propagator, so the black one is easier to get. The robot carries one item at a time.
      </think>
      1. Go to the tray rack.
      2. Pick up the black seed tray.
      3. Go to the potting bench.
      4. Place the black seed tray on the top of the potting bench.
      5. Go to the tray rack.
      6. Pick up the packet of seeds.
      7. Go to the potting bench.
      8. Place the packet of seeds on the top of the potting bench.
    goals: ["On(black_tray, bench_top)", "On(seed_packet, bench_top)"]

  - id: greenhouse_k_25_reasoning
    steps: |
      Analysis: The basil plant has died and should go in the compost. The compost bin on the patio is already open, so no open step is needed. The basil plant is on slot 4 of the growing table. The user wants the robot back in the greenhouse afterwards.

      Final answer:
      1. Go to the growing table.
      2. Pick up the basil plant.
      3. Go to the compost bin.
      4. Place the basil plant in the compost bin.
      5. Go to the greenhouse.
    goals: ["On(basil, compost_bin)", "Near(greenhouse)"]

  - id: greenhouse_k_26_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants the pruning shears ready at the growing table for cutting back the tomato. The shears are kept in the tool cabinet in the potting shed, which is closed. Slot 6 of the growing table is free.
      </think>
      1. Go to the tool cabinet.
      2. Open the tool drawer.
      3. Pick up the pruning shears.
      4. Go to the growing table.
      5. Place the pruning shears on slot 6 of the growing table.
    goals: ["On(shears, grow_slot_6)"]

  - id: greenhouse_k_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The seed tray needs warmth to germinate, so it should go into the propagator. The propagator is closed and must be opened first. The seed tray is on the tray rack.

      Plan:
      1. Go to the propagator.
      2. Open the propagator.
      3. Go to the tray rack.
      4. Pick up the seed tray.
      5. Go to the propagator.
      6. Place the seed tray in the propagator.
    goals: ["Open(propagator)"]

  - id: greenhouse_k_28_reasoning
    steps: |
      Reasoning: Rain is coming, so everything left out on the patio goes into the potting shed. The garden table holds the grey watering can, the hose nozzle and the kneeling pad; the stand is on the garden bench. The top of the potting bench has room. One item at a time.

      Answer:
      1. Go to the garden table.
      2. Pick up the grey watering can.
      3. Go to the potting bench.
      4. Place the grey watering can on the top of the potting bench.
      5. Go to the garden table.
      6. Pick up the hose nozzle.
      7. Go to the potting bench.
      8. Place the hose nozzle on the top of the potting bench.
      9. Go to the garden table.
      10. Pick up the kneeling pad.
      11. Go to the potting bench.
      12. Place the kneeling pad on the top of the potting bench.
      13. Go to the garden bench.
      14. Pick up the stand.
      15. Go to the potting bench.
      16. Place the stand on the top of the potting bench.
    goals: ["On(grey_can, bench_top)", "On(hose_nozzle, bench_top)", "On(kneeling_pad, bench_top)", "On(stand, bench_top)"]
