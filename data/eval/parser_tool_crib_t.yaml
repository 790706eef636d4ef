scene: eval/parser_maps/tool_crib.xml
lists:
  - id: tool_crib_t_01_terse
    steps: |
      1. Pick up the torque wrench.
      2. Place the torque wrench on position 3 of the counter.
      3. Pick up the file.
      4. Place the file on the weighing scale.
    goals: ["On(torque_wrench, counter_position_3)", "On(file, weighing_scale)"]
  - id: tool_crib_t_02_terse
    steps: |
      1. Pick up the oil can.
      2. Place the oil can on slot 33.
      3. Pick up the screwdriver red.
      4. Place the screwdriver red on hook 4.
      5. Pick up the marker black.
      6. Place the marker black on counter position 1.
    goals: ["On(oil_can, slot_33)", "On(screwdriver_red, hook_4)", "On(marker_black, counter_position_1)"]
  - id: tool_crib_t_03_terse
    steps: |
      1. Open the cabinet.
      2. Pick up the drill.
      3. Place the drill on position 3 of the counter.
      4. Open the hand-over hatch.
      5. Pick up the box of drill bits.
      6. Place the box of drill bits in the hand-over hatch.
    goals: ["Open(cabinet)", "On(drill, counter_position_3)", "Open(hatch)", "On(drill_bits, hatch)"]
  - id: tool_crib_t_04_terse_error
    errors: true
    steps: |
      1. Pick up the blue screwdriver.
      2. Place the blue screwdriver in bin 2.
      3. Move the punch to bin 4.
      4. Pick up the level.
      5. Place the level on slot 1 of tray 1.
    goals: ["On(screwdriver_blue, bin_2)", "On(level, slot_11)"]
  - id: tool_crib_t_05_terse_error
    errors: true
    steps: |
      1. Pick up the cabinet key.
      2. Place the cabinet key on position 3 of the counter.
      3. Unlock the cabinet.
      4. Open the cabinet.
      5. Pick up the drill.
      6. Place the drill on the weighing scale.
    goals: ["On(cabinet_key, counter_position_3)", "Open(cabinet)", "On(drill, weighing_scale)"]
  - id: tool_crib_t_06_terse
    steps: |
      1. Pick up the tally counter.
      2. Place the tally counter in bin 3.
      3. Pick up the red marker.
      4. Place the red marker on position 4 of the counter.
      5. Pick up the level.
    goals: ["On(tally_counter, bin_3)", "On(marker_red, counter_position_4)", "Holding(level)"]
  - id: tool_crib_t_07_chatty
    steps: |
      Sure! Here's how to put the returned caliper back into stock:

      1. Open the hand-over hatch. (The caliper was just handed in.)
      2. Pick up the caliper.
      3. Place the caliper on slot 3 of tray 3. (It's the only free slot on that tray.)

      That's it, the caliper is back on the rack!
    goals: ["Open(hatch)", "On(caliper, slot_33)"]
  - id: tool_crib_t_08_chatty
    steps: |
      Of course! Here are the steps to lay out the safety kit:

      1. Pick up the grey work gloves.
      2. Place the grey work gloves on position 3 of the counter.
      3. Pick up the safety glasses.
      4. Place the safety glasses on position 3 of the counter.
      5. Pick up the ear defenders.
      6. Place the ear defenders on the weighing scale.

      Correction: step 4 should be "Place the safety glasses in bin 2", since position 3 of the counter is taken by the gloves at that point.

      Let me know if the kit needs anything else!
    goals: ["On(gloves_grey, counter_position_3)", "On(safety_glasses, bin_2)", "On(ear_defenders, weighing_scale)"]
  - id: tool_crib_t_09_chatty
    steps: |
      Happy to help! There are two screwdrivers in the crib, a red one on the counter and a blue one on the rack, and the request doesn't say which one to hand out.

      QUESTION: Which screwdriver should go into the hand-over hatch, the red one or the blue one?
    goals: []
  - id: tool_crib_t_10_chatty_error
    errors: true
    steps: |
      Alright, here's the plan (the arm reaches everything from its base):

      1. Pick up the saw. (on hook 1)
      2. Place the saw on position 3 of the counter.
      3. Pick up the marker. [for labelling the bins]
      4. Place the marker on the weighing scale.
      5. Pick up the brush.
      6. Place the brush on hook 1. (where the saw was)

      Done, all set for the next shift!
    goals: ["On(saw, counter_position_3)", "On(brush, hook_1)"]
  - id: tool_crib_t_11_chatty_error
    errors: true
    steps: |
      Sure thing! Here's what the arm should do:

      1. Pick up the hammer. (It should be on the pegboard.)
      2. Place the hammer on hook 4.
      3. Pick up the clamp.
      4. Place the clamp on slot 3 of tray 3.

      I hope this helps!
    goals: ["On(clamp, slot_33)"]
  - id: tool_crib_t_12_chatty
    steps: |
      No problem! Here is the sequence for putting the tools back:

      1. Pick up the punch. [from slot 2 of tray 2]
      2. Place the punch in bin 1.
      3. Pick up the file.
      4. Place the file on slot 2 of tray 2.
      5. Pick up the level.
      6. Place the level on slot 1 of tray 2.

      Correction: step 2 should be "Place the punch on the return shelf".

      Everything will be back where it belongs after that.
    goals: ["On(punch, return_shelf)", "On(file, slot_22)", "On(level, slot_21)"]
  - id: tool_crib_t_13_markdown
    steps: |
      ## Issue the torque wrench

      1. **Open** the **hand-over hatch**.
         - the hatch is closed right now
      2. **Pick up** the *torque wrench*.
         - it sits on slot 2 of tray 1
           - tray 1 is the lowest tray of the rotating rack
      3. **Place** the torque wrench **in the hand-over hatch**.
    goals: ["Open(hatch)", "On(torque_wrench, hatch)"]
  - id: tool_crib_t_14_markdown
    steps: |
      ### Plan

      | Step | Action | Object | From | To |
      |------|--------|--------|------|----|
      | 1 | Open | tool case | | |
      | 2 | Pick up | hex key set | tool case | |
      | 3 | Place | hex key set | | position 3 of the counter |
      | 4 | Pick up | wire cutter | slot 3 of tray 2 | |
      | 5 | Place | wire cutter | | tool case |
    goals: ["Open(tool_case)", "On(hex_keys, counter_position_3)", "On(wire_cutter, tool_case)"]
  - id: tool_crib_t_15_markdown
    steps: |
      Steps as a JSON array:

      ```json
      ["Pick up the orange work gloves.", "Place the orange work gloves on the return shelf.", "Pick up the brush.", "Place the brush in bin 3."]
      ```
    goals: ["On(gloves_orange, return_shelf)", "On(brush, bin_3)"]
  - id: tool_crib_t_16_markdown_error
    errors: true
    steps: |
      **Steps**

      ```
      1. Rotate the rotating rack to tray 3.
      2. Pick up the safety glasses.
      3. Place the safety glasses in bin 2.
      4. Pick up the tape measure.
      5. Place the tape measure on the weighing scale.
      ```
    goals: ["On(safety_glasses, bin_2)", "On(tape_measure, weighing_scale)"]
  - id: tool_crib_t_17_markdown_error
    errors: true
    steps: |
      ### Restock plan

      - **Step 1:** Pick up the **green oil can**.
      - **Step 2:** Place it on **hook 4**.
      - **Step 3:** Move the **clamp** to **slot 4 of tray 1**.
      - **Step 4:** Pick up the **grey work gloves**.
      - **Step 5:** Place them on **slot 2 of tray 3**.
    goals: ["On(oil_can, hook_4)", "On(gloves_grey, slot_32)"]
  - id: tool_crib_t_18_drifting
    steps: |
      1. pick_up(screwdriver_blue)
      2. place(screwdriver_blue, hook_4)
      3. pick up [tape_measure] and place on [counter_position_3]
    goals: ["On(screwdriver_blue, hook_4)", "On(tape_measure, counter_position_3)"]
  - id: tool_crib_t_19_drifting
    steps: |
      1. grab the saw off hook 1 and put it on the weighing scale
      2. take the ear defenders and the safety glasses to bin 2, one at a time: ear defenders first, then the glasses
      3. then drop the cabinet key into bin 3
    goals: ["On(saw, weighing_scale)", "On(ear_defenders, bin_2)", "On(safety_glasses, bin_2)", "On(cabinet_key, bin_3)"]
  - id: tool_crib_t_20_drifting_error
    errors: true
    steps: |
      1. fetch the red screwdriver from the counter, set it down on slot 3 of tray 3
      2. pick up the red marker, sorry, the black marker, and drop it on position 1 of the counter
      3. carry the blue thing to hook 4
    goals: ["On(screwdriver_red, slot_33)", "On(marker_black, counter_position_1)"]
  - id: tool_crib_t_21_drifting
    steps: |
      1. Open the hatch
      2. Pick up
      ok let me redo this properly:
      1. Open the hand-over hatch.
      2. Pick up the caliper.
      3. Put it on the empty hook.
      4. Take the thing on the hook next to the saw and lay it in the middle bin.
    goals: ["Open(hatch)", "On(caliper, hook_4)", "On(cabinet_key, bin_2)"]
  - id: tool_crib_t_22_drifting_error
    errors: true
    steps: |
      1. pick up the scredriver from the rack and put it in bin 1
      2. grab the yellow screwdriver and hang it on hook 4
      3. open the cabinet then take teh box of drill bits and put it on the weighing scale
    goals: ["On(screwdriver_blue, bin_1)", "Open(cabinet)", "On(drill_bits, weighing_scale)"]
  - id: tool_crib_t_23_drifting_error
    errors: true
    steps: |
      - move the level from the return shelf to slot 3 of tray 3
      - sharpen the saw
      - then the brush: return shelf -> drawer 2
      - finally put the clamp on position 3 of the counter
    goals: ["On(level, slot_33)", "On(clamp, counter_position_3)"]
  - id: tool_crib_t_24_reasoning
    steps: |
      <think>
      The user wants PPE laid out for a new worker: the orange gloves and the safety glasses. There are two pairs of work gloves, grey and orange, and the user asked for the orange ones. The only free position on the counter is position 3; the weighing scale and the bins can take things too.
      </think>
      1. Pick up the orange work gloves.
      2. Place the orange work gloves on position 3 of the counter.
      3. Pick up the safety glasses.
      4. Place the safety glasses on the weighing scale.
    goals: ["On(gloves_orange, counter_position_3)", "On(safety_glasses, weighing_scale)"]
  - id: tool_crib_t_25_reasoning
    steps: |
      Analysis: The drill must go out through the hand-over hatch. The drill is in the cabinet, which is closed, and the hatch is closed too, with the caliper still in it.
      Plan: open the cabinet, open the hatch, take the caliper out first and put it on slot 3 of tray 3, then pass the drill through the hatch.

      Final answer:
      1. Open the cabinet.
      2. Open the hand-over hatch.
      3. Pick up the caliper.
      4. Place the caliper on slot 3 of tray 3.
      5. Pick up the drill.
      6. Place the drill in the hand-over hatch.
    goals: ["Open(cabinet)", "Open(hatch)", "On(caliper, slot_33)", "On(drill, hatch)"]
  - id: tool_crib_t_26_reasoning
    steps: |
      <think>
      "Put the marker in the hatch." There are two markers: a black one in bin 1 and a red one on slot 3 of tray 1. I can't tell which one is meant.
      </think>
      QUESTION: Which marker should go in the hand-over hatch, the black one in bin 1 or the red one on tray 1?
    goals: []
  - id: tool_crib_t_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The user wants the punch and a pair of gloves set out, on the counter and on the weighing scale.

      Answer:
      1. Pick up the punch.
      2. Place the punch on position 3 of the counter.
      3. Pick up the work gloves.
      4. Place the work gloves on the weighing scale.
    goals: ["On(punch, counter_position_3)"]
  - id: tool_crib_t_28_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants the level back on the rack and the tape measure in the drawer under the counter. Slot 3 of tray 3 is free.
      </think>
      Final answer:
      1. Pick up the level.
      2. Place the level on slot 3 of tray 3.
      3. Move the tape measure to the drawer under the counter.
    goals: ["On(level, slot_33)"]
