# Sealed parser evaluation set H, lab bench scene (new map, fixed arm).
# Written from the outside: only the scene maps, the system prompt and the map docs were read.
scene: eval/parser_maps/lab_bench.xml
lists:
  - id: lab_h_01_terse
    steps: |
      1. Open the incubator.
      2. Pick up the red petri dish.
      3. Place the red petri dish on position 2 of the incubator.
    goals: ["Open(incubator)", "On(dish_red, incubator_slot_2)"]

  - id: lab_h_02_chatty
    steps: |
      Sure! The scale currently has a box sitting on it, so we'll move that out of the way first.

      1. Pick up the box. (It's on the scale.)
      2. Place the box on the work mat. [There's free space next to the petri dish.]
      3. Pick up the flask.
      4. Place the flask on the scale.

      The flask is now on the scale and ready to be weighed. Let me know if you need anything else!
    goals: ["On(box, work_mat)", "On(flask, scale)"]

  - id: lab_h_03_markdown
    steps: |
      ### Steps

      | Step | Action |
      |------|--------|
      | 1 | Pick up the green test tube |
      | 2 | Place the green test tube on slot 2 of the lower shelf |
      | 3 | Pick up the orange test tube |
      | 4 | Place the orange test tube on slot 4 of the lower shelf |
    goals: ["On(tube_green, lower_slot_2)", "On(tube_orange, lower_slot_4)"]

  - id: lab_h_04_drifting
    steps: |
      1. Open the drawer and grab the red marker (id: marker_red).
      2. Set it down on the work mat, next to the black one.
    goals: ["Open(drawer)", "On(marker_red, work_mat)"]

  - id: lab_h_05_reasoning
    steps: |
      <think>
      The brown reagent bottle is bottle_brown on slot 1 of the lower shelf. "Down to the bench"
      means one of the lab bench's surfaces: the work mat, the sample tray, the scale or the
      tube rack. The work mat is the main free workspace, so that is where it goes. The white
      reagent bottle on slot 3 is a different bottle; leave it alone.
      </think>

      1. Pick up the brown reagent bottle.
      2. Place the brown reagent bottle on the work mat.
    goals: ["On(bottle_brown, work_mat)"]

  - id: lab_h_06_terse_error
    steps: |
      1. Pick up the orange test tube.
      2. Open the centrifuge.
      3. Place the orange test tube in the centrifuge.
    goals: []  # no Holding: a pick whose place fails asks for nothing (data/eval/README.md)
    errors: true

  - id: lab_h_07_chatty_error
    steps: |
      Sure, here's what to do:

      1. Pick up the box (it's on the scale right now).
      2. Place the box on the sample tray.
      3. Pick up the reagent bottle.
      4. Place the reagent bottle on the scale. [The scale is free now.]

      Hope that helps with your weighing!
    goals: ["On(box, sample_tray)"]
    errors: true

  - id: lab_h_08_markdown
    steps: |
      **Plan**

      - **1.** Open the drawer.
      - **2.** Pick up the roll of tape.
      - **3.** Place the roll of tape in the drawer.
      - **4.** Pick up the black marker.
      - **5.** Place the black marker in the drawer.
    goals: ["Open(drawer)", "On(tape, drawer)", "On(marker_black, drawer)"]

  - id: lab_h_09_drifting_error
    steps: |
      1. Grab the black marker (id marker_black) off the work mat.
      2. Write the label on the green test tube with it.
      3. Drop the black marker back on the work mat; then pick up the green tube and put it in slot 3 of the tube rack.
    goals: ["On(marker_black, work_mat)", "On(tube_green, rack_slot_3)"]
    errors: true

  - id: lab_h_10_reasoning
    steps: |
      Reasoning: The glass stands on the sample tray and the flask on the work mat. Both are
      open surfaces with room left, so no temporary spot is needed: move the flask onto the
      sample tray first, then the glass onto the work mat.

      Plan:
      1. Pick up the flask.
      2. Place the flask on the sample tray.
      3. Pick up the glass.
      4. Place the glass on the work mat.
    goals: ["On(flask, sample_tray)", "On(glass, work_mat)"]

  - id: lab_h_11_terse
    steps: |
      1. Pick up tube orange.
      2. Place tube orange on rack slot 4.
    goals: ["On(tube_orange, rack_slot_4)"]

  - id: lab_h_12_chatty
    steps: |
      Of course! Since the drawer is closed, I'll open it first.

      1. Open the drawer.
      2. Pick up the pipette.
      3. Place the pipette in the drawer.
      4. Pick up the microscope slide.
      5. Place the microscope slide in the drawer. (Careful, it's fragile!)
      6. Pick up the glass.
      7. Place the glass in the drawer.

      Everything from the sample tray is now put away. Good luck with the experiment!
    goals: ["Open(drawer)", "On(pipette, drawer)", "On(slide, drawer)", "On(glass, drawer)"]

  - id: lab_h_13_markdown_error
    steps: |
      ## Plan

      ```
      1. Open the incubator
      2. Pick up the blue petri dish
      3. Place the blue petri dish on the work mat
      4. Close the incubator
      ```
    goals: ["Open(incubator)", "On(dish_blue, work_mat)"]
    errors: true

  - id: lab_h_14_drifting
    steps: |
      1. Pick up the can from the upper shelf.
      2. Put it down on slot 3 of the lower shelf.
      Correction: step 2 should be: put it on slot 4 of the lower shelf, since slot 3 has the white bottle.
    goals: ["On(can, lower_slot_4)"]

  - id: lab_h_15_reasoning_error
    steps: |
      <think>
      The white reagent bottle (bottle_white) is on slot 3 of the lower shelf and the flask is
      on the work mat. The arm takes the bottle, pours some into the flask, and leaves the
      bottle on the work mat next to it so it can be used again.
      </think>

      Answer:
      1. Pick up the white reagent bottle.
      2. Pour the white reagent bottle into the flask.
      3. Place the white reagent bottle on the work mat.
    goals: ["On(bottle_white, work_mat)"]
    errors: true

  - id: lab_h_16_terse
    steps: |
      1. Go to the scale.
      2. Pick up the box.
      3. Go to the waste bin.
      4. Place the box in the waste bin.
    goals: ["On(box, waste_bin)"]

  - id: lab_h_17_chatty_error
    steps: |
      Sure! Happy to help with your culture.

      1. Open the incubator. (It's closed.)
      2. Pick up the test tube [from the tube rack].
      3. Place the test tube on position 2 of the incubator, next to the petri dish.

      That's everything, the sample will be nice and warm in there!
    goals: ["Open(incubator)"]
    errors: true

  - id: lab_h_18_markdown
    steps: |
      ```json
      ["Pick up the box of gloves", "Place the box of gloves on the sample tray", "Pick up the can", "Place the can on the sample tray"]
      ```
    goals: ["On(gloves, sample_tray)", "On(can, sample_tray)"]

  - id: lab_h_19_drifting
    steps: |
      1. Open the drawer.
      2. Grab the clip and the red marker and put them on the work mat.
      3. Actually, put the red marker on the sample tray instead - the mat is crowded.
    goals: ["Open(drawer)", "On(clip, work_mat)", "On(marker_red, sample_tray)"]

  - id: lab_h_20_reasoning
    steps: |
      Plan: The incubator is closed, so open it first. The blue petri dish sits on position 1
      of the incubator and the red petri dish on the work mat. One object at a time: bring the
      blue one out to the work mat, then put the red one into position 1 of the incubator,
      which the blue one leaves free.

      1. Open the incubator.
      2. Pick up the blue petri dish.
      3. Place the blue petri dish on the work mat.
      4. Pick up the red petri dish.
      5. Place the red petri dish on position 1 of the incubator.
    goals: ["Open(incubator)", "On(dish_blue, work_mat)", "On(dish_red, incubator_slot_1)"]

  - id: lab_h_21_terse_error
    steps: |
      1. Pick up the can.
      2. Place the can on slot 4 of the lower shelf.
      3. Pick up the white reagent bottle.
      4. Place the white reagent bottle on slot 5 of the lower shelf.
    goals: ["On(can, lower_slot_4)"]  # no Holding: a pick whose place fails asks for nothing (data/eval/README.md)
    errors: true

  - id: lab_h_22_markdown
    steps: |
      ## Plan

      Slot 2 of the tube rack is occupied by the **orange test tube**, so it has to move first.

      1. **Pick up** the orange test tube
      2. **Place** the orange test tube on **slot 4 of the tube rack**
      3. **Pick up** the green test tube
      4. **Place** the green test tube on **slot 2 of the tube rack**
    goals: ["On(tube_orange, rack_slot_4)", "On(tube_green, rack_slot_2)"]

  - id: lab_h_23_drifting_error
    steps: |
      1. Grab the roll of tape (id tape) and put it on the upper shelf.
      2. Then take the bottle off the lower shelf and set it down on the upper shelf too.
    goals: ["On(tape, upper_shelf)"]
    errors: true

  - id: lab_h_24_chatty
    steps: |
      Sure thing!

      1. Pick up the glass from the sample tray.
      2. Place the glass in the empty slot between the two reagent bottles. (That's the gap on the lower shelf.)

      Now the glass sits right between the brown and the white bottle. Anything else?
    goals: ["On(glass, lower_slot_2)"]

  - id: lab_h_25_reasoning_error
    steps: |
      <think>
      The user wants the beaker and the pipette on the scale. The box is on the scale, so it
      has to be moved away first; the upper shelf has room. Then the beaker, and then the
      pipette, which lies on the sample tray.
      </think>

      1. Pick up the box.
      2. Place the box on the upper shelf.
      3. Pick up the beaker.
      4. Place the beaker on the scale.
      5. Pick up the pipette.
      6. Place the pipette on the scale.
    goals: ["On(box, upper_shelf)", "On(pipette, scale)"]
    errors: true

  - id: lab_h_26_terse
    steps: |
      1. Open the drawer.
      2. Pick up the clip.
      3. Go to the scale.
    goals: ["Open(drawer)", "Holding(clip)"]

  - id: lab_h_27_markdown_error
    steps: |
      **Steps**

      | # | Action | Object | Destination |
      |---|--------|--------|-------------|
      | 1 | Pick up | roll of tape | - |
      | 2 | Wrap | roll of tape | around the box |
      | 3 | Place | roll of tape | work mat |
      | 4 | Pick up | box | - |
      | 5 | Place | box | upper shelf |
    goals: ["On(tape, work_mat)", "On(box, upper_shelf)"]
    errors: true

  - id: lab_h_28_drifting
    steps: |
      1. Move the microscope slide [slide] from the sample tray into the waste bin.
      2. Then the glass [glass]: grab it; drop it in the bin.
    goals: ["On(slide, waste_bin)", "On(glass, waste_bin)"]
