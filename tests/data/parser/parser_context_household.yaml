# Development lists for issue 14 (written by the project; see parser_context_cargo.yaml).
scene: scenes/household_service.xml
lists:
  - id: ctx_house_01_blue_block_from_a_place
    steps: |
      1. Go to the shelf.
      2. Pick up the blue block from position 1 of layer 2.
      3. Place it on position 1 of the table.
    goals: ["On(object_3, table_position_1)"]
  - id: ctx_house_02_blue_block_at_a_place
    steps: |
      1. Go to the shelf.
      2. Grab the blue block at position 35.
      3. Go to the desk and put it on the top of the desk.
    goals: ["On(object_6, desk_top)"]
  - id: ctx_house_03_held_block_named_again
    steps: |
      1. Go to the shelf.
      2. Pick up the blue block on layer 3.
      3. Go to the table.
      4. Place the blue block on position 14 of the table.
    goals: ["On(object_6, table_position_14)"]
  - id: ctx_house_04_block_with_id
    steps: |
      1. Navigate to the shelf.
      2. Pick up the red block (object 5).
      3. Place it on position 3 of layer 1.
    goals: ["On(object_5, position_13)"]
  - id: ctx_house_05_verbs
    steps: |
      1. Head to the kitchen.
      2. Open the fridge.
      3. Grab the juice.
      4. Carry it to the table and drop it off on position 8 of the table.
    goals: ["Open(fridge)", "On(juice, table_position_8)"]
  - id: ctx_house_06_think_block_then_list
    steps: |
      <think>
      Milk is on the bar. I go to the bar, pick up the milk, and then go to the desk and place
      it on the top of the desk. Maybe the fridge? No, the desk.
      </think>
      1. Go to the bar.
      2. Pick up the milk.
      3. Go to the desk.
      4. Place the milk on the top of the desk.
    goals: ["On(milk, desk_top)"]
  - id: ctx_house_07_correction
    steps: |
      1. Go to the bar.
      2. Pick up the coke.
      3. Go to the table and place it on position 2 of the table. Wait, position 2 holds the bread. Instead: place it on position 9 of the table.
    goals: ["On(coke, table_position_9)"]
  - id: ctx_house_08_move_from_to
    steps: |
      1. Move the tea from the bar to the top of the counter.
    goals: ["On(tea, counter_top)"]
  - id: ctx_house_09_them
    steps: |
      1. Go to the table.
      2. Pick up the candy and the cookie and place them on the top of the desk.
    goals: ["On(candy, desk_top)", "On(cookie, desk_top)"]
  - id: ctx_house_10_chips_for_me
    steps: |
      1. Go to the table, please.
      2. Pick up the potato chips for me.
    goals: ["Holding(potato_chips)"]
  - id: ctx_house_11_unknown_object
    steps: |
      1. Go to the kitchen.
      2. Pick up the banana.
      3. Place it on the top of the counter.
    goals: []
    errors: true
  - id: ctx_house_12_ambiguous_red_block
    steps: |
      1. Go to the shelf.
      2. Pick up the red block.
    goals: []
    errors: true
  - id: ctx_house_13_json_object
    steps: |
      ```json
      {"steps": ["Go to the bar.", "Pick up the water.", "Go to the desk.", "Place it on the top of the desk."]}
      ```
    goals: ["On(water, desk_top)"]
  - id: ctx_house_14_it_after_a_place
    steps: |
      1. Go to the fridge and open it.
      2. Pick up the juice.
    goals: ["Open(fridge)", "Holding(juice)"]
  - id: ctx_house_15_unknown_place_after_go
    steps: |
      1. Pick up the milk.
      2. Then go to the garage.
    goals: ["Holding(milk)"]
    errors: true
  - id: ctx_house_16_preamble_that_fails
    steps: |
      I'll move the two snacks from the table to the desk.
      1. Pick up the nut.
      2. Place it on the top of the desk.
    goals: ["On(nut, desk_top)"]
  - id: ctx_house_17_lone_source_is_no_destination
    steps: |
      1. Go to the shelf.
      2. Relocate the green block from position 12 to the garage.
    goals: []
    errors: true
