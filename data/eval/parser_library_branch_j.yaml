scene: eval/parser_maps/library_branch.xml
lists:
  - id: library_j_01_terse
    steps: |
      1. Go to the reading table.
      2. Pick up the reading glasses.
      3. Go to the front desk.
      4. Place the reading glasses on top of the front desk.
    goals: ["On(reading_glasses, front_desk_top)"]

  - id: library_j_02_chatty
    steps: |
      Happy to help! Here's the plan:

      1. Go to the bookcase. (The cookbook is on slot 1 of the middle shelf.)
      2. Pick up the cookbook.
      3. Go to the reading table.
      4. Place the cookbook on position 4 of the reading table. [the only free spot there]

      Enjoy your reading! 📚
    goals: ["On(cookbook, reading_table_position_4)"]

  - id: library_j_03_markdown
    steps: |
      ## Tidy the front desk

      - **Box of index cards**
        1. Go to the staff locker
        2. Open the staff locker
        3. Go to the front desk
        4. Pick up the box of index cards
        5. Go to the staff locker
        6. Place the box of index cards in the staff locker
      - **Red notebook**
        7. Go to the front desk
        8. Pick up the red notebook
        9. Go to the bookcase
        10. Place the red notebook on slot 2 of the middle shelf
    goals: ["Open(staff_locker)", "On(index_cards, staff_locker)", "On(red_notebook, middle_shelf_slot_2)"]

  - id: library_j_04_drifting
    steps: |
      1. go to reading_table, grab the black mug (black_mug)
      2. carry the mug to the back office and set it down on office_desk_top
      3. then fetch headphones [headphones] -> front_desk_top
    goals: ["On(black_mug, office_desk_top)", "On(headphones, front_desk_top)"]

  - id: library_j_05_reasoning
    steps: |
      <think>
      The user wants both notebooks together on the front desk. The red notebook is already on top of the front desk. The blue notebook is on top of the office desk in the back office, so only the blue one has to move.
      </think>

      1. Go to the office desk.
      2. Pick up the blue notebook.
      3. Go to the front desk.
      4. Place the blue notebook on top of the front desk.
    goals: ["On(blue_notebook, front_desk_top)"]

  - id: library_j_06_terse
    steps: |
      1. Go to the book return bin.
      2. Open the book return bin.
      3. Pick up the book.
      4. Go to the bookcase.
      5. Place the book on the bottom shelf.
    goals: ["Open(return_bin)", "On(returned_book, bottom_shelf)"]

  - id: library_j_07_chatty_error
    errors: true
    steps: |
      Sure thing! Here's how to take care of the plant:

      1. Go to the windowsill.
      2. Water the plant. (A little goes a long way!)
      3. Pick up the plant.
      4. Go to the side table.
      5. Place the plant on the side table.

      It will get less direct sun there. 🌱
    goals: ["On(plant, side_table)"]

  - id: library_j_08_drifting
    steps: |
      Ok!
      1. Move the dictionary from slot 1 of the top shelf to position 4 of the reading table.
      2. Take the cookbook and the novel, put them both on the bottom shelf.
      3. Go back to the front desk.
    goals: ["On(dictionary, reading_table_position_4)", "On(cookbook, bottom_shelf)", "On(novel, bottom_shelf)", "Near(front_desk)"]

  - id: library_j_09_terse_error
    errors: true
    steps: |
      1. Go to the front desk.
      2. Pick up the notebook.
      3. Go to the back office.
      4. Place the notebook on top of the office desk.
      5. Go to the front desk.
      6. Pick up the date stamp.
      7. Go to the back office.
      8. Place the date stamp on top of the office desk.
    goals: ["On(date_stamp, office_desk_top)"]

  - id: library_j_10_markdown
    steps: |
      | Step | Action | Object | Destination |
      |------|--------|--------|-------------|
      | 1 | Go to | | bookcase |
      | 2 | Pick up | novel | |
      | 3 | Go to | | reading table |
      | 4 | Place | novel | position 4 of the reading table |
      | 5 | Go to | | bookcase |
      | 6 | Pick up | book of poems | |
      | 7 | Go to | | side table |
      | 8 | Place | book of poems | side table |
    goals: ["On(novel, reading_table_position_4)", "On(poetry_book, side_table)"]

  - id: library_j_11_reasoning
    steps: |
      <think>
      The user says "put the notebook in the locker". There are two notebooks: a red one on the front desk and a blue one on the office desk. I can't tell which one they mean.
      </think>
      QUESTION: Which notebook should go in the staff locker, the red one or the blue one?
    goals: []

  - id: library_j_12_chatty
    steps: |
      Of course! Here are the steps:

      1. Go to the staff locker.
      2. Open the staff locker.
      3. Go to the office desk.
      4. Pick up the library card. (It's on top of the office desk.)
      5. Go to the staff locker.
      6. Place the library card in the staff locker.

      That keeps the card safe. Anything else?
    goals: ["Open(staff_locker)", "On(library_card, staff_locker)"]

  - id: library_j_13_drifting_error
    errors: true
    steps: |
      1. go to the table and grab the reading lamp
      2. bring it to the office desk, put it on office_desk_top
      3. take the keys out of the staff locker (open it first) and drop the keys on the front desk
    goals: ["On(reading_lamp, office_desk_top)", "Open(staff_locker)", "On(keys, front_desk)"]

  - id: library_j_14_terse
    steps: |
      1. Go to the reading room.
      2. Pick up the black mug.
      3. Go to the back office.
      4. Place the black mug on office desk top.
    goals: ["On(black_mug, office_desk_top)"]

  - id: library_j_15_markdown_error
    errors: true
    steps: |
      ### Bring the mug and the headphones to the front desk

      1. **Go to** the back office
      2. **Pick up** the mug
      3. **Go to** the front desk
      4. **Place** the mug on **top of the front desk**
      5. **Go to** the reading table
      6. **Pick up** the headphones
      7. **Go to** the front desk
      8. **Place** the headphones on **top of the front desk**
    goals: ["On(headphones, front_desk_top)"]

  - id: library_j_16_reasoning
    steps: |
      Plan: Closing up for the night. The date stamp and the box of index cards go into the supply cabinet; it is closed, so open it first. Both items are on top of the front desk.

      Answer:
      1. Go to the supply cabinet.
      2. Open the supply cabinet.
      3. Go to the front desk.
      4. Pick up the date stamp.
      5. Go to the supply cabinet.
      6. Place the date stamp in the supply cabinet.
      7. Go to the front desk.
      8. Pick up the box of index cards.
      9. Go to the supply cabinet.
      10. Place the box of index cards in the supply cabinet.
    goals: ["Open(supply_cabinet)", "On(date_stamp, supply_cabinet)", "On(index_cards, supply_cabinet)"]

  - id: library_j_17_drifting
    steps: |
      1. Grab the atlas from the bottom shelf
      2. Put it away in the third slot of the top shelf - no wait, the second slot of the middle shelf (middle_shelf_slot_2), that one is free
      3. then get the reading lamp from the side table and set it down on position 4 of the reading table
    goals: ["On(atlas, middle_shelf_slot_2)", "On(reading_lamp, reading_table_position_4)"]

  - id: library_j_18_chatty_error
    errors: true
    steps: |
      Absolutely! Let me get the atlas for the kids:

      1. Go to the bookcase.
      2. Pick up the atlas. (It's on the bottom shelf.)
      3. Go to the children's corner.

      The robot will hold on to the atlas there until someone takes it. Have fun exploring!
    goals: ["Holding(atlas)"]

  - id: library_j_19_terse
    steps: |
      1. Go to the supply cabinet.
      2. Open the supply cabinet.
      3. Pick up the scissors.
      4. Go to the front desk.
    goals: ["Open(supply_cabinet)", "Holding(scissors)", "Near(front_desk)"]

  - id: library_j_20_reasoning_error
    errors: true
    steps: |
      <think>
      The keys are in the staff locker in the back office. The user wants them brought to the desk. I'll open the locker, take the keys and go to the desk.
      </think>

      1. Go to the staff locker.
      2. Open the staff locker.
      3. Pick up the keys.
      4. Go to the desk.
    goals: ["Open(staff_locker)", "Holding(keys)"]

  - id: library_j_21_markdown
    steps: |
      ```json
      ["Go to the magazine rack", "Pick up the magazine", "Go to the reading room", "Place the magazine on the reading table"]
      ```
    goals: ["On(magazine, reading_table)"]

  - id: library_j_22_drifting_error
    errors: true
    steps: |
      1. Go to the front desk.
      2. Pick up the red notebook.
      Let me start again, simpler:
      1. fetch the laptop from the office desk and deposit it on the front desk
      2. red notebook -> office desk top
    goals: ["On(red_notebook, office_desk_top)"]

  - id: library_j_23_chatty
    steps: |
      No problem — swapping the two mugs:

      1. Go to the reading table.
      2. Pick up the black mug.
      3. Go to the office desk.
      4. Place the black mug on top of the office desk.
      5. Pick up the white mug.
      6. Go to the reading table.
      7. Place the white mug on position 2 of the reading table.

      Now each mug is where the other one was! ☕
    goals: ["On(black_mug, office_desk_top)", "On(white_mug, reading_table_position_2)"]

  - id: library_j_24_terse_error
    errors: true
    steps: |
      1. Go to the back office.
      2. Pick up the stapler.
      3. Go to the front desk.
      4. Place the stapler on top of the front desk.
      5. Go to the supply cabinet.
      6. Open the supply cabinet.
      7. Pick up the roll of tape.
      8. Go to the front desk.
      9. Place the roll of tape on top of the front desk.
    goals: ["Open(supply_cabinet)", "On(tape, front_desk_top)"]

  - id: library_j_25_reasoning
    steps: |
      Analysis: A patron at the reading table asked for tape. The roll of tape is inside the closed supply cabinet in the back office. Bring it to the reading table, put it on the free position 4, then return to the front desk.

      Final answer:
      1. Go to the supply cabinet.
      2. Open the supply cabinet.
      3. Pick up the roll of tape.
      4. Go to the reading table.
      5. Place the roll of tape on position 4 of the reading table.
      6. Go to the front desk.
    goals: ["Open(supply_cabinet)", "On(tape, reading_table_position_4)", "Near(front_desk)"]

  - id: library_j_26_markdown_error
    errors: true
    steps: |
      Here's the plan:

      ```
      1. Go to the book return bin.
      2. Open the book return bin.
      3. Pick up the book.
      4. Scan the book at the front desk.
      5. Go to the bookcase.
      6. Place the book on slot 3 of the top shelf.
      ```
    goals: ["Open(return_bin)", "On(returned_book, top_shelf_slot_3)"]

  - id: library_j_27_drifting_error
    errors: true
    steps: |
      1. turn off the reading lamp
      2. open the supply cabinet, then grab the headphones and put the headphones in the cabinet
    goals: ["Open(supply_cabinet)", "On(headphones, supply_cabinet)"]

  - id: library_j_28_reasoning_error
    errors: true
    steps: |
      Reasoning: The user wants printer paper at the front desk and the scissors too. Both should be in the supply cabinet in the back office, which is closed.

      1. Go to the supply cabinet.
      2. Open the supply cabinet.
      3. Pick up the printer paper.
      4. Go to the front desk.
      5. Place the printer paper on top of the front desk.
      6. Go to the supply cabinet.
      7. Pick up the scissors.
      8. Go to the front desk.
      9. Place the scissors on top of the front desk.
    goals: ["Open(supply_cabinet)", "On(scissors, front_desk_top)"]
