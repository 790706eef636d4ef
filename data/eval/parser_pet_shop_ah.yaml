scene: eval/parser_maps/pet_shop.xml
lists:
  - id: pet_shop_ah_01_terse
    steps: |
      1. Go to the aquarium shelf.
      2. Pick up the tank heater.
      3. Place the tank heater in the fish tank.
    goals: ["On(tank_heater, fish_tank)"]
  - id: pet_shop_ah_02_terse
    steps: |
      1. Go to the checkout counter.
      2. Pick up the open sign.
      3. Go to the display table.
      4. Place the open sign on top of the display table.
      5. Go to the checkout area.
    goals: ["On(open_sign, display_top)", "Near(checkout_area)"]
  - id: pet_shop_ah_03_terse_error
    errors: true
    steps: |
      1. Go to the packing table.
      2. Pick up the scoop.
      3. Place the scoop in bin 4.
      4. Pick up the tape.
      5. Place the tape on position 4 of the checkout counter.
    goals: ["On(tape, counter_position_4)"]
  - id: pet_shop_ah_04_terse
    steps: |
      1. Go to the stockroom.
      2. Open the live food fridge.
      3. Pick up the box of crickets.
      4. Go to the checkout counter.
      5. Place the box of crickets on position 4 of the checkout counter.
    goals: ["Open(live_food_fridge)", "On(crickets, counter_position_4)"]
  - id: pet_shop_ah_05_terse_error
    errors: true
    steps: |
      1. Go to the display table.
      2. Pick up the brush.
      3. Place the brush in the sale basket.
      4. Pick up the ball.
    goals: ["On(brush, sale_basket)"]
  - id: pet_shop_ah_06_chatty
    steps: |
      Sure! Here's how the robot can restock the treats:
      1. Go to the treat jar. (it is next to the checkout counter)
      2. Open the treat jar. (the lid is closed)
      3. Pick up the dog treats.
      4. Place the dog treats on position 4 of the checkout counter.
      Customers will find them right at the till now!
    goals: ["Open(treat_jar)", "On(dog_treats, counter_position_4)"]
  - id: pet_shop_ah_07_chatty
    steps: |
      Happy to help! Steps:
      1. Go to the display table.
      2. Pick up the green leash.
      3. Go to the cat tree.
      4. Place the green leash on top of the cat tree.
      5. Go to the sales floor.
      Correction: step 2 should be "Pick up the red leash." and step 4 "Place the red leash on top of the cat tree."
    goals: ["On(red_leash, cat_tree_top)", "Near(sales_floor)"]
  - id: pet_shop_ah_08_chatty
    steps: |
      I'd like to help, but the shop has two leashes, a red one and a green one, on the display table.
      QUESTION: Which leash should I bring to the checkout counter, the red one or the green one?
    goals: []
  - id: pet_shop_ah_09_chatty_error
    errors: true
    steps: |
      Of course! Here's the plan:
      1. Go to the pet food bins.
      2. Pick up the bird seed. (it is in bin 3)
      3. Place the bird seed in bin 2.
      4. Pick up the bag of kibble.
      That's it, the bins are sorted!
    goals: ["On(bird_seed, bin_2)"]
  - id: pet_shop_ah_10_chatty_error
    errors: true
    steps: |
      No problem at all!
      1. Go to the aquarium shelf.
      2. Pick up the fish net. (on the lower aquarium shelf)
      3. Place the fish net on slot 4 of the upper aquarium shelf.
      4. Feed the fish with the fish flakes.
      5. Go to the checkout area.
      Have a great day at the shop!
    goals: ["On(fish_net, aquarium_slot_4)", "Near(checkout_area)"]
  - id: pet_shop_ah_11_chatty
    steps: |
      Here's what I'd do:
      1. Go to the sale basket.
      2. Pick up the chew bone. (the white one in the basket)
      3. Go to the display table.
      4. Place the chew bone on top of the display table.
      5. Pick up the blue ball. (wait, it's on the counter, so go there first)
      Hmm, let me fix that. Correction: step 5 should be "Go to the checkout counter." and add
      6. Pick up the blue ball.
    goals: ["On(chew_bone, display_top)", "Holding(blue_ball)"]
  - id: pet_shop_ah_12_markdown
    steps: |
      ## Restock plan
      1. **Go to** the supply cabinet.
      2. **Open** the supply cabinet.
      3. **Pick up** the hamster wheel.
      4. **Go to** the display table.
      5. **Place** the hamster wheel on **top of the display table**.
    goals: ["Open(supply_cabinet)", "On(hamster_wheel, display_top)"]
  - id: pet_shop_ah_13_markdown
    steps: |
      | Step | Action | Object | Place |
      |------|--------|--------|-------|
      | 1 | Go to | | aquarium shelf |
      | 2 | Pick up | water conditioner | |
      | 3 | Go to | | checkout counter |
      | 4 | Place | water conditioner | position 4 of the checkout counter |
      | 5 | Go to | | stockroom |
    goals: ["On(water_conditioner, counter_position_4)", "Near(stockroom)"]
  - id: pet_shop_ah_14_markdown
    steps: |
      ```json
      [
        "1. Go to the pet food bins.",
        "2. Pick up the bag of dog kibble.",
        "3. Go to the packing table.",
        "4. Place the bag of dog kibble on top of the packing table.",
        "5. Pick up the scoop.",
        "6. Go to the pet food bins.",
        "7. Place the scoop in bin 2."
      ]
      ```
    goals: ["On(dog_kibble, packing_top)", "On(scoop, bin_2)"]
  - id: pet_shop_ah_15_markdown_error
    errors: true
    steps: |
      ### Steps
      - **Step 1:** Go to the stockroom.
      - **Step 2:** Open the live food fridge.
        - it is closed
      - **Step 3:** Pick up the cup of mealworms.
      - **Step 4:** Place the cup of mealworms on the reptile terrarium.
      - **Step 5:** Go to the packing table.
    goals: ["Open(live_food_fridge)", "Near(packing_table)"]
  - id: pet_shop_ah_16_markdown_error
    errors: true
    steps: |
      ```
      1. Go to the cat tree.
      2. Pick up the catnip mouse.
      3. Place the catnip mouse in the sale basket.
      4. Pick up the goldfish.
      ```
    goals: ["On(catnip_mouse, sale_basket)"]
  - id: pet_shop_ah_17_markdown
    steps: |
      # Move live food
      **Goal:** mealworms on the upper rack.

      1. Go to the *live food fridge*.
      2. Open the *live food fridge*.
      3. Pick up the *box of crickets*.
      4. Place the *box of crickets* on the `lower rack of the fridge`.
      5. Pick up the *cup of mealworms*.
      6. Place the *cup of mealworms* on the `upper rack of the fridge`.
    goals: ["Open(live_food_fridge)", "On(crickets, fridge_lower_rack)", "On(mealworms, fridge_upper_rack)"]
  - id: pet_shop_ah_18_drifting
    steps: |
      1. go to aquarium_shelf
      2. grab fish_flakes and drop it at aquarium_slot_4
      3. go to checkout_area
    goals: ["On(fish_flakes, aquarium_slot_4)", "Near(checkout_area)"]
  - id: pet_shop_ah_19_drifting
    steps: |
      1. go to the [checkout counter]
      2. take the receipt roll and set it down on position 4 of the chekout counter
      3. fetch the blue ball, bring it to the display table and put it on top of the display table
    goals: ["On(receipt_roll, counter_position_4)", "On(blue_ball, display_top)"]
  - id: pet_shop_ah_20_drifting_error
    errors: true
    steps: |
      1. go to the display table
      2. move the brush from the display table to the top of the cat tree
      3. go to the checkout counter and grab the leash
    goals: ["On(brush, cat_tree_top)"]
  - id: pet_shop_ah_21_drifting_error
    errors: true
    steps: |
      1. Go to packing table
      2. take the cat litter
      3. carry it to the pet food bins and drop it in bin 1 — no wait, put it on the rack of the fridge
      4. go to the stockroom
    goals: ["Near(stockroom)"]
  - id: pet_shop_ah_22_drifting_error
    errors: true
    steps: |
      1. go to the stockroom
      2. open supply cabinet
      3. grab the heat lamp and plug it in
      4. set the heat lamp down on top of the packing table
    goals: ["Open(supply_cabinet)", "On(heat_lamp, packing_top)"]
  - id: pet_shop_ah_23_drifting
    steps: |
      1. Go to the aquarium shelf
      2. Pick up plastic plant
      wait, restarting the list:
      1. Go to the aquarium shelf.
      2. Pick up the plastic plant from the fish tank.
      3. put it on the lower aquarium shelf
      4. go to sales floor
    goals: ["On(plastic_plant, aquarium_lower)", "Near(sales_floor)"]
  - id: pet_shop_ah_24_reasoning
    steps: |
      <think>
      The red ball belongs near the till. Position 4 of the checkout counter is the only free
      position there. The robot is on the sales floor, the ball is on the display table.
      </think>
      1. Go to the display table.
      2. Pick up the red ball.
      3. Go to the checkout counter.
      4. Place the red ball on position 4 of the checkout counter.
    goals: ["On(red_ball, counter_position_4)"]
  - id: pet_shop_ah_25_reasoning
    steps: |
      Analysis: "put the kibble away" could mean the bag of cat kibble in bin 1 or the bag of
      dog kibble in bin 2. I should not guess.
      Final answer:
      QUESTION: Which kibble should I put away, the bag of cat kibble or the bag of dog kibble?
    goals: []
  - id: pet_shop_ah_26_reasoning_error
    errors: true
    steps: |
      Reasoning: the tape goes back to the supply cabinet; the parrot perch also needs restocking.
      Answer:
      1. Go to the supply cabinet.
      2. Open the supply cabinet.
      3. Go to the packing table.
      4. Pick up the tape.
      5. Go to the supply cabinet.
      6. Place the tape in the supply cabinet.
      7. Pick up the parrot perch.
    goals: ["Open(supply_cabinet)", "On(tape, supply_cabinet)"]
  - id: pet_shop_ah_27_reasoning
    steps: |
      Plan: bring the bag of cat kibble to the checkout counter and stay there.
      Answer:
      1. Go to the pet food bins.
      2. Pick up the bag of cat kibble.
      3. Go to the checkout counter.
      4. Place the bag of cat kibble on position 4 of the checkout counter.
      5. Go to the checkout counter.
    goals: ["On(cat_kibble, counter_position_4)", "Near(checkout_counter)"]
  - id: pet_shop_ah_28_reasoning_error
    errors: true
    steps: |
      <think>
      Move the dog treats out of the jar to the display table, then wrap them as a gift.
      </think>
      Final answer:
      1. Go to the treat jar.
      2. Open the treat jar.
      3. Pick up the dog treats.
      4. Go to the display table.
      5. Place the dog treats on top of the display table.
      6. Gift-wrap the dog treats.
    goals: ["Open(treat_jar)", "On(dog_treats, display_top)"]
