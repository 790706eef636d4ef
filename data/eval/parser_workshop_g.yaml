scene: eval/parser_maps/workshop.xml
lists:
  - id: workshop_g_01_terse
    steps: |
      1. Go to the trolley.
      2. Pick up the glue gun.
      3. Go to the workbench.
      4. Place it on bin 4.
    goals: ["On(glue_gun, bin_4)"]

  - id: workshop_g_02_chatty
    steps: |
      Sure! The tape measure is on the workbench and you want it on the rack in the storeroom.

      1. Go to the workbench.
      2. Pick up the tape measure. (It's in bin 3.)
      3. Go to the storeroom.
      4. Place the tape measure on slot 3 of shelf 1.

      That's it - the tape measure will be on the bottom shelf of the rack.
    goals: ["On(tape_measure, shelf_1_slot_3)"]

  - id: workshop_g_03_markdown
    steps: |
      | Step | Action |
      |------|--------|
      | 1 | Go to the tool cabinet |
      | 2 | Open the tool cabinet |
      | 3 | Pick up the cordless drill |
      | 4 | Go to the workbench |
      | 5 | Place the cordless drill on bin 4 |
    goals: ["Open(tool_cabinet)", "On(cordless_drill, bin_4)"]

  - id: workshop_g_04_drifting
    steps: |
      <think>There are two screwdrivers: the red one on the trolley and the yellow one inside the closed tool cabinet. The user asked for the red screwdriver to be put away in the tool cabinet, so the cabinet has to be opened first.</think>
      1. Go to the tool cabinet and open it.
      2. Go to the trolley; grab the red screwdriver.
      3. Go back to the tool cabinet, then put the screwdriver in the cabinet.
    goals: ["Open(tool_cabinet)", "On(screwdriver_red, tool_cabinet)"]

  - id: workshop_g_05_terse_error
    steps: |
      1. Go to the trolley.
      2. Pick up the pen.
      3. Go to the workbench.
      4. Place it on bin 4.
      5. Pick up the cup.
    goals: ["On(pen, bin_4)"]
    errors: true

  - id: workshop_g_06_chatty
    steps: |
      Happy to help! Here's how the robot can bring you the safety goggles:

      1. Go to the storeroom.
      2. Pick up the safety goggles from slot 3 of shelf 3, please.
      3. Go to the workshop.
      4. Place them on top of the trolley for me.

      Stay safe!
    goals: ["On(safety_goggles, trolley_top)"]

  - id: workshop_g_07_markdown
    steps: |
      **Steps:**

      ```json
      ["Go to the storeroom", "Pick up the spirit level", "Place the spirit level on slot 2 of shelf 2", "Pick up the wood glue", "Place the wood glue on slot 1 of shelf 3"]
      ```
    goals: ["On(spirit_level, shelf_2_slot_2)", "On(wood_glue, shelf_3_slot_1)"]

  - id: workshop_g_08_drifting
    steps: |
      1. Go to the workbench.
      2. Grab the box of screws (screws_box) and put it on bin 3.

      Wait - bin 3 is taken by the tape measure. Instead:

      1. Go to the workbench.
      2. Pick up the box of screws.
      3. Place it on bin 4.
    goals: ["On(screws_box, bin_4)"]

  - id: workshop_g_09_terse_error
    steps: |
      1. Go to the storeroom.
      2. Open the storage chest.
      3. Pick up the extension cord.
      4. Go to the workshop.
      5. Place it on the workbench.
      6. Plug in the extension cord.
    goals: ["Open(storage_chest)", "On(extension_cord, workbench)"]
    errors: true

  - id: workshop_g_10_chatty_error
    steps: |
      Sure - let me get the paintbrush and the red screwdriver for you.

      1. Go to the storeroom.
      2. Pick up the paintbrush. (Should be on the rack.)
      3. Go to the workshop.
      4. Place it on top of the trolley.
      5. Pick up the red screwdriver.
      6. Go to the workbench.
      7. Place it on bin 4.

      I hope this helps!
    goals: ["On(screwdriver_red, bin_4)"]
    errors: true

  - id: workshop_g_11_markdown
    steps: |
      ## Plan

      - **Go to** the storeroom.
      - **Pick up** the grey bag.
      - **Place** it on the third slot of the first shelf.
      - **Pick up** the blue bag.
      - **Place** it on the first slot of the top shelf.
    goals: ["On(bag_grey, shelf_1_slot_3)", "On(bag_blue, shelf_3_slot_1)"]

  - id: workshop_g_12_drifting_error
    steps: |
      Plan: tidy the trolley.
      1. Go to the trolley; take the red screwdriver (screwdriver_red) and carry it to the workbench.
      2. Then move the pen from the top of the trolley to bin 4.
      3. Then sweep the workbench.
    goals: ["On(screwdriver_red, workbench)", "On(pen, bin_4)"]
    errors: true

  - id: workshop_g_13_terse
    steps: |
      1. Go to the storeroom.
      2. Pick up the blue bag and the grey bag.
      3. Go to the workshop.
      4. Place both on the workbench.
    goals: ["On(bag_blue, workbench)", "On(bag_grey, workbench)"]

  - id: workshop_g_14_chatty_error
    steps: |
      Sure! Here's the plan:

      1. Go to the workbench.
      2. Pick up the tape measure.
      3. Place it on bin 4. (Bin 4 is the free one.)
      4. Bring the screwdriver to bin 3. (Bin 3 is free now.)

      All set!
    goals: ["On(tape_measure, bin_4)"]
    errors: true

  - id: workshop_g_15_markdown_error
    steps: |
      ### Steps

      1. **Go to** the trolley.
      2. **Pick up** the nail.
      3. **Go to** the workbench.
      4. **Place** the nail on bin 4.
      5. **Hammer** the nail into the workbench.
    goals: ["On(nail, bin_4)"]
    errors: true

  - id: workshop_g_16_drifting
    steps: |
      1. Head to the tool cabinet and open it.
      2. Grab the yellow screwdriver (screwdriver_yellow).
      3. Go to the workbench.
      4. Drop the screwdriver off at bin 4.
    goals: ["Open(tool_cabinet)", "On(screwdriver_yellow, bin_4)"]

  - id: workshop_g_17_terse
    steps: |
      1. Go to the storeroom.
      2. Pick up the green cup.
      3. Go to the workshop.
      4. Place it on top of the trolley.
      5. Pick up the white cup.
      6. Go to the storeroom.
      7. Place it on slot 2 of shelf 3.
    goals: ["On(cup_green, trolley_top)", "On(cup_white, shelf_3_slot_2)"]

  - id: workshop_g_18_chatty
    steps: |
      Here's how to get the hammer out to you:

      1. Go to the storeroom.
      2. Open the storage chest. (It is closed.)
      3. Pick up the hammer.
      4. Go to the workshop.
      5. Place the hammer on top of the trolley.
      6. Go to the workbench.

      The robot ends up waiting at the workbench.
    goals: ["Open(storage_chest)", "On(hammer, trolley_top)", "Near(workbench)"]

  - id: workshop_g_19_markdown
    steps: |
      **Step 1:** Go to the workbench.
      **Step 2:** Pick up the box of nails.
      **Step 3:** Go to the storeroom.
      **Step 4:** Place the box of nails on slot 3 of shelf 1.
      **Step 5:** Open the storage chest.
    goals: ["On(nails_box, shelf_1_slot_3)", "Open(storage_chest)"]

  - id: workshop_g_20_drifting_error
    steps: |
      Reasoning: the user wants the spirit level hung on the pegboard and a cup on the workbench.
      1. Go to the storeroom.
      2. Carry the spirit level (spirit_level) from slot 3 of shelf 2 to the pegboard.
      3. Go to the trolley, grab the white cup, then go to the workbench and set it down on bin 4.
    goals: ["On(cup_white, bin_4)"]
    errors: true

  - id: workshop_g_21_terse_error
    steps: |
      1. Go to the storeroom.
      2. Open the storage chest.
      3. Pick up the extension cord.
      4. Place it on slot 2 of shelf 2.
      5. Pick up the bag.
    goals: ["Open(storage_chest)", "On(extension_cord, shelf_2_slot_2)"]
    errors: true

  - id: workshop_g_22_chatty
    steps: |
      Sure thing! I'll clear the two boxes off the workbench onto the rack.

      1. Go to the workbench.
      2. Pick up the box of nails. [bin 1]
      3. Go to the storeroom.
      4. Place the box of nails on slot 3 of shelf 1. [bottom shelf, free]
      5. Go to the workbench.
      6. Pick up the box of screws. [bin 2]
      7. Go to the storeroom.
      8. Place the box of screws on slot 2 of shelf 2. [middle shelf, free]

      Both boxes are now on the rack.
    goals: ["On(nails_box, shelf_1_slot_3)", "On(screws_box, shelf_2_slot_2)"]

  - id: workshop_g_23_markdown_error
    steps: |
      | # | Step |
      |---|------|
      | 1 | Go to the tool cabinet |
      | 2 | Open the tool cabinet |
      | 3 | Pick up the cordless drill |
      | 4 | Go to the workbench |
      | 5 | Place the cordless drill on the workbench |
      | 6 | Charge the cordless drill |
    goals: ["Open(tool_cabinet)", "On(cordless_drill, workbench)"]
    errors: true

  - id: workshop_g_24_drifting
    steps: |
      Plan: put the orange things on the rack.
      1. Go to the storeroom and open the storage chest.
      2. Take the extension cord out and put it on slot 1 of shelf 3.
      Actually, slot 1 of shelf 3 is better kept free. Correction: step 2 should be: take the extension cord and put it on slot 2 of shelf 2.
      3. Then grab the safety goggles and set them down on slot 3 of shelf 1.
    goals: ["Open(storage_chest)", "On(extension_cord, shelf_2_slot_2)", "On(safety_goggles, shelf_1_slot_3)"]

  - id: workshop_g_25_terse_error
    steps: |
      1. Go to the workbench.
      2. Pick up the tape measure.
      3. Go to the trolley.
      4. Place it on top of the trolley.
      5. Go to the drawer.
    goals: ["On(tape_measure, trolley_top)"]
    errors: true

  - id: workshop_g_26_chatty
    steps: |
      Let's organize the rack!

      1. Go to the storeroom.
      2. Pick up the green cup from the second slot of the top shelf.
      3. Place it on the first slot of the top shelf. (Just one slot over.)
      4. Pick up the spirit level from the third slot of the second shelf.
      5. Place it on the second slot of the second shelf.

      Everything's tidy now.
    goals: ["On(cup_green, shelf_3_slot_1)", "On(spirit_level, shelf_2_slot_2)"]

  - id: workshop_g_27_markdown
    steps: |
      **Plan:**

      ```
      1. Go to the storeroom.
      2. Pick up the brown box.
      3. Go to the workshop.
      4. Place it on top of the trolley.
      ```
    goals: ["On(box, trolley_top)"]

  - id: workshop_g_28_drifting
    steps: |
      <think>The glue gun, the pen and the nail are on the trolley and should go into the tool cabinet. The cabinet is closed, so open it first.</think>
      1. Go to the tool cabinet and open it.
      2. Go to the trolley and grab the glue gun, the pen and the nail.
      3. Bring all of them to the tool cabinet and deposit them inside.
    goals: ["Open(tool_cabinet)", "On(glue_gun, tool_cabinet)", "On(pen, tool_cabinet)", "On(nail, tool_cabinet)"]
