scene: eval/parser_maps/hotel_suite.xml
lists:
  - id: hotel_suite_m_01_terse
    steps: |
      1. Go to the desk.
      2. Pick up the room key card.
      3. Go to the nightstand.
      4. Place the room key card on the nightstand.
    goals: ["On(key_card, nightstand)"]

  - id: hotel_suite_m_02_terse
    steps: |
      1. Go to the towel rack.
      2. Pick up the blue towel.
      3. Go to the bedroom.
      4. Place the blue towel on the bed.
    goals: ["On(towel_blue, bed)"]

  - id: hotel_suite_m_03_terse_error
    errors: true
    steps: |
      1. Go to the counter.
      2. Pick up the mug.
      3. Place it on position 4 of the counter.
      4. Pick up the coffee.
      5. Go to the side table.
      6. Place the coffee on the side table.
    goals: ["On(coffee, side_table)"]

  - id: hotel_suite_m_04_terse
    steps: |
      1. Go to the minibar.
      2. Open the minibar.
      3. Pick up the can of soda.
      4. Go to the coffee table.
      5. Place the can of soda on the coffee table.
    goals: ["Open(minibar)", "On(soda, coffee_table)"]

  - id: hotel_suite_m_05_terse
    steps: |
      1. Go to the bookshelf.
      2. Pick up the guest book.
      3. Place the guest book on upper shelf 3.
      4. Go to the desk.
      5. Pick up the desk lamp.
      6. Go to the bookshelf.
      7. Place the desk lamp on lower shelf 1.
    goals: ["On(guest_book, upper_shelf_3)", "On(desk_lamp, lower_shelf_1)"]

  - id: hotel_suite_m_06_terse_error
    errors: true
    steps: |
      1. Go to the wardrobe.
      2. Open the wardrobe.
      3. Pick up the spare blanket.
      4. Go to the bed.
      5. Place the spare blanket on the bed.
      6. Iron the white towel.
    goals: ["Open(wardrobe)", "On(blanket, bed)"]

  - id: hotel_suite_m_07_chatty
    steps: |
      Sure! Here's how the robot can get your coffee things ready:

      1. Go to the counter (in the kitchenette).
      2. Pick up the white mug.
      3. Go to the desk.
      4. Place the white mug on the top of the desk.
      5. Go to the counter.
      6. Pick up the coffee [it's at position 1 of the counter].
      7. Go to the desk.
      8. Place the coffee on the top of the desk.

      Now everything is on the desk for your morning brew ☕
    goals: ["On(mug_white, desk_top)", "On(coffee, desk_top)"]

  - id: hotel_suite_m_08_chatty_error
    errors: true
    steps: |
      Of course! Here's the plan:

      1. Go to the mirror cabinet.
      2. Open the mirror cabinet.
      3. Pick up the shampoo.
      4. Place it on the top of the vanity (right next to the soap).
      5. Pick up the hair dryer.
      6. Place the hair dryer on the top of the vanity.

      Everything you need after your shower will be by the sink!
    goals: ["Open(mirror_cabinet)", "On(hair_dryer, vanity_top)"]

  - id: hotel_suite_m_09_chatty
    steps: |
      Happy to help! There are two towels on the towel rack, a white one and a blue one.

      QUESTION: Would you like the white towel or the blue towel?
    goals: []

  - id: hotel_suite_m_10_chatty
    steps: |
      Sure thing! To move the fan next to the bed:

      1. Go to the desk.
      2. Pick up the fan (it's on the top of the desk).
      3. Go to the nightstand.
      4. Place the fan on the nightstand.

      That should keep you cool tonight. Sweet dreams!
    goals: ["On(fan, nightstand)"]

  - id: hotel_suite_m_11_chatty_error
    errors: true
    steps: |
      Great, let's tidy up!

      1. Go to the coffee table.
      2. Pick up the room service menu.
      3. Go to the desk.
      4. Place the room service menu on the top of the desk.
      5. Go to the balcony (to check for any dishes left outside).

      All done — the menu is back on the desk.
    goals: ["On(menu, desk_top)"]

  - id: hotel_suite_m_12_chatty
    steps: |
      Here's the plan!

      1. Go to the nightstand.
      2. Pick up the watch.
      3. Go to the bathroom.
      4. Place the watch on the top of the vanity.

      Wait — a watch is safer away from water. Correction: step 3 should be "Go to the desk" and step 4 should be "Place the watch on the top of the desk."
    goals: ["On(watch, desk_top)"]

  - id: hotel_suite_m_13_markdown
    steps: |
      ## Plan

      **Request:** put the kettle back on the counter.

      1. **Go to** the side table.
      2. **Pick up** the kettle.
      3. **Go to** the counter.
      4. **Place** the kettle on **position 4 of the counter**.
    goals: ["On(kettle, counter_position_4)"]

  - id: hotel_suite_m_14_markdown_error
    errors: true
    steps: |
      ### Steps

      | Step | Action  | Object / place                    |
      |------|---------|-----------------------------------|
      | 1    | Go to   | bookshelf                         |
      | 2    | Pick up | phone charger                     |
      | 3    | Go to   | nightstand                        |
      | 4    | Place   | phone charger on the nightstand   |
      | 5    | Turn on | desk lamp                         |
    goals: ["On(phone_charger, nightstand)"]

  - id: hotel_suite_m_15_markdown
    steps: |
      ```json
      [
        "Go to the minibar",
        "Open the minibar",
        "Pick up the bottle of water",
        "Go to the nightstand",
        "Place the bottle of water on the nightstand"
      ]
      ```
    goals: ["Open(minibar)", "On(water_bottle, nightstand)"]

  - id: hotel_suite_m_16_markdown_error
    errors: true
    steps: |
      ### Bathroom tidy-up

      - **Towel**
        1. Go to the towel rack.
        2. Pick up the towel.
        3. Go to the vanity.
        4. Place it on the top of the vanity.
      - **Glass**
        1. Pick up the glass.
        2. Go to the kitchenette.
        3. Place the glass on position 4 of the counter.
    goals: ["On(glass, counter_position_4)"]

  - id: hotel_suite_m_17_markdown
    steps: |
      **Plan**

      ```
      1. Go to the bed.
      2. Pick up the grey pillow.
      3. Go to the wardrobe.
      4. Open the wardrobe.
      5. Place the grey pillow on position 3 of the wardrobe.
      6. Go to the kitchenette.
      ```
    goals: ["Open(wardrobe)", "On(pillow_grey, wardrobe_position_3)", "Near(kitchenette)"]

  - id: hotel_suite_m_18_drifting
    steps: |
      1. go to minibar -> open minibar
      2. pick soda -> place on coffee_table
      3. pick water_bottle, put on nightstand
    goals: ["Open(minibar)", "On(soda, coffee_table)", "On(water_bottle, nightstand)"]

  - id: hotel_suite_m_19_drifting
    steps: |
      Steps:
      1. Go to desk, grab the room key card (key_card)
      2. carry it to the nightstand and set it down there
      3. then take the remote control (remote_control) from the nightstand
      4. drop the remote on the coffee table
    goals: ["On(key_card, nightstand)", "On(remote_control, coffee_table)"]

  - id: hotel_suite_m_20_drifting_error
    errors: true
    steps: |
      1. go to wardrobe and open it
      2. go to towel rack, grab the blue towel
      3. fold the white towel
      4. back to wardrobe, stow the blue towel at position 3 of the wardrobe
    goals: ["Open(wardrobe)", "On(towel_blue, wardrobe_position_3)"]

  - id: hotel_suite_m_21_drifting
    steps: |
      1. go to the bathroom
      2. pick up soap
      3. put soap on
      sorry, restarting:
      1. go to the vanity
      2. take the soap and the glass
      3. put them on the top of the desk
    goals: ["On(soap, desk_top)", "On(glass, desk_top)"]

  - id: hotel_suite_m_22_drifting_error
    errors: true
    steps: |
      1. go to the desk; grab the laptop
      2. slide it onto the bookshelf's lower shelf
      3. after that fetch phone charger from upper shelf and relocate it to the middle position of the upper shelf
    goals: ["On(phone_charger, upper_shelf_2)"]

  - id: hotel_suite_m_23_drifting_error
    errors: true
    steps: |
      1. go to kitchenette
      2. pick up the white one
      3. place it in the minibar
      4. then get the kettel from side table -> put on position 4 of counter
    goals: ["On(kettle, counter_position_4)"]

  - id: hotel_suite_m_24_reasoning
    steps: |
      <think>
      The hair dryer is in the mirror cabinet, which is closed. The wardrobe is closed too; positions 1 and 2 of the wardrobe hold the iron and the spare blanket, so position 3 is free. Both must be opened, and the wardrobe should be opened before the hair dryer is picked up, while the hand is still free.
      </think>
      1. Go to the wardrobe.
      2. Open the wardrobe.
      3. Go to the mirror cabinet.
      4. Open the mirror cabinet.
      5. Pick up the hair dryer.
      6. Go to the wardrobe.
      7. Place the hair dryer on position 3 of the wardrobe.
    goals: ["Open(wardrobe)", "Open(mirror_cabinet)", "On(hair_dryer, wardrobe_position_3)"]

  - id: hotel_suite_m_25_reasoning
    steps: |
      Plan: Clear the coffee table first: the vase goes to the free position 3 of the lower shelf and the room service menu to the desk. Then the user wants the watch brought to them, so the robot finishes holding it.

      1. Go to the coffee table.
      2. Pick up the vase.
      3. Go to the bookshelf.
      4. Place the vase on position 3 of the lower shelf.
      5. Go to the coffee table.
      6. Pick up the room service menu.
      7. Go to the desk.
      8. Place the room service menu on the top of the desk.
      9. Go to the nightstand.
      10. Pick up the watch.
    goals: ["On(vase, lower_shelf_3)", "On(menu, desk_top)", "Holding(watch)"]

  - id: hotel_suite_m_26_reasoning_error
    errors: true
    steps: |
      Analysis: The user wants their valuables locked away. The watch is on the nightstand. The wardrobe is closed and position 3 of the wardrobe is free. The room also has a safe that should be opened.

      Final answer:
      1. Go to the nightstand.
      2. Pick up the watch.
      3. Go to the wardrobe.
      4. Open the wardrobe.
      5. Place the watch on position 3 of the wardrobe.
      6. Open the safe.
    goals: ["Open(wardrobe)", "On(watch, wardrobe_position_3)"]

  - id: hotel_suite_m_27_reasoning
    steps: |
      Reasoning: The user wants the coffee on the coffee table with the red mug next to it. "Coffee" is the object at position 1 of the counter; the "coffee table" is the place in the bedroom.

      Answer:
      1. Go to the counter.
      2. Pick up the coffee.
      3. Go to the coffee table.
      4. Place the coffee on the coffee table.
      5. Go to the counter.
      6. Pick up the red mug.
      7. Go to the coffee table.
      8. Place the red mug on the coffee table.
    goals: ["On(coffee, coffee_table)", "On(mug_red, coffee_table)"]

  - id: hotel_suite_m_28_reasoning_error
    errors: true
    steps: |
      <think>
      The user wants a glass and some ice by the bed. The glass is on the top of the vanity. There should be an ice bucket in the minibar, which is closed.
      </think>
      1. Go to the vanity.
      2. Pick up the glass.
      3. Go to the nightstand.
      4. Place the glass on the nightstand.
      5. Go to the minibar.
      6. Open the minibar.
      7. Pick up the ice bucket.
      8. Go to the nightstand.
      9. Place the ice bucket on the nightstand.
    goals: ["On(glass, nightstand)", "Open(minibar)"]
