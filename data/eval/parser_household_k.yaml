scene: scenes/household_service.xml
lists:
  - id: household_k_01_terse
    steps: |
      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the desk.
      4. Place the milk on the top of the desk.
    goals: ["On(milk, desk_top)"]

  - id: household_k_02_terse
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the living room.
    goals: ["Holding(coke)", "Near(living_room)"]

  - id: household_k_03_terse_error
    errors: true
    steps: |
      1. Go to the shelf.
      2. Pick up the red block.
      3. Place the red block on position 3 of layer 1.
      4. Pick up the green block.
      5. Place the green block on position 4 of layer 1.
    goals: ["On(object_2, position_14)"]

  - id: household_k_04_terse
    steps: |
      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the table.
      5. Place the juice on position 8 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_8)"]

  - id: household_k_05_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 4.
      3. Place object 4 on position 33.
      4. Pick up object 6.
      5. Place object 6 on position 34.
    goals: ["On(object_4, position_33)", "On(object_6, position_34)"]

  - id: household_k_06_terse_error
    errors: true
    steps: |
      1. Go to the table.
      2. Pick up the candy.
      3. Go to the kitchen.
      4. Place the candy on the top of the counter.
      5. Go to the sink.
    goals: ["On(candy, counter_top)"]

  - id: household_k_07_chatty
    steps: |
      Sure thing! Here's how I'd set up a little snack for you at the desk:

      1. Go to the table.
      2. Pick up the potato chips (they're at position 6 of the table).
      3. Go to the desk.
      4. Place the potato chips on the top of the desk.
      5. Go to the bar.
      6. Pick up the tea.
      7. Go to the desk.
      8. Place the tea on the top of the desk.

      Enjoy your snack break! 🍵
    goals: ["On(potato_chips, desk_top)", "On(tea, desk_top)"]

  - id: household_k_08_chatty_error
    errors: true
    steps: |
      Happy to help tidy up the desk area!

      1. Go to the desk.
      2. Wipe the top of the desk. (so it's clean before we put anything down)
      3. Go to the table.
      4. Pick up the box of cookies.
      5. Go to the desk.
      6. Place the box of cookies on the top of the desk.

      All set — the cookies are waiting for you on a clean desk!
    goals: ["On(cookie_box, desk_top)"]

  - id: household_k_09_chatty
    steps: |
      Good idea to keep the bread fresh! Here's the plan:

      1. Go to the table.
      2. Pick up the bread.
      3. Go to the fridge.
      4. Open the fridge (it's closed right now).
      5. Place the bread on position 2 of the fridge.

      That's it — the bread is in the fridge now. Let me know if you'd like anything else put away!
    goals: ["Open(fridge)", "On(bread, fridge_position_2)"]

  - id: household_k_10_chatty_error
    errors: true
    steps: |
      Sounds like snack time! 😄 Here's what the robot will do:

      1. Go to the bar.
      2. Pick up the lemonade.
      3. Go to the table.
      4. Place it on position 9 of the table.
      5. Pick up the cookie.
      6. Place the cookie on position 10 of the table.

      [The cookie and the drink will end up right next to each other.] Enjoy!
    goals: ["On(cookie, table_position_10)"]

  - id: household_k_11_chatty
    steps: |
      I'd love to help with that! There are two red blocks on the shelf, though, so just to be sure:

      QUESTION: Do you mean the red block at position 1 of layer 1 or the one at position 2 of layer 3?
    goals: []

  - id: household_k_12_markdown
    steps: |
      ## Plan: tidy the shelf

      ### Layer 1
      - **Step 1:** Go to the shelf.
      - **Step 2:** Pick up the yellow block.
      - **Step 3:** Place the yellow block on position 3 of layer 1.

      ### Layer 3
      - **Step 4:** Pick up the green block.
      - **Step 5:** Place the green block on position 1 of layer 3.
    goals: ["On(object_4, position_13)", "On(object_2, position_31)"]

  - id: household_k_13_markdown
    steps: |
      | # | Action  | Object | Destination              |
      |---|---------|--------|--------------------------|
      | 1 | Go to   | –      | bar                      |
      | 2 | Pick up | coke   | –                        |
      | 3 | Go to   | –      | table                    |
      | 4 | Place   | coke   | position 11 of the table |
      | 5 | Go to   | –      | bar                      |
      | 6 | Pick up | tea    | –                        |
      | 7 | Go to   | –      | table                    |
      | 8 | Place   | tea    | position 12 of the table |
    goals: ["On(coke, table_position_11)", "On(tea, table_position_12)"]

  - id: household_k_14_markdown_error
    errors: true
    steps: |
      ```json
      ["Go to the shelf", "Pick up the blue block", "Place the blue block on position 5 of layer 1", "Go to the table", "Pick up the nut", "Go to the shelf", "Place the nut on position 4 of layer 2"]
      ```
    goals: ["On(nut, position_24)"]

  - id: household_k_15_markdown
    steps: |
      **Robot steps**

      ```
      1. Go to the table.
      2. Pick up the chocolate.
      3. Go to the kitchen.
      4. Place the chocolate on the top of the counter.
      5. Go to the living room.
      ```
    goals: ["On(chocolate, counter_top)", "Near(living_room)"]

  - id: household_k_16_markdown
    steps: |
      **Put the milk back in the fridge**

      | Step |
      |------|
      | Go to the fridge |
      | Open the fridge |
      | Go to the bar |
      | Pick up the milk |
      | Go to the fridge |
      | Place the milk on position 2 of the fridge |
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_k_17_markdown_error
    errors: true
    steps: |
      # Breakfast prep

      1. **Go to** the table.
      2. **Pick up** the bread.
      3. **Go to** the counter.
      4. **Place** the bread on the **top of the counter**.
      5. **Go to** the bar.
      6. **Push** the box aside.
      7. **Pick up** the milk.
      8. **Go to** the counter.
      9. **Place** the milk on the **top of the counter**.
    goals: ["On(bread, counter_top)", "On(milk, counter_top)"]

  - id: household_k_18_drifting
    steps: |
      1. go to bar -> grab water
      2. go to table, set it down on table_position_13
      3. then fetch tea and drop it at table_position_14
    goals: ["On(water, table_position_13)", "On(tea, table_position_14)"]

  - id: household_k_19_drifting_error
    errors: true
    steps: |
      1. Go to shelf
      2. grab the green block (object_2) and put it on position_13
      3. get the purple block, deposit it at position_14
      4. go back to living room
    goals: ["On(object_2, position_13)", "Near(living_room)"]

  - id: household_k_20_drifting
    steps: |
      1. go to the table
      2. pick up candy and nut and put them on top of the desk
    goals: ["On(candy, desk_top)", "On(nut, desk_top)"]

  - id: household_k_21_drifting
    steps: |
      1. Go to the table.
      2. Pick up the box of cookies (cookie_box).
      3. Go to the shelf and place it on position 4 of layer 3... wait, no, put it on position 5 of layer 1 instead.
      4. Go to the bar, take the coke [coke] and bring it to the desk, set it on top of the desk.
    goals: ["On(cookie_box, position_15)", "On(coke, desk_top)"]

  - id: household_k_22_drifting_error
    errors: true
    steps: |
      1. go to the fridge, open it
      2. pick up juice
      3. go to table, place juice on position 15 of the table

      hmm actually start over:

      1. go to fridge; open fridge
      2. get juice -> bring it to desk -> put on top of the desk
      3. clean the table
    goals: ["Open(fridge)", "On(juice, desk_top)"]

  - id: household_k_23_drifting_error
    errors: true
    steps: |
      1. go to the bar, pick up the tea
      2. carry it to the shelf and put it on the top layer
      3. go to the dining room
    goals: ["On(tea, layer_3)"]

  - id: household_k_24_reasoning
    steps: |
      <think>
      The user wants the milk and the juice swapped: the milk goes into the fridge and the juice comes out to the bar where the milk was. The fridge is closed, so it has to be opened. Position 2 of the fridge is free. Once the milk is gone, position 4 of the bar is free for the juice.
      </think>
      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the fridge.
      4. Open the fridge.
      5. Place the milk on position 2 of the fridge.
      6. Pick up the juice.
      7. Go to the bar.
      8. Place the juice on position 4 of the bar.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)", "On(juice, bar_position_4)"]

  - id: household_k_25_reasoning
    steps: |
      Analysis: The user is at the desk and wants the nut and a water. The nut is on the table (position 4), the water on the bar (position 2). The robot carries one item at a time, so it delivers the nut first and then the water.

      Answer:
      1. Go to the table.
      2. Pick up the nut.
      3. Go to the desk.
      4. Place the nut on the top of the desk.
      5. Go to the bar.
      6. Pick up the water.
      7. Go to the desk.
      8. Place the water on the top of the desk.
    goals: ["On(nut, desk_top)", "On(water, desk_top)"]

  - id: household_k_26_reasoning_error
    errors: true
    steps: |
      <think>
      Move the blocks from layer 2 down to layer 1. Layer 2 has the blue block at position 1 and the yellow block at position 3. On layer 1, positions 3, 4 and 5 are free.
      </think>
      1. Go to the shelf.
      2. Pick up the blue block.
      3. Place the blue block on position 3 of layer 1.
      4. Pick up the yellow block.
      5. Place the yellow block on position 4 of layer 1.
    goals: ["On(object_4, position_14)"]

  - id: household_k_27_reasoning_error
    errors: true
    steps: |
      Plan: The user wants dessert at the desk. Ice cream is kept in the fridge, which is closed, and the cookie is on the table. Deliver the ice cream first, then the cookie.

      1. Go to the fridge.
      2. Open the fridge.
      3. Pick up the ice cream.
      4. Go to the desk.
      5. Place it on the top of the desk.
      6. Go to the table.
      7. Pick up the cookie.
      8. Go to the desk.
      9. Place the cookie on the top of the desk.
    goals: ["Open(fridge)", "On(cookie, desk_top)"]

  - id: household_k_28_reasoning
    steps: |
      <think>
      "Put the snacks from the table away in the kitchen." The table holds the chocolate, bread, cookie, nut, candy, potato chips and the box of cookies. The user said the small snacks, so: cookie, candy, nut, chocolate. The counter top in the kitchen is free. One at a time.
      </think>
      Final answer:
      1. Go to the table.
      2. Pick up the cookie.
      3. Go to the counter.
      4. Place the cookie on the top of the counter.
      5. Go to the table.
      6. Pick up the candy.
      7. Go to the counter.
      8. Place the candy on the top of the counter.
      9. Go to the table.
      10. Pick up the nut.
      11. Go to the counter.
      12. Place the nut on the top of the counter.
      13. Go to the table.
      14. Pick up the chocolate.
      15. Go to the counter.
      16. Place the chocolate on the top of the counter.
    goals: ["On(cookie, counter_top)", "On(candy, counter_top)", "On(nut, counter_top)", "On(chocolate, counter_top)"]
