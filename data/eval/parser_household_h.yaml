# Sealed parser evaluation set H, household service scene (mobile robot, starts in the living room).
# Written from the outside: only the scene map, the system prompt and the map docs were read.
scene: scenes/household_service.xml
lists:
  - id: household_h_01_terse
    steps: |
      1. Go to the kitchen.
      2. Go to the bar.
      3. Pick up the coke.
      4. Go to the living room.
      5. Place the coke on position 8 of the table.
    goals: ["On(coke, table_position_8)"]

  - id: household_h_02_chatty
    steps: |
      Sure! The juice is in the fridge, so the robot needs to open it first.

      1. Go to the kitchen.
      2. Go to the fridge.
      3. Open the fridge. (It's closed at the moment.)
      4. Pick up the juice.
      5. Go to the counter.
      6. Place the juice on top of the counter.

      That's it, enjoy your juice!
    goals: ["Open(fridge)", "On(juice, counter_top)"]

  - id: household_h_03_markdown
    steps: |
      **Plan**

      1. **Go to** the kitchen
      2. **Go to** the fridge
      3. **Open** the fridge
      4. **Go to** the bar
      5. **Pick up** the milk
      6. **Go to** the fridge
      7. **Place** the milk on **position 2 of the fridge**
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_h_04_drifting
    steps: |
      1. Grab the chocolate from the table and put it on the desk top.
      2. Then the candy - pick it up, set it down on top of the desk.
      3. Carry the nut over and drop it on the desk too.
    goals: ["On(chocolate, desk_top)", "On(candy, desk_top)", "On(nut, desk)"]

  - id: household_h_05_reasoning
    steps: |
      <think>
      The user wants something cold to drink. The only thing in the fridge is the juice, on
      position 1 of the fridge, and the fridge is closed, so it has to be opened. The user is
      probably in the living room where the robot starts; I'll bring the juice to the table
      there. Table positions 1 to 7 are taken by snacks, so position 8 of the table is free.
      </think>

      1. Go to the kitchen.
      2. Go to the fridge.
      3. Open the fridge.
      4. Pick up the juice.
      5. Go to the living room.
      6. Place the juice on position 8 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_8)"]

  - id: household_h_06_terse_error
    steps: |
      1. Go to the table.
      2. Pick up the bread.
      3. Go to the kitchen.
      4. Place the bread on top of the counter.
      5. Pick up the banana.
      6. Place the banana on top of the counter.
    goals: ["On(bread, counter_top)"]
    errors: true

  - id: household_h_07_chatty_error
    steps: |
      Of course! Here's what the robot should do:

      1. Go to the shelf. (Both blocks are on the shelf.)
      2. Pick up the red block.
      3. Go to the desk.
      4. Place the red block on top of the desk.
      5. Go to the shelf.
      6. Pick up the green block.
      7. Go to the desk.
      8. Place the green block on top of the desk as well. [Right beside the first one.]

      Let me know if you need anything else!
    goals: ["On(object_2, desk_top)"]
    errors: true

  - id: household_h_08_markdown
    steps: |
      | # | Step |
      |---|------|
      | 1 | Go to the kitchen |
      | 2 | Go to the bar |
      | 3 | Pick up the tea |
      | 4 | Go to the living room |
      | 5 | Place the tea on position 9 of the table |
      | 6 | Go to the kitchen |
      | 7 | Pick up the water |
      | 8 | Go to the living room |
      | 9 | Place the water on position 10 of the table |
    goals: ["On(tea, table_position_9)", "On(water, table_position_10)"]

  - id: household_h_09_drifting_error
    steps: |
      1. Go over to the table and grab the chips (potato chips, position 6 of the table).
      2. Carry the chips to the sofa and hand them to the user.
    goals: []  # no Holding: a pick whose place fails asks for nothing (data/eval/README.md)
    errors: true

  - id: household_h_10_reasoning
    steps: |
      Reasoning: Position 5 of the bar is occupied by the box. The slot in front of it, front of
      position 5 of the bar, is free, so the box can go there. Then the milk moves from
      position 4 of the bar to position 5 of the bar. Both are in the kitchen, so one trip.

      Plan:
      1. Go to the kitchen.
      2. Go to the bar.
      3. Pick up the box.
      4. Place the box on front of position 5 of the bar.
      5. Pick up the milk.
      6. Place the milk on position 5 of the bar.
    goals: ["On(box, bar_front_5)", "On(milk, bar_position_5)"]

  - id: household_h_11_terse
    steps: |
      1. Go to the shelf.
      2. Pick up object 4.
      3. Place object 4 on position 14.
    goals: ["On(object_4, position_14)"]

  - id: household_h_12_chatty
    steps: |
      Sure, I'd be glad to!

      1. Go to the kitchen.
      2. Go to the bar. (The water is on position 2 of the bar.)
      3. Pick up the water.
      4. Go to the living room.
      5. Go to the desk.
      6. Place the water on top of the desk. [Right where you can reach it.]

      Cheers!
    goals: ["On(water, desk_top)"]

  - id: household_h_13_markdown_error
    steps: |
      ### Plan

      - **Go to** the table
      - **Pick up** the apple
      - **Go to** the desk
      - **Place** the apple on the top of the desk
      - **Go to** the table
      - **Pick up** the cookie
      - **Go to** the desk
      - **Place** the cookie on the top of the desk
    goals: ["On(cookie, desk_top)"]
    errors: true

  - id: household_h_14_drifting
    steps: |
      1. Head to the shelf and grab the green block (object 2).
      2. Go to the table; put it on position 1 of the table.
      Actually, position 1 of the table already has the chocolate on it - put it on position 8 of the table instead.
    goals: ["On(object_2, table_position_8)"]

  - id: household_h_15_reasoning_error
    steps: |
      <think>
      The user wants a glass of milk. The milk is on position 4 of the bar in the kitchen. I
      don't see a glass in the map, so I'll bring the milk carton to the living room table and
      pour it there.
      </think>

      1. Go to the kitchen.
      2. Pick up the milk.
      3. Go to the living room.
      4. Place the milk on position 8 of the table.
      5. Pour the milk.
    goals: ["On(milk, table_position_8)"]
    errors: true

  - id: household_h_16_terse_error
    steps: |
      1. Go to the kitchen.
      2. Go to the bar.
      3. Pick up the coke.
      4. Open the freezer.
      5. Place the coke in the freezer.
    goals: []  # no Holding: a pick whose place fails asks for nothing (data/eval/README.md)
    errors: true

  - id: household_h_17_chatty
    steps: |
      Sure thing!

      1. Go to the table. (The box of cookies is on position 7 of the table.)
      2. Pick up the box of cookies.
      3. Go to the kitchen.
      4. Place the box of cookies on top of the counter. [The counter has plenty of free space.]

      Let me know if you'd rather have it somewhere else in the kitchen!
    goals: ["On(cookie_box, counter_top)"]

  - id: household_h_18_markdown
    steps: |
      ```json
      [
        "Go to the shelf",
        "Pick up the yellow block",
        "Go to the table",
        "Place the yellow block on position 11 of the table",
        "Go to the shelf",
        "Pick up the green block",
        "Go to the table",
        "Place the green block on position 12 of the table"
      ]
      ```
    goals: ["On(object_4, table_position_11)", "On(object_2, table_position_12)"]

  - id: household_h_19_drifting
    steps: |
      1. Go to the kitchen.
      2. Fetch the tea and the milk from the bar and leave them on the counter top.
    goals: ["On(tea, counter_top)", "On(milk, counter_top)"]

  - id: household_h_20_reasoning
    steps: |
      Plan: position 1 of the table holds the chocolate, so it has to be cleared first. The nut
      is on position 4 of the table and the robot is already in the living room. I'll move the
      chocolate to the free position 13 of the table, then the nut to position 1 of the table.

      Answer:
      1. Go to the table.
      2. Pick up the chocolate.
      3. Place the chocolate on position 13 of the table.
      4. Pick up the nut.
      5. Place the nut on position 1 of the table.
    goals: ["On(chocolate, table_position_13)", "On(nut, table_position_1)"]

  - id: household_h_21_terse
    steps: |
      1. Go to the table.
      2. Pick up the candy.
      3. Go to the kitchen.
    goals: ["Holding(candy)", "Near(kitchen)"]

  - id: household_h_22_chatty_error
    steps: |
      Sure!

      1. Go to the kitchen.
      2. Go to the fridge.
      3. Open the fridge.
      4. Pick up the juice.
      5. Close the fridge. (To keep everything else cold!)
      6. Go to the bar.
      7. Place the juice on front of position 2 of the bar.

      All set, the juice will be waiting for you at the bar.
    goals: ["Open(fridge)", "On(juice, bar_front_2)"]
    errors: true

  - id: household_h_23_markdown_error
    steps: |
      ## Steps

      | Step | Action | Object | Target |
      |------|--------|--------|--------|
      | 1 | Go to | - | shelf |
      | 2 | Pick up | blue block | - |
      | 3 | Go to | - | desk |
      | 4 | Place | blue block | top of the desk |
      | 5 | Go to | - | shelf |
      | 6 | Pick up | yellow block | - |
      | 7 | Go to | - | table |
      | 8 | Place | yellow block | position 8 of the table |
    goals: ["On(object_4, table_position_8)"]
    errors: true

  - id: household_h_24_drifting_error
    steps: |
      1. Go to the kitchen and move the coke from the bar to position 8 of the table.
      2. Move the beer from the bar to position 9 of the table.
      3. Bring the water over to position 10 of the table, then carry the tea to position 11 of the table.
      4. Last, transfer the milk (bar position 4) to position 12 of the table.
    goals: ["On(coke, table_position_8)", "On(water, table_position_10)", "On(tea, table_position_11)", "On(milk, table_position_12)"]
    errors: true

  - id: household_h_25_reasoning
    steps: |
      <think>
      Layer 1 of the shelf holds object_1 (a red block, position 1 of layer 1) and object_2
      (the green block, position 2 of layer 1). There are two red blocks in the map, so I must
      call object_1 by its id. On layer 2, position 1 has a blue block and position 3 the
      yellow block; positions 2, 4 and 5 of layer 2 are free.
      </think>

      1. Go to the shelf.
      2. Pick up object 1.
      3. Place object 1 on position 2 of layer 2.
      4. Pick up the green block.
      5. Place the green block on position 4 of layer 2.
    goals: ["On(object_1, position_22)", "On(object_2, position_24)"]

  - id: household_h_26_chatty
    steps: |
      Sure! Here's a plan to move your three snacks over to the desk:

      1. Go to the table.
      2. Pick up the chocolate.
      3. Go to the desk.
      4. Place the chocolate on top of the desk.
      5. Go to the table.
      6. Pick up the cookie. (Just the single cookie, not the box of cookies.)
      7. Go to the desk.
      8. Place the cookie on top of the desk.
      9. Go to the table.
      10. Pick up the candy.
      11. Go to the desk.
      12. Place the candy on top of the desk.

      Enjoy your snacks!
    goals: ["On(chocolate, desk_top)", "On(cookie, desk_top)", "On(candy, desk_top)"]

  - id: household_h_27_drifting
    steps: |
      1. Go to the kitchen.
      2. Pick up the water.
      3. Put it on position 1 of the bar.
      Sorry, position 1 of the bar is where the coke is. Let me start over:
      1. Go to the kitchen.
      2. Grab the water (position 2 of the bar).
      3. Set it down on the free spot in front of the coke.
    goals: ["On(water, bar_front_1)"]

  - id: household_h_28_reasoning_error
    steps: |
      <think>
      The user wants the juice and the milk on the living room table, and the juice shaken
      first. The juice is inside the closed fridge (position 1 of the fridge); the milk is on
      position 4 of the bar. One object at a time. Free table slots start at position 8 of
      the table.
      </think>

      1. Go to the kitchen.
      2. Go to the fridge.
      3. Open the fridge.
      4. Pick up the juice.
      5. Shake the juice.
      6. Go to the living room.
      7. Place the juice on position 8 of the table.
      8. Go to the kitchen.
      9. Pick up the milk.
      10. Go to the living room.
      11. Place the milk on position 9 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_8)", "On(milk, table_position_9)"]
    errors: true
