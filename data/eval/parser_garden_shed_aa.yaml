scene: eval/parser_maps/garden_shed.xml
lists:
  - id: garden_shed_aa_01_terse
    steps: |
      1. Go to the tool wall.
      2. Pick up the saw.
      3. Place the saw on hook 3.
      4. Go to the potting bench.
    goals: ["On(saw, hook_3)", "Near(potting_bench)"]

  - id: garden_shed_aa_02_terse
    steps: |
      1. Go to the tool chest.
      2. Open the tool chest.
      3. Pick up the level.
      4. Go to the potting bench.
      5. Place the level on slot 4 of the potting bench.
    goals: ["Open(tool_chest)", "On(level, bench_slot_4)"]

  - id: garden_shed_aa_03_terse_error
    errors: true
    steps: |
      1. Go to the potting bench.
      2. Pick up the seed tray.
      3. Go to the greenhouse.
      4. Place the seed tray on the top layer of the rack.
      5. Go to the shed.
      6. Pick up the ball of twine.
      7. Place the ball of twine on slot 6 of the potting bench.
    goals: ["On(twine, bench_slot_6)"]

  - id: garden_shed_aa_04_terse
    steps: |
      1. Go to the seedling rack.
      2. Pick up can blue.
      3. Go to the patio.
      4. Place can blue on planter position 2.
      5. Go to the greenhouse.
    goals: ["On(can_blue, planter_position_2)", "Near(greenhouse)"]

  - id: garden_shed_aa_05_terse
    steps: |
      1. Go to the greenhouse table.
      2. Pick up the hand trowel.
      3. Go to the patio.
      4. Place the hand trowel on position 3 of the planter box.
      5. Go to the garden bench.
      6. Pick up the kneeling pad.
    goals: ["On(trowel, planter_position_3)", "Holding(kneeling_pad)"]

  - id: garden_shed_aa_06_terse_error
    errors: true
    steps: |
      1. Go to the patio.
      2. Pick up the hose.
      3. Place the hose in the wheelbarrow.
      4. Pick up the lavender.
      5. Place the lavender on position 4 of the planter box.
    goals: ["On(lavender, planter_position_4)"]

  - id: garden_shed_aa_07_chatty
    steps: |
      Sure! Here's how the robot can get the plant ready for repotting:

      1. Go to the greenhouse. (the plant is on the seedling rack)
      2. Pick up the plant. (top layer of the rack)
      3. Go to the shed.
      4. Place the plant on slot 4 of the potting bench. (next to the orange flower pot)
      5. Go to the shed shelf. [that's where the black flower pot is]

      Happy gardening!
    goals: ["On(plant, bench_slot_4)", "Near(shed_shelf)"]

  - id: garden_shed_aa_08_chatty
    steps: |
      Here's a plan to hang the file up with the other tools:

      1. Go to the tool chest.
      2. Open the tool chest.
      3. Pick up the file.
      4. Go to the tool wall.
      5. Place the file on hook 3.

      Let me know if you need anything else!

      Correction: step 5 should be "Place the file on hook 5."
    goals: ["Open(tool_chest)", "On(file, hook_5)"]

  - id: garden_shed_aa_09_chatty
    steps: |
      I'd love to help! There are two watering cans, though: a green one on the lower shelf in the
      shed and a blue one on the seedling rack in the greenhouse.

      QUESTION: Which watering can should I bring to the patio, the green one or the blue one?
    goals: []

  - id: garden_shed_aa_10_chatty_error
    errors: true
    steps: |
      No problem! The weed killer is kept in the locked cabinet, so here's the plan:

      1. Go to the upper shelf. (the cabinet key is there)
      2. Pick up the cabinet key.
      3. Go to the locked cabinet.
      4. Unlock the locked cabinet with the cabinet key. (it's locked, after all)
      5. Open the locked cabinet.
      6. Place the cabinet key on slot 2 of the cabinet. (so it doesn't get lost)
      7. Pick up the bottle of weed killer.
      8. Go to the patio.
      9. Place the bottle of weed killer in the wheelbarrow.

      Stay safe with that weed killer!
    goals: ["Open(cabinet)", "On(cabinet_key, cabinet_slot_2)", "On(weed_killer, wheelbarrow)"]

  - id: garden_shed_aa_11_chatty_error
    errors: true
    steps: |
      Alright, let's clear out the wheelbarrow!

      1. Go to the patio.
      2. Pick up the bag of mulch. (it's in the wheelbarrow)
      3. Place the bag of mulch on the compost heap. (that's where mulch usually goes)
      4. Pick up the kneeling pad.
      5. Place the kneeling pad in the wheelbarrow.

      All set, the patio is tidy now.
    goals: ["On(kneeling_pad, wheelbarrow)"]

  - id: garden_shed_aa_12_chatty
    steps: |
      Of course, here are the steps to lay out the seed packets on the potting bench:

      1. Go to the seed bin.
      2. Open the seed bin. (it's closed)
      3. Pick up the red seed packet. (the tomato seeds, I assume)
      4. Go to the potting bench.
      5. Place the red seed packet on slot 3 of the potting bench.
      6. Go to the seed bin.
      7. Pick up the green seed packet.
      8. Go to the potting bench.
      9. Place the green seed packet on slot 4 of the potting bench.

      That's it!

      Correction: step 5 should be "Place the red seed packet on slot 6 of the potting bench." (slot 3 is taken by the orange flower pot)
    goals: ["Open(seed_bin)", "On(seeds_red, bench_slot_6)", "On(seeds_green, bench_slot_4)"]

  - id: garden_shed_aa_13_markdown
    steps: |
      ## Plan: put the rake in the wheelbarrow

      **1.** Go to the **tool wall**.
      **2.** Pick up the **rake**.
      **3.** Go to the **patio**.
      **4.** Place the rake in the **wheelbarrow**.
      **5.** Go to the **greenhouse**.
    goals: ["On(rake, wheelbarrow)", "Near(greenhouse)"]

  - id: garden_shed_aa_14_markdown
    steps: |
      ### Steps

      | Step | Action  | Object              | Location                    |
      |------|---------|---------------------|-----------------------------|
      | 1    | Go to   |                     | shed shelf                  |
      | 2    | Pick up | black flower pot    | lower shelf                 |
      | 3    | Go to   |                     | potting bench               |
      | 4    | Place   | black flower pot    | slot 6 of the potting bench |
      | 5    | Pick up | bag of potting soil | slot 5 of the potting bench |
      | 6    | Place   | bag of potting soil | slot 4 of the potting bench |
    goals: ["On(pot_black, bench_slot_6)", "On(soil_bag, bench_slot_4)"]

  - id: garden_shed_aa_15_markdown
    steps: |
      Here is the plan as JSON:

      ```json
      [
        {"step": 1, "action": "go to", "target": "greenhouse table"},
        {"step": 2, "action": "pick up", "object": "spray bottle"},
        {"step": 3, "action": "go to", "target": "seedling rack"},
        {"step": 4, "action": "place", "object": "spray bottle", "target": "bottom layer of the rack"}
      ]
      ```
    goals: ["On(spray_bottle, rack_bottom)"]

  - id: garden_shed_aa_16_markdown_error
    errors: true
    steps: |
      ### Steps

      - **Gloves**
        - 1. Go to the tool wall.
        - 2. Pick up the pair of gloves.
        - 3. Place the pair of gloves on the bench.
      - **Shears**
        - 4. Pick up the pruning shears.
        - 5. Place the pruning shears on hook 5.
    goals: ["On(shears, hook_5)"]

  - id: garden_shed_aa_17_markdown_error
    errors: true
    steps: |
      ```
      1. Go to the shed shelf.
      2. Pick up the green watering can.
      3. Go to the greenhouse.
      4. Water the plant with the green watering can.
      5. Place the green watering can on the bottom layer of the rack.
      ```
    goals: ["On(can_green, rack_bottom)"]

  - id: garden_shed_aa_18_drifting
    steps: |
      1. goto tool_wall
      2. grab saw and drop it on hook_5
      3. take shears, put on hook_3
    goals: ["On(saw, hook_5)", "On(shears, hook_3)"]

  - id: garden_shed_aa_19_drifting
    steps: |
      1. go to the tool wall
      2. take the saw and put it on the empty hook between the rake and the pruning shears
      3. then grab the pair of glovs and move them to the potting bench, slot 6
    goals: ["On(saw, hook_3)", "On(gloves, bench_slot_6)"]

  - id: garden_shed_aa_20_drifting_error
    errors: true
    steps: |
      1. Go to the greenhouse, pick up the plant and carry it to the patio.
      2. Put the plant on planter position 2.
      3. fetch the sunflower from the greenhouse table
      4. go to the patio
    goals: ["On(plant, planter_position_2)", "Near(patio)"]

  - id: garden_shed_aa_21_drifting_error
    errors: true
    steps: |
      1. go to the shed
      2. take the flower pot to the greenhouse table
      3. bring the bag of mulch [mulch_bag] to the potting bench slot 4
      4. go back to the patio
    goals: ["On(mulch_bag, bench_slot_4)", "Near(patio)"]

  - id: garden_shed_aa_22_drifting
    steps: |
      1. Go to the seed bin (seed_bin)
      2. Open it
      wait, that's the wrong container, let me start again.
      1. Go to the locked cabinet (cabinet)
      2. Open the locked cabinet (cabinet)
      3. Pick up the bottle of weed killer (weed_killer)
      4. Place it on the upper shelf (upper_shelf), no, on the lower shelf (lower_shelf)
    goals: ["Open(cabinet)", "On(weed_killer, lower_shelf)"]

  - id: garden_shed_aa_23_drifting_error
    errors: true
    steps: |
      1. go to the tool chest and open it
      2. grab the file, put it on hook 3
      3. grab the level, put it on hook 5
      4. sharpen the saw
      5. go to the greenhouse
    goals: ["Open(tool_chest)", "On(file, hook_3)", "On(level, hook_5)", "Near(greenhouse)"]

  - id: garden_shed_aa_24_reasoning
    steps: |
      <think>
      The user wants to prune the lavender on the patio, so the robot should bring the pruning
      shears out there and keep holding them. The shears hang on hook 4 of the tool wall. There is
      nothing to place.
      </think>
      1. Go to the tool wall.
      2. Pick up the pruning shears.
      3. Go to the patio.
    goals: ["Holding(shears)", "Near(patio)"]

  - id: garden_shed_aa_25_reasoning
    steps: |
      Analysis: The user wants both seed trays moved to the greenhouse table. The green seed tray
      is on slot 1 and the black seed tray on slot 2 of the potting bench.
      Plan: carry them over one at a time, since the robot holds one object at a time.
      Final answer:
      1. Go to the potting bench.
      2. Pick up the green seed tray.
      3. Go to the greenhouse table.
      4. Place the green seed tray on the greenhouse table.
      5. Go to the potting bench.
      6. Pick up the black seed tray.
      7. Go to the greenhouse table.
      8. Place the black seed tray on the greenhouse table.
    goals: ["On(seed_tray_green, greenhouse_table)", "On(seed_tray_black, greenhouse_table)"]

  - id: garden_shed_aa_26_reasoning
    steps: |
      Reasoning: "Put the seed packet in the wheelbarrow." The seed bin holds two seed packets, a
      green one and a red one, and the request does not say which one is meant. I should not guess.
      Answer:
      QUESTION: Which seed packet should I put in the wheelbarrow, the green one or the red one?
    goals: []

  - id: garden_shed_aa_27_reasoning_error
    errors: true
    steps: |
      <think>
      Tools on the wall: the saw on hook 1, the rake on hook 2, the pruning shears on hook 4 and the
      pair of gloves on hook 6. Hooks 3 and 5 are free. The user wants the rake at the far end and
      the saw in the middle.
      </think>
      Final answer:
      1. Go to the tool wall.
      2. Pick up the rake.
      3. Place the rake on hook 7.
      4. Pick up the saw.
      5. Place the saw on hook 5.
    goals: ["On(saw, hook_5)"]

  - id: garden_shed_aa_28_reasoning_error
    errors: true
    steps: |
      <think>
      The trowel belongs with the seedlings, and the user also wants the bag on the potting bench.
      </think>
      Final answer:
      1. Go to the greenhouse table.
      2. Pick up the hand trowel.
      3. Go to the seedling rack.
      4. Place the hand trowel on the top layer of the rack.
      5. Pick up the bag.
      6. Go to the potting bench.
      7. Place the bag on slot 4 of the potting bench.
    goals: ["On(trowel, rack_top)"]
