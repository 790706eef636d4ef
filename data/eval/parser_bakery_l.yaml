scene: eval/parser_maps/bakery.xml
lists:
  - id: bakery_l_01_terse
    steps: |
      1. Go to the oven.
      2. Open the oven.
      3. Pick up the bread rolls.
      4. Go to the cooling rack.
      5. Place the bread rolls on shelf 1 of the cooling rack.
    goals: ["Open(oven)", "On(bread_rolls, rack_shelf_1)"]

  - id: bakery_l_02_terse
    steps: |
      1. Go to the window sill.
      2. Pick up the open sign.
      3. Go to the sales counter.
      4. Place the open sign on counter top.
    goals: ["On(open_sign, counter_top)"]

  - id: bakery_l_03_terse_error
    errors: true
    steps: |
      1. Go to the work table.
      2. Pick up the baking tray.
      3. Go to the oven.
      4. Open the oven.
      5. Place the baking tray on the upper rack of the oven.
    goals: ["Open(oven)"]

  - id: bakery_l_04_terse
    steps: |
      1. Go to the sales counter.
      2. Pick up the stand.
      3. Place the stand on the return tray.
      4. Pick up the cover.
      5. Go to the window sill.
      6. Place the cover on the window sill.
    goals: ["On(cake_stand, return_tray)", "On(cake_cover, window_sill)"]

  - id: bakery_l_05_terse_error
    errors: true
    steps: |
      1. Go to the packing bench.
      2. Pick up the bag of flour.
      3. Go to the storeroom.
    goals: ["Holding(flour_bag)"]

  - id: bakery_l_06_terse
    steps: |
      QUESTION: Which mixing bowl should go in the oven, the white one on the work table or the blue one on the cooling rack?
    goals: []

  - id: bakery_l_07_chatty
    steps: |
      Absolutely! Here's the plan:

      1. Go to the display case.
      2. Open the display case. (It's closed right now.)
      3. Pick up the cheesecake. [on position 1 of the display case]
      4. Go to the sales counter.
      5. Place the cheesecake on the top of the sales counter.

      The customer can take it from there. Enjoy!
    goals: ["Open(display_case)", "On(cheesecake, counter_top)"]

  - id: bakery_l_08_chatty_error
    errors: true
    steps: |
      Sure! Getting things ready for baking:

      1. Go to the oven.
      2. Preheat the oven to 220 °C. (So it's hot by the time the tray goes in.)
      3. Go to the work table.
      4. Pick up the silver baking tray.
      5. Place it on position 5 of the work table. [the spot closest to the oven]

      Happy baking! 🥖
    goals: ["On(tray_silver, work_position_5)"]

  - id: bakery_l_09_chatty
    steps: |
      Sure! I'll bring the rolling pin over to you:

      1. Go to the cooling rack.
      2. Pick up the rolling pin. (It's on shelf 3 of the cooling rack.)
      3. Go to the shop.

      See you in a moment with the rolling pin!
    goals: ["Holding(rolling_pin)", "Near(shop)"]

  - id: bakery_l_10_chatty_error
    errors: true
    steps: |
      Of course! Let's fill up the display case:

      1. Go to the display case.
      2. Open the display case.
      3. Go to the bread shelf.
      4. Pick up the croissants. (I'm assuming they're with the other bread.)
      5. Go to the display case.
      6. Place them on position 3 of the display case.

      Your croissants will look lovely in there! 🥐
    goals: ["Open(display_case)"]

  - id: bakery_l_11_chatty
    steps: |
      Happy to help! Moving the loaves down to the bottom layer:

      1. Go to the bread shelf.
      2. Pick up the sourdough loaf. (slot 1 of the top layer)
      3. Place it on slot 2 of the bottom layer.
      4. Pick up the baguette. (slot 2 of the top layer)
      5. Place it on slot 3 of the bottom layer.

      Correction: step 5 should be "Place it on slot 4 of the bottom layer." so the two loaves aren't squeezed together.

      The top layer will then be empty and ready for the fresh batch. 😊
    goals: ["On(sourdough, bottom_slot_2)", "On(baguette, bottom_slot_4)"]

  - id: bakery_l_12_markdown
    steps: |
      ### Delivery order: cheesecake

      | Step | Action  | Object         | Destination    |
      |------|---------|----------------|----------------|
      | 1    | Go to   | –              | delivery crate |
      | 2    | Open    | delivery crate | –              |
      | 3    | Go to   | –              | display case   |
      | 4    | Open    | display case   | –              |
      | 5    | Pick up | cheesecake     | –              |
      | 6    | Go to   | –              | delivery crate |
      | 7    | Place   | cheesecake     | delivery crate |
    goals: ["Open(delivery_crate)", "Open(display_case)", "On(cheesecake, delivery_crate)"]

  - id: bakery_l_13_markdown_error
    errors: true
    steps: |
      **Steps (JSON):**

      ```json
      [
        "Go to the cooling rack.",
        "Pick up the rolling pin.",
        "Go to the work table.",
        "Place the rolling pin on position 5 of the work table.",
        "Go to the cooling rack.",
        "Pick up the mixing bowl.",
        "Go to the work table.",
        "Place the mixing bowl on the work table."
      ]
      ```
    goals: ["On(rolling_pin, work_position_5)"]

  - id: bakery_l_14_markdown
    steps: |
      ## End-of-day plan

      ### Sign
      1. **Go to** the window sill.
      2. **Pick up** the open sign.
      3. **Go to** the sales counter.
      4. **Place** it on the **top of the sales counter**.

      ### Card reader
      5. **Pick up** the card reader.
         - *it gets charged overnight*
      6. **Go to** the packing bench.
      7. **Place** it on the **top of the packing bench**.
    goals: ["On(open_sign, counter_top)", "On(card_reader, bench_top)"]

  - id: bakery_l_15_markdown_error
    errors: true
    steps: |
      ## 1. Display case
      ```
      1.1 Go to the display case.
      1.2 Open the display case.
      ```

      ## 2. Cleaning
      ```
      2.1 Wipe position 3 of the display case.
      ```

      ## 3. Restocking
      ```
      3.1 Go to the delivery crate.
      3.2 Open the delivery crate.
      3.3 Pick up the birthday cake.
      3.4 Go to the display case.
      3.5 Place it on position 3 of the display case.
      ```
    goals: ["Open(display_case)", "Open(delivery_crate)", "On(birthday_cake, display_position_3)"]

  - id: bakery_l_16_markdown
    steps: |
      | Steps |
      |-------|
      | Go to the oven. |
      | Open the oven. |
      | Go to the work table. |
      | Pick up the black baking tray. |
      | Go to the oven. |
      | Place it on the upper rack of the oven. |
    goals: ["Open(oven)", "On(tray_black, oven_upper)"]

  - id: bakery_l_17_markdown
    steps: |
      **Clearing the work table onto the cooling rack**

      - **Bread knife**
        - Go to the work table.
        - Pick up the bread knife.
        - Go to the cooling rack.
        - Place it on shelf 1 of the cooling rack.
      - **White mixing bowl**
        - Go to the work table.
        - Pick up the white mixing bowl.
        - Go to the cooling rack.
        - Place it on shelf 2 of the cooling rack.
      - **Black baking tray**
        - Go to the work table.
        - Pick up the black baking tray.
        - Go to the cooling rack.
        - Place it on shelf 3 of the cooling rack.
    goals: ["On(bread_knife, rack_shelf_1)", "On(bowl_white, rack_shelf_2)", "On(tray_black, rack_shelf_3)"]

  - id: bakery_l_18_drifting
    steps: |
      1. go kitchen, grab bowl_blue (blue mixing bowl) from rack_shelf_2 -> carry to work_table, set down on work_position_5
      2. after that fetch bread_knife and stow it on rack_shelf_3
    goals: ["On(bowl_blue, work_position_5)", "On(bread_knife, rack_shelf_3)"]

  - id: bakery_l_19_drifting_error
    errors: true
    steps: |
      1. go to the sales counter
      2. get the tip jar and the card reader, put them both away on the bottom layer
      3. go to the work table and grab the tray, stow it on shelf 1 of the cooling rack
    goals: ["On(tip_jar, bottom_layer)", "On(card_reader, bottom_layer)"]

  - id: bakery_l_20_drifting
    steps: |
      1. Go to the delivery bay.
      2. Pick up the label printer.
      3. Go to the shop.

      Hmm, scratch that, I forgot where it should go. Restarting:

      1. Go to the packing bench.
      2. Pick up the label printer.
      3. Go to the sales counter.
      4. Set the printer down on the top of the sales counter.
    goals: ["On(label_printer, counter_top)"]

  - id: bakery_l_21_drifting_error
    errors: true
    steps: |
      1. go to the bread shelf
      2. pick up the sourdouhg loaf and put it on the top of the sales counter
      3. go to display case and open the case
      4. pick the apple pie and place it on position 3 of the display case
    goals: ["On(sourdough, counter_top)", "Open(display_case)"]

  - id: bakery_l_22_drifting
    steps: |
      1. go to work table, pick up black baking tray -- sorry, the silver baking tray -- and put it on shelf 1 of the cooling rack
      2. go to bread shelf; get the rye loaf, place it in the free spot next to the baguette
    goals: ["On(tray_silver, rack_shelf_1)", "On(rye_loaf, top_slot_3)"]

  - id: bakery_l_23_drifting_error
    errors: true
    steps: |
      1. Go to the delivery bay
      2. Plug in the charger.
      3. take the bag of flour to the kitchen, drop it on position 5 of the work table
      4. go back to the shop
    goals: ["On(flour_bag, work_position_5)", "Near(shop)"]

  - id: bakery_l_24_reasoning
    steps: |
      <think>
      The birthday cake is inside the delivery crate in the delivery bay, and the crate is closed, so I have to open it first. Then carry the cake to the shop. The top of the sales counter still has free space next to the stand and the cover.
      </think>

      Final answer:
      1. Go to the delivery crate.
      2. Open the delivery crate.
      3. Pick up the birthday cake.
      4. Go to the sales counter.
      5. Place the birthday cake on the top of the sales counter.
    goals: ["Open(delivery_crate)", "On(birthday_cake, counter_top)"]

  - id: bakery_l_25_reasoning_error
    errors: true
    steps: |
      Reasoning: The charger for the card reader is lying on the packing bench in the delivery bay. It belongs at the till in the shop, so the robot carries it there and puts it on the counter top.

      Answer:
      1. Go to the packing bench.
      2. Pick up the charger.
      3. Go to the till.
      4. Place the charger on the top of the sales counter.
    goals: ["On(charger, counter_top)"]

  - id: bakery_l_26_reasoning
    steps: |
      <think>
      The user says "put the tray in the oven". There are two baking trays on the work table, a black one and a silver one, and the return tray is a place, not something to carry. I can't tell which tray is meant, so I should ask.
      </think>
      QUESTION: Which baking tray should go in the oven, the black one or the silver one?
    goals: []

  - id: bakery_l_27_reasoning_error
    errors: true
    steps: |
      Analysis: The box of cupcakes is on position 2 of the display case, which is closed. The delivery crate in the delivery bay is closed too. A delivery needs a label, and the label printer is on the packing bench.

      Final answer:
      1. Go to the packing bench.
      2. Print a delivery label with the label printer.
      3. Go to the delivery crate.
      4. Open the delivery crate.
      5. Go to the display case.
      6. Open the display case.
      7. Pick up the box of cupcakes.
      8. Go to the delivery crate.
      9. Place the box of cupcakes in the delivery crate.
    goals: ["Open(delivery_crate)", "Open(display_case)", "On(cupcake_box, delivery_crate)"]

  - id: bakery_l_28_reasoning
    steps: |
      Reasoning: The breads are the sourdough loaf and the baguette on the top layer of the bread shelf, the rye loaf on the bottom layer, and the bread rolls in the oven, which is closed. All of them go on the top of the sales counter for the morning display, one at a time.

      1. Go to the bread shelf.
      2. Pick up the sourdough loaf.
      3. Go to the sales counter.
      4. Place it on the top of the sales counter.
      5. Go to the bread shelf.
      6. Pick up the baguette.
      7. Go to the sales counter.
      8. Place it on the top of the sales counter.
      9. Go to the bread shelf.
      10. Pick up the rye loaf.
      11. Go to the sales counter.
      12. Place it on the top of the sales counter.
      13. Go to the oven.
      14. Open the oven.
      15. Pick up the bread rolls.
      16. Go to the sales counter.
      17. Place the bread rolls on the top of the sales counter.
    goals: ["On(sourdough, counter_top)", "On(baguette, counter_top)", "On(rye_loaf, counter_top)", "Open(oven)", "On(bread_rolls, counter_top)"]
