# Development lists for issue 14 on a map with everyday-word names (tests/data/parser/
# corner_shop.xml; written by the project).
scene: ../tests/data/parser/corner_shop.xml
lists:
  - id: ctx_shop_01_can
    steps: |
      1. Pick up the can.
      2. Place it on slot 2 of shelf 1.
    goals: ["On(item_2, rack_slot_12)"]
  - id: ctx_shop_02_soda_can
    steps: |
      1. Pick up the soda can.
      2. Put it on slot 3 of shelf 1.
    goals: ["On(item_1, rack_slot_13)"]
  - id: ctx_shop_03_paper_towels_please
    steps: |
      1. Grab the paper towels please.
      2. Set them down on spot 2 of the counter.
    goals: ["On(item_3, counter_spot_2)"]
  - id: ctx_shop_04_cube_from_shelf
    steps: |
      1. Take the blue cube from shelf 2.
      2. Place it on spot 3 of the counter.
    goals: ["On(item_5, counter_spot_3)"]
  - id: ctx_shop_05_ambiguous_cube
    steps: |
      1. Pick up the cube.
      2. Place it on slot 3 of shelf 2.
    goals: []
    errors: true
  - id: ctx_shop_06_second_slot
    steps: |
      1. Pick up the hot sauce.
      2. Place it on the second slot of shelf 2.
    goals: ["On(item_6, rack_slot_22)"]
  - id: ctx_shop_07_top_shelf
    steps: |
      1. Pick up the cup.
      2. Put it on the bottom shelf.
    goals: ["On(item_7, rack_shelf_1)"]
  - id: ctx_shop_08_cup_in_brackets
    steps: |
      1. Pick up the cube (item 4).
      2. Place it on spot 1 of the counter.
    goals: ["On(item_4, counter_spot_1)"]
  - id: ctx_shop_09_go_to_fixed
    steps: |
      1. Approach the counter.
      2. Pick up the hot sauce.
    goals: ["Holding(item_6)"]
  - id: ctx_shop_10_held_over_a_thing_named_alike
    steps: |
      1. Pick up the soda can.
      2. Carry the can to spot 3 of the counter.
    goals: ["On(item_1, counter_spot_3)"]
  - id: ctx_shop_11_bare_list_item
    steps: |
      1. Pick up the cup.
      2. Place the cup on spot 2 of the counter. (That's where it's handy.)
    goals: ["On(item_7, counter_spot_2)"]
  - id: ctx_shop_12_widened_name
    steps: |
      1. Take the silver can (item_2) and put it on the third slot of shelf 2.
    goals: ["On(item_2, rack_slot_23)"]
