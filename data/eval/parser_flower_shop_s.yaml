scene: eval/parser_maps/flower_shop.xml
lists:
  - id: flower_shop_s_01_terse
    steps: |
      1. Go to the workroom.
      2. Pick up the red rose.
      3. Go to the display table.
      4. Place it on position 2 of the display table.
      5. Go to the work bench.
      6. Pick up the blue vase.
      7. Go to the display table.
      8. Place it on position 4 of the display table.
    goals: ["On(red_rose, display_position_2)", "On(blue_vase, display_position_4)"]

  - id: flower_shop_s_02_terse
    steps: |
      1. Go to the workroom.
      2. Pick up the bunch of tulips.
      3. Go to the cooler.
      4. Open the cooler.
      5. Place it on position 4 of the cooler.
      6. Go to the shop floor.
    goals: ["Open(cooler)", "On(tulips, cooler_position_4)", "Near(shop_floor)"]

  - id: flower_shop_s_03_terse
    steps: |
      1. Go to the wrapping station.
      2. Pick up paper roll.
      3. Go to the work bench.
      4. Place it on bench position 5.
      5. Go to bucket 2.
      6. Pick up white rose.
      7. Go to the delivery shelf.
      8. Place it on delivery slot 1.
    goals: ["On(paper_roll, bench_position_5)", "On(white_rose, delivery_slot_1)"]

  - id: flower_shop_s_04_terse_error
    errors: true
    steps: |
      1. Go to the sales counter.
      2. Pick up the card.
      3. Go to the wrapping station.
      4. Place it on the top of the wrapping station.
      5. Pick up the rose.
    goals: ["On(card, wrapping_top)"]

  - id: flower_shop_s_05_terse_error
    errors: true
    steps: |
      1. Go to the work bench.
      2. Pick up the spray.
      3. Go to the window ledge.
      4. Place it on the window ledge.
      5. Water the cactus.
      6. Pick up the candle.
    goals: ["On(spray, window_ledge)"]

  - id: flower_shop_s_06_terse
    steps: |
      1. Go to the supply cabinet.
      2. Open the supply cabinet.
      3. Pick up the pot.
      4. Go to the work bench.
      5. Place it on position 6 of the work bench.
      6. Pick up the brush.
      7. Go to the shop floor.
    goals: ["Open(supply_cabinet)", "On(pot, bench_position_6)", "Holding(brush)", "Near(shop_floor)"]

  - id: flower_shop_s_07_chatty
    steps: |
      Sure! Here's how the robot can get the wedding order ready:

      1. Go to the cooler. (It's on the shop floor.)
      2. Open the cooler. (The glass doors slide open.)
      3. Pick up the bridal bouquet. (It's on position 3 of the cooler.)
      4. Go to the delivery shelf.
      5. Place it on slot 3 of the delivery shelf. (Next to the delivery box.)
      6. Go to the sales counter.
      7. Pick up the card.
      8. Go to the delivery shelf.
      9. Place it on slot 4 of the delivery shelf.

      The order is now ready for the courier!
    goals: ["Open(cooler)", "On(bouquet, delivery_slot_3)", "On(card, delivery_slot_4)"]

  - id: flower_shop_s_08_chatty
    steps: |
      Happy to help! Here are the steps:

      1. Go to the wrapping station.
      2. Pick up the tape. (It's the transparent one.)
      3. Go to the work bench.
      4. Place it on position 5 of the work bench.
      5. Go to the wrapping station.
      6. Pick up the red ribbon.
      7. Go to the work bench.
      8. Place it on position 5 of the work bench.

      Correction: step 8 should be "Place it on position 6 of the work bench." (Position 5 already has the tape.)

      Let me know if you need anything else!
    goals: ["On(tape, bench_position_5)", "On(red_ribbon, bench_position_6)"]

  - id: flower_shop_s_09_chatty
    steps: |
      I'd love to help! There are two roses in the shop, a red one in bucket 1 and a white one in bucket 2, and I'm not sure which one should be wrapped.

      QUESTION: Should I take the red rose or the white rose to the wrapping station?
    goals: []

  - id: flower_shop_s_10_chatty_error
    errors: true
    steps: |
      Of course! Here's the plan:

      1. Go to the display table.
      2. Pick up the cactus. (Position 1 of the display table.)
      3. Go to the window ledge.
      4. Place it on the window ledge. (It likes the sun.)
      5. Go to the greenhouse. (To check on the new plants.)
      6. Pick up the wreath.
      7. Go to the sales counter.
      8. Place it on the top of the sales counter.
      9. Sweep the floor.

      That's everything, have a nice day!
    goals: ["On(cactus, window_ledge)", "On(wreath, counter_top)"]

  - id: flower_shop_s_11_chatty_error
    errors: true
    steps: |
      Sure thing! To get the customer's order ready:

      1. Go to the cooler.
      2. Open the cooler.
      3. Pick up the lily. (Position 2 of the cooler.)
      4. Go to the sales counter.
      5. Place it on the top of the sales counter. (For the customer to pick up.)
      6. Move the flower from the bucket to the sales counter as well. (It goes with the lily.)
      7. Pick up the daisies.

      Hope that helps!
    goals: ["Open(cooler)", "On(lily, counter_top)"]

  - id: flower_shop_s_12_chatty
    steps: |
      Here's the plan for the delivery:

      1. Go to the delivery shelf.
      2. Pick up the delivery box. (Slot 2.)
      3. Go to the wrapping station.
      4. Place it on the top of the wrapping station. (So it can be packed.)
      5. Go to the sales counter.
      6. Pick up the cooler bag.
      7. Go to the delivery shelf.
      8. Place it on slot 2 of the delivery shelf. (Where the box was.)

      Correction: step 8 should be "Place it on slot 1 of the delivery shelf."

      Let me know when the courier arrives!
    goals: ["On(delivery_box, wrapping_top)", "On(cooler_bag, delivery_slot_1)"]

  - id: flower_shop_s_13_markdown
    steps: |
      ## Morning routine

      **Supplies**
      1. Go to the **supply cabinet**.
      2. Open the **supply cabinet**.

      **Ribbon**
      3. Go to the **wrapping station**.
      4. Open the **drawer of the wrapping station**.
      5. Pick up the **gold ribbon**.
      6. Go to the **work bench**.
      7. Place it on **position 5 of the work bench**.
    goals: ["Open(supply_cabinet)", "Open(wrapping_drawer)", "On(gold_ribbon, bench_position_5)"]

  - id: flower_shop_s_14_markdown
    steps: |
      | Step | Action | Object / place |
      |------|---------|---------------------------------|
      | 1 | Go to | bucket 1 |
      | 2 | Pick up | red rose |
      | 3 | Go to | cooler |
      | 4 | Open | cooler |
      | 5 | Place | position 4 of the cooler |
      | 6 | Go to | bucket 3 |
      | 7 | Pick up | sunflower |
      | 8 | Go to | display table |
      | 9 | Place | position 2 of the display table |
      | 10 | Go to | shop floor |
    goals: ["Open(cooler)", "On(red_rose, cooler_position_4)", "On(sunflower, display_position_2)", "Near(shop_floor)"]

  - id: flower_shop_s_15_markdown_error
    errors: true
    steps: |
      ```json
      [
        {"step": 1, "action": "go to", "target": "work bench"},
        {"step": 2, "action": "pick up", "target": "pair of scissors"},
        {"step": 3, "action": "go to", "target": "wrapping station"},
        {"step": 4, "action": "place", "target": "top of the wrapping station"},
        {"step": 5, "action": "cut", "target": "red ribbon"},
        {"step": 6, "action": "pick up", "target": "stapler"}
      ]
      ```
    goals: ["On(scissors, wrapping_top)"]

  - id: flower_shop_s_16_markdown
    steps: |
      ### Restock the display

      1. **Vase**
         - Go to the work bench.
         - Pick up the blue vase.
         - Go to the display table.
         - Place it on position 2 of the display table.
      2. **Flowers**
         - Go to the cooler.
         - Open the cooler.
         - Pick up the orchid.
         - Go to the display table.
         - Place it on position 4 of the display table.
    goals: ["On(blue_vase, display_position_2)", "Open(cooler)", "On(orchid, display_position_4)"]

  - id: flower_shop_s_17_markdown_error
    errors: true
    steps: |
      **Plan**

      ```
      1. Go to the window ledge.
      2. Pick up the wreath.
      3. Go to the delivery shelf.
      4. Place it on slot 4 of the delivery shelf.
      5. Put the watering can on position 7 of the work bench.
      6. Go to the back door.
      ```
    goals: ["On(wreath, delivery_slot_4)"]

  - id: flower_shop_s_18_drifting
    steps: |
      1. go_to(bucket_1)
      2. pick(red_rose)
      3. go_to(delivery_shelf)
      4. place(red_rose, delivery_slot_3)
      5. go_to(shop_floor)
    goals: ["On(red_rose, delivery_slot_3)", "Near(shop_floor)"]

  - id: flower_shop_s_19_drifting
    steps: |
      1. fetch the spray from the work bench and carry it over to the window ledge, set it down there
      2. open the drawer of the wrapping station, then take the brush from the bench and drop it in the drawer
      3. go back to the shop floor
    goals: ["On(spray, window_ledge)", "Open(wrapping_drawer)", "On(brush, wrapping_drawer)", "Near(shop_floor)"]

  - id: flower_shop_s_20_drifting_error
    errors: true
    steps: |
      1. go to the cooler and opne it
      2. take out the lilly and put it on top of the sales countr
      3. grab the green one and bring it to the work bench
      4. go to the shop flor
    goals: ["Open(cooler)", "On(lily, counter_top)", "Near(shop_floor)"]

  - id: flower_shop_s_21_drifting_error
    errors: true
    steps: |
      Steps:
      1. Pick up the white vase
      2. Place it on
      Let me redo this properly.
      1. Go to the display table.
      2. Pick up the vase on position 3 of the display table.
      3. Go to the wrapping station.
      4. Set it down on the top of the wrapping station.
      5. fetch the gift bag and put it beside the vase
    goals: ["On(white_vase, wrapping_top)"]

  - id: flower_shop_s_22_drifting
    steps: |
      1. open cooler + grab the orchid
      2. put it in the free spot between the cactus and the white vase
      3. then the bunch of tulips too, take them to cooler position 4
      4. back to shop floor
    goals: ["Open(cooler)", "On(orchid, display_position_2)", "On(tulips, cooler_position_4)", "Near(shop_floor)"]

  - id: flower_shop_s_23_drifting_error
    errors: true
    steps: |
      1) Go to the work bench & grab the pair of scissors
      2) Trim the red rose with them
      3) put the scissors back on position 2 of the work bench
      4) bring the white rose to the delivery van
      5) go to the shop floor
    goals: ["On(scissors, bench_position_2)", "Near(shop_floor)"]

  - id: flower_shop_s_24_reasoning
    steps: |
      <think>
      The customer wants the white rose and a ribbon ready at the sales counter. The white rose is in bucket 2 in the workroom; the red ribbon is on the top of the wrapping station. The card is already on the counter.
      </think>
      1. Go to bucket 2.
      2. Pick up the white rose.
      3. Go to the sales counter.
      4. Place it on the top of the sales counter.
      5. Go to the wrapping station.
      6. Pick up the red ribbon.
      7. Go to the sales counter.
      8. Place it on the top of the sales counter.
    goals: ["On(white_rose, counter_top)", "On(red_ribbon, counter_top)"]

  - id: flower_shop_s_25_reasoning
    steps: |
      Analysis: The cooler bag is on the top of the sales counter. It should be chilled in the cooler before the delivery, and the cooler is closed. The delivery box is on slot 2 of the delivery shelf.

      Plan: open the cooler, put the cooler bag inside it, then bring the delivery box to the sales counter.

      Final answer:
      1. Go to the cooler.
      2. Open the cooler.
      3. Go to the sales counter.
      4. Pick up the cooler bag.
      5. Go to the cooler.
      6. Place it in the cooler.
      7. Go to the delivery shelf.
      8. Pick up the delivery box.
      9. Go to the sales counter.
      10. Place it on the top of the sales counter.
    goals: ["Open(cooler)", "On(cooler_bag, cooler)", "On(delivery_box, counter_top)"]

  - id: flower_shop_s_26_reasoning
    steps: |
      Reasoning: The user asks me to "put the flowers in the vase". There are two vases, a blue one on the work bench and a white one on the display table, and several flowers in the buckets and in the cooler. I cannot tell which vase is meant.

      Answer:
      QUESTION: Which vase should the flowers go to, the blue one on the work bench or the white one on the display table?
    goals: []

  - id: flower_shop_s_27_reasoning_error
    errors: true
    steps: |
      <think>
      Prepare the delivery: the bridal bouquet goes to the wrapping station and gets wrapped, and the gift tag goes to the delivery shelf.
      </think>
      Answer:
      1. Go to the cooler.
      2. Open the cooler.
      3. Pick up the bridal bouquet.
      4. Go to the wrapping station.
      5. Place it on the top of the wrapping station.
      6. Wrap the bridal bouquet in the roll of wrapping paper.
      7. Pick up the gift tag.
      8. Place the gift tag on slot 1 of the delivery shelf.
    goals: ["Open(cooler)", "On(bouquet, wrapping_top)"]

  - id: flower_shop_s_28_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants some decorations on the display table. The bow lies in the closed drawer of the wrapping station, so open it first. Then a ribbon, and the cactus goes outside.
      </think>
      Final answer:
      1. Go to the wrapping station.
      2. Open the drawer of the wrapping station.
      3. Pick up the bow.
      4. Go to the display table.
      5. Place it on position 2 of the display table.
      6. Move the ribbon to position 4 of the display table.
      7. Move the cactus to the back porch.
    goals: ["Open(wrapping_drawer)", "On(bow, display_position_2)"]
