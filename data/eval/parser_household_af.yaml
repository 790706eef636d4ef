scene: scenes/household_service.xml
lists:
  - id: household_af_01_terse
    steps: |
      1. Go to the kitchen.
      2. Pick up the coke.
      3. Go to the living room.
      4. Place it on position 8 of the table.
    goals: ["On(coke, table_position_8)"]
  - id: household_af_02_terse
    steps: |
      1. Pick up the chocolate.
      2. Go to the desk.
      3. Place it on the top of the desk.
      4. Go to the kitchen.
    goals: ["On(chocolate, desk_top)", "Near(kitchen)"]
  - id: household_af_03_terse_error
    errors: true
    steps: |
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
      4. Place it on the top of the counter.
      5. Pick up the beer.
    goals: ["Open(fridge)", "On(juice, counter_top)"]
  - id: household_af_04_terse
    steps: |
      1. Pick up object 4.
      2. Place it on position 14.
      3. Pick up object 2.
      4. Place it on position 33.
      5. Go to the table.
    goals: ["On(object_4, position_14)", "On(object_2, position_33)", "Near(table)"]
  - id: household_af_05_terse_error
    errors: true
    steps: |
      1. Pick up the nut.
      2. Place it on the sofa.
      3. Pick up the candy.
      4. Place it on position 9 of the table.
    goals: ["On(candy, table_position_9)"]
  - id: household_af_06_terse
    steps: |
      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the fridge.
      4. Open the fridge.
      5. Place the milk on position 2 of the fridge.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]
  - id: household_af_07_chatty
    steps: |
      Of course! Here is what I would do:

      1. Go to the kitchen. (The drinks are on the bar.)
      2. Pick up the water.
      3. Go to the living room.
      4. Place it on position 10 of the table. (That spot is free.)

      Let me know if you'd like anything else!
    goals: ["On(water, table_position_10)"]
  - id: household_af_08_chatty
    steps: |
      Sure, I can tidy that up for you:

      1. Pick up the box of cookies. [it's on position 7 of the table]
      2. Place it on position 13 of the table.
      3. Pick up the bread. [right next to it]
      4. Go to the kitchen.
      5. Place it on the top of the counter.

      Correction: step 2 should be "Place it on the top of the desk."

      That's it, have a nice day!
    goals: ["On(cookie_box, desk_top)", "On(bread, counter_top)"]
  - id: household_af_09_chatty
    steps: |
      I'd be happy to help, but you didn't say which drink you want, and there are several in the house.

      QUESTION: Which drink would you like: the coke, the water, the tea, the milk or the juice?
    goals: []
  - id: household_af_10_chatty_error
    errors: true
    steps: |
      No problem! Here's the plan:

      1. Go to the kitchen.
      2. Pick up the tea. (It's on position 3 of the bar.)
      3. Place it on the front of position 3 of the bar.
      4. Go to the shelf.
      5. Pick up the blue block. (It's on the shelf.)

      Hope that works for you!
    goals: ["On(tea, bar_front_3)"]
  - id: household_af_11_chatty_error
    errors: true
    steps: |
      Happy to help! Here are the steps:

      1. Pick up the candy. (From position 5 of the table.)
      2. Place it on the top of the desk.
      3. Wipe the top of the desk. (So it stays clean.)
      4. Go to the kitchen.

      Enjoy your candy!
    goals: ["On(candy, desk_top)", "Near(kitchen)"]
  - id: household_af_12_chatty
    steps: |
      Sure! Let's get the snacks arranged:

      1. Pick up the cookie. (position 3 of the table)
      2. Place it on position 15 of the table.
      3. Pick up the chocolate.
      4. Place it on position 16 of the table.

      Correction: step 3 should be "Pick up the potato chips."

      Everything should be set for your party now!
    goals: ["On(cookie, table_position_15)", "On(potato_chips, table_position_16)"]
  - id: household_af_13_markdown
    steps: |
      ### Steps

      1. **Pick up** the **green block**.
      2. **Place** it on **position 3 of layer 3**.
      3. **Go to** the **kitchen**.
    goals: ["On(object_2, position_33)", "Near(kitchen)"]
  - id: household_af_14_markdown
    steps: |
      | # | Action | Target |
      |---|--------|--------|
      | 1 | Go to | the kitchen |
      | 2 | Pick up | the milk |
      | 3 | Place on | the top of the counter |
      | 4 | Pick up | the coke |
      | 5 | Place on | the front of position 1 of the bar |
    goals: ["On(milk, counter_top)", "On(coke, bar_front_1)"]
  - id: household_af_15_markdown
    steps: |
      ```json
      ["Go to the shelf",
       "Pick up the yellow block",
       "Place it on position 4 of layer 2",
       "Pick up object 6",
       "Place it on position 15"]
      ```
    goals: ["On(object_4, position_24)", "On(object_6, position_15)"]
  - id: household_af_16_markdown_error
    errors: true
    steps: |
      ## Plan

      - **1.** Go to the kitchen.
      - **2.** Pick up the box.
        - it is on position 5 of the bar
      - **3.** Go to the living room.
      - **4.** Place it on a free position of the table.
        - any free one is fine
      - **5.** Go to the kitchen.
      - **6.** Pick up the water.
      - **7.** Place it on the top of the counter.
    goals: ["On(water, counter_top)"]
  - id: household_af_17_markdown_error
    errors: true
    steps: |
      ```
      1. Go to the kitchen.
      2. Pick up the tea.
      3. Place it in the microwave.
      4. Go to the living room.
      5. Pick up the nut.
      6. Place it on position 1 of layer 3.
      ```
    goals: ["On(nut, position_31)"]
  - id: household_af_18_drifting
    steps: |
      1. go to kitchen, grab coke
      2. back to living_room, put coke on table_position_12
      3. [object_3] -> position_22
    goals: ["On(coke, table_position_12)", "On(object_3, position_22)"]
  - id: household_af_19_drifting
    steps: |
      1. go too the kitchen
      2. grab the milk an put it on the countr top
      3. then go bak to the livng room
    goals: ["On(milk, counter_top)", "Near(living_room)"]
  - id: household_af_20_drifting
    steps: |
      1. go to the fridge and open it
      2. move the juice from the fridge to the top of the desk
      3. pick up the cookie, sorry, the box of cookies
      4. set it down on position 17 of the table
    goals: ["Open(fridge)", "On(juice, desk_top)", "On(cookie_box, table_position_17)"]
  - id: household_af_21_drifting_error
    errors: true
    steps: |
      1. goto kitchen
      2. open fridge
      3. take water, drop it on position 2 of the fridge
      4. grab the apple
    goals: ["Open(fridge)", "On(water, fridge_position_2)"]
  - id: household_af_22_drifting_error
    errors: true
    steps: |
      1. Pick up the bread.
      2. Place it on the top of the desk.
      Sorry, ignore that, here is the correct list:
      1. pick up the candy
      2. put it on position 4
      3. pick up the bread
      4. put it on position 18 of the table
    goals: ["On(bread, table_position_18)"]
  - id: household_af_23_drifting_error
    errors: true
    steps: |
      1. go to the bar, grab the tea and set it down in front of the milk (front of position 4 of the bar)
      2. throw the box away
      3. go back to the living room
    goals: ["On(tea, bar_front_4)", "Near(living_room)"]
  - id: household_af_24_reasoning
    steps: |
      <think>
      The juice is inside the fridge, which is closed, so the robot must open it first.
      Then it brings the juice to the table in the living room; position 13 is free.
      </think>
      1. Go to the kitchen.
      2. Open the fridge.
      3. Pick up the juice.
      4. Go to the living room.
      5. Place it on position 13 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_13)"]
  - id: household_af_25_reasoning
    steps: |
      Plan: bring the potato chips to the kitchen counter, then fetch the milk and keep
      holding it for the user.

      Final answer:
      1. Go to the table.
      2. Pick up the potato chips.
      3. Go to the kitchen.
      4. Place them on the top of the counter.
      5. Go to the bar.
      6. Pick up the milk.
    goals: ["On(potato_chips, counter_top)", "Holding(milk)"]
  - id: household_af_26_reasoning
    steps: |
      <think>
      The user asked: "bring me the block". There are six blocks on the shelf: two red,
      one green, two blue, one yellow. I can't tell which one they want.
      </think>
      QUESTION: Which block should I bring you?
    goals: []
  - id: household_af_27_reasoning_error
    errors: true
    steps: |
      Analysis: the coke should go to the coffee table for the guest, and the cookie
      should move to a free position of the table.

      Answer:
      1. Go to the kitchen.
      2. Pick up the coke.
      3. Go to the living room.
      4. Place it on the coffee table.
      5. Pick up the cookie.
      6. Place it on position 14 of the table.
    goals: ["On(cookie, table_position_14)"]
  - id: household_af_28_reasoning_error
    errors: true
    steps: |
      Reasoning: the user wants warm milk and the red block from the top layer moved
      down to layer 2. Position 5 of layer 2 is free.

      Final answer:
      1. Heat the milk.
      2. Go to the shelf.
      3. Pick up the red block from position 2 of layer 3.
      4. Place it on position 5 of layer 2.
    goals: ["On(object_5, position_25)"]
