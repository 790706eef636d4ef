scene: eval/parser_maps/pastry_counter.xml
lists:
  - id: pastry_counter_ag_01_terse
    steps: |
      1. Pick up the pink macaron.
      2. Place the pink macaron on position 6 of tray 1.
    goals: ["On(object_1, tray_1_position_6)"]
  - id: pastry_counter_ag_02_terse
    steps: |
      1. Pick up object 9.
      2. Place object 9 on tray 2 position 5.
      3. Pick up object 8.
      4. Place object 8 on tray 2 position 6.
    goals: ["On(object_9, tray_2_position_5)", "On(object_8, tray_2_position_6)"]
  - id: pastry_counter_ag_03_terse_error
    errors: true
    steps: |
      1. Pick up the cupcake.
      2. Place the cupcake on position 6 of tray 1.
      3. Pick up the cinnamon twist.
      4. Place the cinnamon twist on the cake stand.
    goals: ["On(object_6, cake_stand)"]
  - id: pastry_counter_ag_04_terse
    steps: |
      1. Open the glass case.
      2. Pick up the almond croissant.
      3. Place the almond croissant on position 4 of the glass case.
      4. Pick up the roll.
      5. Place the roll in the bread basket.
    goals: ["Open(glass_case)", "On(object_5, case_position_4)", "On(object_7, bread_basket)"]
  - id: pastry_counter_ag_05_terse_error
    errors: true
    steps: |
      1. Pick up the lemon tart.
      2. Place the lemon tart on tray 3.
      3. Open the warming drawer.
      4. Pick up the quiche.
    goals: ["Open(warming_drawer)", "Holding(object_14)"]
  - id: pastry_counter_ag_06_terse
    steps: |
      1. Pick up the cake.
      2. Place the cake on the weighing scale.
      3. Pick up the sourdough bread.
      4. Place the sourdough bread in the bread basket.
      5. Pick up the cake.
      6. Place the cake on the cake stand.
    goals: ["On(object_21, bread_basket)", "On(object_10, cake_stand)"]
  - id: pastry_counter_ag_07_chatty
    steps: |
      Sure! Here's how to set up the front of the counter:

      1. Pick up the place card. (it's on the serving ledge)
      2. Place the place card on position 6 of tray 2. [so customers can see it]
      3. Pick up the open sandwich.
      4. Place the open sandwich on position 4 of the serving ledge.

      Enjoy!
    goals: ["On(object_18, tray_2_position_6)", "On(object_19, ledge_position_4)"]
  - id: pastry_counter_ag_08_chatty
    steps: |
      Happy to help! To put the green macaron in the glass case:

      1. Open the glass case.
      2. Pick up the green macaron.
      3. Place the green macaron on position 3 of the glass case.

      Correction: step 3 should be "Place the green macaron on position 4 of the glass case", because position 3 already holds the fruit tart.
    goals: ["Open(glass_case)", "On(object_2, case_position_4)"]
  - id: pastry_counter_ag_09_chatty
    steps: |
      Thanks for the request! There are two macarons on tray 1, a pink one and a green one, so I'm not sure which one to box.

      QUESTION: Which macaron should go into the pastry box, the pink one or the green one?
    goals: []
  - id: pastry_counter_ag_10_chatty_error
    errors: true
    steps: |
      Of course! Here's the plan:

      1. Pick up the cake. (from the cake stand)
      2. Slice the cake into eight pieces. [the customer asked for a slice]
      3. Place the cake on the weighing scale.

      Let me know if the customer wants anything else!
    goals: ["On(object_10, scale)"]
  - id: pastry_counter_ag_11_chatty_error
    errors: true
    steps: |
      Alright, here we go:

      1. Pick up the brownie. (it should be in the glass case)
      2. Place the brownie on position 5 of tray 2.
      3. Pick up the scone.
      4. Place the scone on position 6 of tray 2. (next to the brownie)

      The tray will look great!
    goals: ["On(object_22, tray_2_position_6)"]
  - id: pastry_counter_ag_12_chatty
    steps: |
      Sure thing! Two quick moves:

      1. Pick up the place card.
      2. Place the place card on the cake stand. (next to the cake)
      3. Pick up the stamp. (the red one on the serving ledge)
      4. Place the stamp on position 1 of the serving ledge.

      That's all!
    goals: ["On(object_18, cake_stand)", "On(object_20, ledge_position_1)"]
  - id: pastry_counter_ag_13_markdown
    steps: |
      ## Steps

      1. **Open** the **warming drawer**.
      2. **Pick up** the **apple turnover**.
      3. **Place** the apple turnover on **position 3 of the warming drawer**.
    goals: ["Open(warming_drawer)", "On(object_8, drawer_position_3)"]
  - id: pastry_counter_ag_14_markdown
    steps: |
      | Step | Action | Object | Target |
      |------|--------|--------|--------|
      | 1 | Pick up | brown cupcake | - |
      | 2 | Place | brown cupcake | position 5 of tray 2 |
      | 3 | Pick up | white cupcake | - |
      | 4 | Place | white cupcake | position 6 of tray 2 |
    goals: ["On(object_4, tray_2_position_5)", "On(object_3, tray_2_position_6)"]
  - id: pastry_counter_ag_15_markdown
    steps: |
      ```json
      [
        {"step": 1, "action": "Open the pastry box"},
        {"step": 2, "action": "Pick up the truffle"},
        {"step": 3, "action": "Place the truffle on position 6 of tray 1"}
      ]
      ```
    goals: ["Open(pastry_box)", "On(object_16, tray_1_position_6)"]
  - id: pastry_counter_ag_16_markdown_error
    errors: true
    steps: |
      ### Restock

      - **Step 1:** Pick up the tart.
      - **Step 2:** Place the tart on the cake stand.
      - **Step 3:** Pick up the baguette.
        - it is in the bread basket
      - **Step 4:** Place the baguette on the cooling rack.
    goals: ["On(object_17, cooling_rack)"]
  - id: pastry_counter_ag_17_markdown_error
    errors: true
    steps: |
      ```
      1. Open the glass case.
      2. Pick up the cheesecake slice.
      3. Place the cheesecake slice in the fridge.
      4. Pick up the cinnamon twist.
      5. Place the cinnamon twist on position 4 of the glass case.
      ```
    goals: ["Open(glass_case)", "On(object_6, case_position_4)"]
  - id: pastry_counter_ag_18_drifting
    steps: |
      1. grab object_6
      2. drop it on tray_1_position_6
      3. take object_19 and set it down on ledge_position_4
    goals: ["On(object_6, tray_1_position_6)", "On(object_19, ledge_position_4)"]
  - id: pastry_counter_ag_19_drifting
    steps: |
      1. open the warmng drawer
      2. move the quiche from the warming drawer to positon 5 of tray 2 -- actually make that position 6 of tray 2
      3. pick up the pretzle and put it on the scale
    goals: ["Open(warming_drawer)", "On(object_14, tray_2_position_6)", "On(object_15, scale)"]
  - id: pastry_counter_ag_20_drifting_error
    errors: true
    steps: |
      1. Pick up the roll and put it in the bread basket.
      2. Wipe tray 2.
      3. Take the cinnamon twist, place it on position 2 of tray 2.
    goals: ["On(object_7, bread_basket)", "On(object_6, tray_2_position_2)"]
  - id: pastry_counter_ag_21_drifting_error
    errors: true
    steps: |
      1. take the donut from tray 1
      2. bring the donut to the cake stand
      3. ok now the brown cupcake -> tray 1 position 6
    goals: ["On(object_4, tray_1_position_6)"]
  - id: pastry_counter_ag_22_drifting
    steps: |
      Steps:
      1. Pick up the green macaron
      2. Place it next to
      Let me restart.
      1. Pick up the green macaron.
      2. Place it on the free position right after the almond croissant on tray 1.
      3. Pick up the open sandwich and place it where the green macaron was.
    goals: ["On(object_2, tray_1_position_6)", "On(object_19, tray_1_position_2)"]
  - id: pastry_counter_ag_23_drifting_error
    errors: true
    steps: |
      1. open [glass_case]
      2. pick up [object_11]
      3. place [object_11] on [tray_3_position_1]
      4. pick up [object_13] and place it on [case_position_4]
    goals: ["Open(glass_case)", "On(object_13, case_position_4)"]
  - id: pastry_counter_ag_24_reasoning
    steps: |
      <think>
      The user wants the savoury things kept warm. The quiche is already in the warming drawer;
      the open sandwich is on position 2 of the serving ledge. Position 3 of the warming drawer
      is free. The drawer is closed, so open it first.
      </think>
      1. Open the warming drawer.
      2. Pick up the open sandwich.
      3. Place the open sandwich on position 3 of the warming drawer.
    goals: ["Open(warming_drawer)", "On(object_19, drawer_position_3)"]
  - id: pastry_counter_ag_25_reasoning
    steps: |
      Analysis: The scone and the sourdough bread are on the cooling rack. The scone should go on tray 2, where position 5 is free, and the sourdough bread into the bread basket.
      Plan: move the scone first, then the bread.
      Final answer:
      1. Pick up the scone.
      2. Place the scone on position 5 of tray 2.
      3. Pick up the sourdough bread.
      4. Place the sourdough bread in the bread basket.
    goals: ["On(object_22, tray_2_position_5)", "On(object_21, bread_basket)"]
  - id: pastry_counter_ag_26_reasoning
    steps: |
      Reasoning: The customer wants "the cupcake" boxed. There is a white cupcake and a brown cupcake on tray 1, and I cannot tell which one is meant.
      Answer:
      QUESTION: Which cupcake should go into the pastry box, the white one or the brown one?
    goals: []
  - id: pastry_counter_ag_27_reasoning_error
    errors: true
    steps: |
      <think>
      The truffle is in the closed pastry box. Open it, take the truffle out and put it on the
      cake stand, dusted with cocoa.
      </think>
      Final answer:
      1. Open the pastry box.
      2. Pick up the truffle.
      3. Dust the truffle with cocoa.
      4. Place the truffle on the cake stand.
    goals: ["Open(pastry_box)", "On(object_16, cake_stand)"]
  - id: pastry_counter_ag_28_reasoning_error
    errors: true
    steps: |
      Reasoning: The stamp belongs on a tray, and the white cupcake should go to the free position of the serving ledge.
      Final answer:
      1. Pick up the stamp.
      2. Place the stamp on the tray.
      3. Pick up the white cupcake.
      4. Place the white cupcake on position 4 of the serving ledge.
    goals: ["On(object_3, ledge_position_4)"]
