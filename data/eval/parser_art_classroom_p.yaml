scene: eval/parser_maps/art_classroom.xml
lists:
  - id: art_classroom_p_01_terse
    steps: |
      1. Go to the sink counter.
      2. Pick up the brush.
      3. Place the brush in the sink.
      4. Pick up the sponge.
      5. Place the sponge on position 4 of the sink counter.
    goals: ["On(brush, sink)", "On(sponge, sink_counter_position_4)"]

  - id: art_classroom_p_02_terse
    steps: |
      1. Go to the storage room.
      2. Open the clay bin.
      3. Pick up the lump of clay.
      4. Go to the art room.
      5. Place the lump of clay on desk 3.
    goals: ["Open(clay_bin)", "On(clay, desk_3)"]

  - id: art_classroom_p_03_terse_error
    errors: true
    steps: |
      1. Pick up the tape.
      2. Place the tape on desk 1.
      3. Pick up the sketchbook.
      4. Place the sketchbook on the drying rack.
    goals: ["On(tape, desk_1)"]

  - id: art_classroom_p_04_terse
    steps: |
      1. Pick up jar 2.
      2. Place jar 2 on easel 2 ledge.
      3. Pick up glue stick.
      4. Place glue stick on top shelf position 3.
      5. Go to desk 6.
    goals: ["On(jar_2, easel_2_ledge)", "On(glue_stick, top_shelf_position_3)", "Near(desk_6)"]

  - id: art_classroom_p_05_terse_error
    errors: true
    steps: |
      1. Pick up the set square.
      2. Place the set square on desk 4.
      3. Tape the canvas to easel 1.
      4. Go to the teacher's desk.
    goals: ["On(set_square, desk_4)", "Near(teacher_desk)"]

  - id: art_classroom_p_06_terse
    steps: |
      1. Go to the paper cupboard.
      2. Open the paper cupboard.
      3. Pick up the stack of drawing paper.
      4. Place the stack of drawing paper on desk 5.
      5. Pick up the green sketchbook.
      6. Place the green sketchbook in the paper cupboard.
    goals: ["Open(paper_cupboard)", "On(drawing_paper, desk_5)", "On(sketchbook_1, paper_cupboard)"]

  - id: art_classroom_p_07_chatty
    steps: |
      Sure! Here's how the robot can set up easel 3 for the painting lesson:

      1. Pick up the red paint bottle. (It's on position 1 of the top shelf.)
      2. Place the red paint bottle on the ledge of easel 3. (Next to the green water jar.)
      3. Pick up the palette. (From the ledge of easel 2.)
      4. Place the palette on the ledge of easel 3.
      5. Go to easel 3.

      Everything should be ready for the pupils!
    goals: ["On(paint_bottle_red, easel_3_ledge)", "On(palette, easel_3_ledge)", "Near(easel_3)"]

  - id: art_classroom_p_08_chatty
    steps: |
      Of course! Here's the plan for tidying the teacher's desk:

      1. Pick up the scissors. (They're on top of the teacher's desk.)
      2. Place the scissors on position 3 of the top shelf.
      3. Pick up the tape.
      4. Place the tape on position 4 of the top shelf.

      Let me know if anything else needs tidying!

      Correction: step 4 should be "Place the tape on position 3 of the bottom shelf."
    goals: ["On(scissors, top_shelf_position_3)", "On(tape, bottom_shelf_position_3)"]

  - id: art_classroom_p_09_chatty_error
    errors: true
    steps: |
      Happy to help! Here are the steps:

      1. Pick up the charcoal stick. (From desk 6.)
      2. Place the charcoal stick on desk 2. (Next to the orange sketchbook.)
      3. Pick up the eraser.
      4. Place the eraser on desk 2.

      That way the pupil at desk 2 has everything for drawing.
    goals: ["On(charcoal, desk_2)"]

  - id: art_classroom_p_10_chatty
    steps: |
      Good idea to clean up! There are two water jars, though: a blue one on the ledge of easel 1 and a green one on the ledge of easel 3, and I don't want to empty the wrong one.

      QUESTION: Which water jar should I bring to the sink, the blue one or the green one?
    goals: []

  - id: art_classroom_p_11_chatty_error
    errors: true
    steps: |
      Sure! Here is what the robot should do to clean the palette:

      1. Go to easel 2.
      2. Pick up the palette.
      3. Go to the sink counter.
      4. Place the palette in the sink. (So the paint can soak off.)
      5. Spray the palette with water. (With the spray bottle, if it's at hand.)
      6. Pick up the sponge.
      7. Place the sponge in the sink.

      That should get it clean!
    goals: ["On(palette, sink)", "On(sponge, sink)"]

  - id: art_classroom_p_12_chatty
    steps: |
      No problem! Here's how to swap the spray bottle and the blue paint:

      1. Go to the storage room.
      2. Open the paint cupboard. (It's closed.)
      3. Pick up the spray bottle. (It's on position 1 of the paint cupboard.)
      4. Go to the art room.
      5. Place the spray bottle on position 4 of the sink counter.
      6. Pick up the blue paint bottle.
      7. Go to the storage room.
      8. Place the blue paint bottle on position 2 of the paint cupboard.

      Correction: step 5 should be "Place the spray bottle on the drying rack."
      Hope that helps!
    goals: ["Open(paint_cupboard)", "On(spray_bottle, drying_rack)", "On(paint_bottle_blue, paint_cupboard_position_2)"]

  - id: art_classroom_p_13_markdown
    steps: |
      ## Prepare desk 1 for clay modelling

      **Steps:**

      1. **Go to** the storage room
      2. **Open** the clay bin
      3. **Pick up** the lump of clay
         - it is inside the **clay bin**
      4. **Go to** the art room
      5. **Place** the lump of clay on **desk 1**
      6. **Pick up** the table easel
         - from *position 2 of the bottom shelf*
      7. **Place** the table easel on **desk 1**
    goals: ["Open(clay_bin)", "On(clay, desk_1)", "On(table_easel, desk_1)"]

  - id: art_classroom_p_14_markdown
    steps: |
      | Step | Action | Note |
      |------|--------|------|
      | 1 | Pick up the box of crayons | from desk 3 |
      | 2 | Place the box of crayons on desk 4 | |
      | 3 | Pick up the stamp | the red stamp on desk 4 |
      | 4 | Place the stamp on desk 3 | |
      | 5 | Go to the teacher's desk | |
    goals: ["On(crayon_box, desk_4)", "On(stamp, desk_3)", "Near(teacher_desk)"]

  - id: art_classroom_p_15_markdown_error
    errors: true
    steps: |
      Here are the steps as JSON:

      ```json
      [
        "1. Pick up the watercolor set.",
        "2. Place the watercolor set on desk 2.",
        "3. Pick up the bottle.",
        "4. Place the bottle on position 4 of the top shelf."
      ]
      ```
    goals: ["On(watercolor_set, desk_2)"]

  - id: art_classroom_p_16_markdown_error
    errors: true
    steps: |
      ### Steps

      ```
      1. Pick up the canvas.
      2. Place the canvas on the ledge of easel 2.
      3. Go to easel 4.
      4. Pick up the blue water jar.
      5. Place the blue water jar on position 4 of the sink counter.
      ```
    goals: ["On(canvas, easel_2_ledge)", "On(jar_1, sink_counter_position_4)"]

  - id: art_classroom_p_17_markdown
    steps: |
      # Plan

      - **Step 1:** Pick up the glue.
      - **Step 2:** Place the glue on **desk 1**.
      - **Step 3:** Pick up the purple glue stick.
      - **Step 4:** Place the glue stick on **desk 2**.

      ---
      *The two glue items swap desks.*
    goals: ["On(glue, desk_1)", "On(glue_stick, desk_2)"]

  - id: art_classroom_p_18_drifting
    steps: |
      1. grab [set_square] from teacher_desk_top
      2. set it down on desk_3
      3. take the paper towel roll (paper_towels) and bring it to the drying rack
      4. go to easel_1
    goals: ["On(set_square, desk_3)", "On(paper_towels, drying_rack)", "Near(easel_1)"]

  - id: art_classroom_p_19_drifting_error
    errors: true
    steps: |
      1. go to the storage rom
      2. open the paint cubpoard
      3. take the spray bottel out and carry it to the sink counter, position 4
      4. fetch the pencil sharpener and hold it
    goals: ["Open(paint_cupboard)", "On(spray_bottle, sink_counter_position_4)"]

  - id: art_classroom_p_20_drifting
    steps: |
      Ok! Plan:
      1) pick up the blue paint bottle and put it on the empty spot right next to it on the top shelf (position 3)
      2) now the red one - pick up the red paint bottle, move it to position 4 of the top shelf, no wait, to the ledge of easel 2
      3) grab the orange sketchbook and drop it on desk 6
    goals: ["On(paint_bottle_blue, top_shelf_position_3)", "On(paint_bottle_red, easel_2_ledge)", "On(sketchbook_2, desk_6)"]

  - id: art_classroom_p_21_drifting_error
    errors: true
    steps: |
      1. pick up the glue, put it on desk 5, then glue the drawing paper to the canvas
      2. grab the sponge from the sink counter and keep it in hand
    goals: ["On(glue, desk_5)", "Holding(sponge)"]

  - id: art_classroom_p_22_drifting
    steps: |
      1. Pick up the stamp.
      2. Place the stamp on the teacher's desk.
      Hmm, let me redo this, I forgot the crayons.
      1. Pick up the box of crayons.
      2. Place the box of crayons on top of the teacher's desk.
      3. Pick up the stamp.
      4. Place the stamp on top of the teacher's desk.
    goals: ["On(crayon_box, teacher_desk_top)", "On(stamp, teacher_desk_top)"]

  - id: art_classroom_p_23_drifting_error
    errors: true
    steps: |
      - first the charcoal stick and then the glue stick, one at a time: pick each up and put both on desk 4
      - then go to the cupboard
    goals: ["On(charcoal, desk_4)", "On(glue_stick, desk_4)"]

  - id: art_classroom_p_24_reasoning
    steps: |
      <think>
      The teacher wants the green sketchbook and the charcoal stick on the teacher's desk for marking. The green sketchbook is on desk 5 and the charcoal stick on desk 6, all in the art room. One at a time, and I finish at the teacher's desk.
      </think>

      1. Pick up the green sketchbook.
      2. Place the green sketchbook on top of the teacher's desk.
      3. Pick up the charcoal stick.
      4. Place the charcoal stick on top of the teacher's desk.
      5. Go to the teacher's desk.
    goals: ["On(sketchbook_1, teacher_desk_top)", "On(charcoal, teacher_desk_top)", "Near(teacher_desk)"]

  - id: art_classroom_p_25_reasoning_error
    errors: true
    steps: |
      Analysis: The user wants the clay put out to dry. The lump of clay is in the clay bin in the storage room, and the bin is closed. The drying rack is in the art room. While I'm at it, I'll open the kiln so it is ready for firing.

      Plan: open the bin, take the clay to the drying rack, open the kiln.

      Answer:
      1. Go to the storage room.
      2. Open the clay bin.
      3. Pick up the lump of clay.
      4. Go to the art room.
      5. Place the lump of clay on the drying rack.
      6. Open the kiln.
    goals: ["Open(clay_bin)", "On(clay, drying_rack)"]

  - id: art_classroom_p_26_reasoning
    steps: |
      <think>
      Request: "take the blue water jar to the sink and put the paper towels by easel 1". The blue water jar is jar 1 on the ledge of easel 1. Draft:
      1. Pick up jar 1.
      2. Place jar 1 on position 4 of the sink counter.
      No, the user said the sink, and the sink takes it. The paper towel roll is on position 3 of the sink counter; it goes on the ledge of easel 1, where the jar was.
      </think>

      Final answer:
      1. Pick up the blue water jar.
      2. Place the blue water jar in the sink.
      3. Pick up the paper towel roll.
      4. Place the paper towel roll on the ledge of easel 1.
    goals: ["On(jar_1, sink)", "On(paper_towels, easel_1_ledge)"]

  - id: art_classroom_p_27_reasoning
    steps: |
      <think>
      The user says "put the paint away in the cupboard". The paint cupboard is the obvious cupboard, but there are two paint bottles (red and blue) on the top shelf and a watercolor set on the bottom shelf. I can't tell which one is meant, or whether all of them are.
      </think>

      Reasoning: the request names no object I can identify uniquely, so I have to ask.

      QUESTION: Which paint should I put in the paint cupboard: the red paint bottle, the blue paint bottle or the watercolor set?
    goals: []

  - id: art_classroom_p_28_reasoning_error
    errors: true
    steps: |
      Reasoning: For the lesson at easel 2 the pupils need all the paint bottles on its ledge. The red and the blue paint bottle are on the top shelf; the white one should be there too. After that the robot waits at easel 2.

      Final answer:
      1. Pick up the red paint bottle.
      2. Place the red paint bottle on the ledge of easel 2.
      3. Pick up the blue paint bottle.
      4. Place the blue paint bottle on the ledge of easel 2.
      5. Pick up the white paint bottle.
      6. Place the white paint bottle on the ledge of easel 2.
      7. Go to easel 2.
    goals: ["On(paint_bottle_red, easel_2_ledge)", "On(paint_bottle_blue, easel_2_ledge)", "Near(easel_2)"]
