scene: eval/parser_maps/recycling_station.xml
lists:
  - id: recycling_station_u_01_terse
    steps: |
      1. Pick up the green bottle.
      2. Place it in the glass bin.
    goals: ["On(bottle_green, glass_bin)"]
  - id: recycling_station_u_02_terse
    steps: |
      1. Pick up the can from position 3 of the conveyor belt.
      2. Place it on the metal bin.
      3. Pick up the silver can.
      4. Place it on the metal bin.
    goals: ["On(can_red, metal_bin)", "On(can_silver, metal_bin)"]
  - id: recycling_station_u_03_terse_error
    errors: true
    steps: |
      1. Pick up the newspaper.
      2. Place it in the paper bin.
      3. Pick up the egg carton.
      4. Place it in the cardboard bin.
    goals: ["On(newspaper, paper_bin)"]
  - id: recycling_station_u_04_terse
    steps: |
      1. Open the battery box.
      2. Pick up the battery.
      3. Place it on compartment 1 of the battery box.
    goals: ["Open(battery_box)", "On(battery, compartment_1)"]
  - id: recycling_station_u_05_terse_error
    errors: true
    steps: |
      1. Open the crusher.
      2. Pick up the silver can.
      3. Place it in the crusher.
      4. Crush the silver can.
      5. Pick up the clear bottle.
      6. Place it in the plastic bin.
    goals: ["Open(crusher)", "On(can_silver, crusher)", "On(bottle_clear, plastic_bin)"]
  - id: recycling_station_u_06_terse
    steps: |
      1. Pick up jar lid.
      2. Place it on lower position 4.
      3. Pick up milk carton.
      4. Place it on upper position 4.
      5. Pick up tape.
    goals: ["On(jar_lid, lower_position_4)", "On(milk_carton, upper_position_4)", "Holding(tape)"]
  - id: recycling_station_u_07_chatty
    steps: |
      Sure! Here's how to sort the glass items:

      1. Pick up the glass jar. (It's in slot 1 of the sorting table.)
      2. Place it in the glass bin. (Brown glass goes with the other glass.)
      3. Pick up the green bottle.
      4. Place it in the glass bin.

      All the glass is now in the glass bin!
    goals: ["On(glass_jar, glass_bin)", "On(bottle_green, glass_bin)"]
  - id: recycling_station_u_08_chatty
    steps: |
      Here is the plan:

      1. Open the compost bin.
      2. Pick up the banana peel. (from the scale)
      3. Place it on the reject tray.
      4. Pick up the foil tray.
      5. Place it in the metal bin.

      Correction: step 3 should be "Place it in the compost bin." The peel is organic waste.
    goals: ["Open(compost_bin)", "On(banana_peel, compost_bin)", "On(foil_tray, metal_bin)"]
  - id: recycling_station_u_09_chatty_error
    errors: true
    steps: |
      Happy to help sort the cups!

      1. Pick up the white cup. (Paper cups go in the paper bin.)
      2. Place it in the paper bin.
      3. Pick up the blue cup.
      4. Place it on position 4. (There is free space there.)

      That keeps the plastic cup for reuse!
    goals: ["On(cup_white, paper_bin)"]
  - id: recycling_station_u_10_chatty_error
    errors: true
    steps: |
      Great, let's clear the reject tray and the belt:

      1. Pick up the tape. (It's on the reject tray.)
      2. Place it in the plastic bin.
      3. Pick up the blue bottle and place it in the plastic bin.
      4. Pick up the foil tray.
      5. Place it in the metal bin. (Aluminium is metal.)

      Everything should now be in the right bin.
    goals: ["On(tape, plastic_bin)", "On(foil_tray, metal_bin)"]
  - id: recycling_station_u_11_chatty
    steps: |
      Thanks for the task! Before I start I need to check one thing, since there are two bottles on the conveyor belt (a green one and a clear one).

      QUESTION: Which bottle should I move to the plastic bin, the green one or the clear one?
    goals: []
  - id: recycling_station_u_12_chatty
    steps: |
      No problem! Here's the plan for the hazardous items:

      1. Open the battery box. (It's closed.)
      2. Pick up the battery. (slot 3 of the sorting table)
      3. Place it on compartment 2 of the battery box.
      4. Pick up the light bulb.
      5. Place it on the reject tray. (Bulbs need manual handling.)
      6. Pick up the spray can.

      That's it - the arm keeps the spray can in hand until you tell it where to put it.
    goals: ["Open(battery_box)", "On(battery, compartment_2)", "On(light_bulb, reject_tray)", "Holding(spray_can)"]
  - id: recycling_station_u_13_markdown
    steps: |
      ## Sorting plan

      **Step 1:** Pick up the **clear bottle**
      **Step 2:** Place it in the **plastic bin**
      **Step 3:** Pick up the **wrap**
      **Step 4:** Place it in the **plastic bin**
    goals: ["On(bottle_clear, plastic_bin)", "On(wrap, plastic_bin)"]
  - id: recycling_station_u_14_markdown
    steps: |
      ### Steps

      | Step | Action  | Item    | Place   |
      |------|---------|---------|---------|
      | 1    | Open    | -       | crusher |
      | 2    | Pick up | scrap   | -       |
      | 3    | Place   | scrap   | crusher |
      | 4    | Pick up | red can | -       |
      | 5    | Place   | red can | crusher |
    goals: ["Open(crusher)", "On(scrap, crusher)", "On(can_red, crusher)"]
  - id: recycling_station_u_15_markdown_error
    errors: true
    steps: |
      ```json
      ["Pick up the cardboard.", "Place it in the paper bin.", "Pick up the pizza box.", "Place it on position 7 of the conveyor belt."]
      ```
    goals: ["On(cardboard, paper_bin)"]
  - id: recycling_station_u_16_markdown
    steps: |
      # Plan

      - **Paper**
        1. Pick up the egg carton.
        2. Place it in the paper bin.
      - **Compost**
        3. Open the compost bin.
        4. Pick up the banana peel.
        5. Place it in the compost bin.
    goals: ["On(egg_carton, paper_bin)", "Open(compost_bin)", "On(banana_peel, compost_bin)"]
  - id: recycling_station_u_17_markdown_error
    errors: true
    steps: |
      **Steps**

      ```
      1. Pick up the milk carton.
      2. Flatten the milk carton.
      3. Place the milk carton in the paper bin.
      4. Pick up the newspaper.
      5. Place it on position 4 of the upper shelf.
      ```
    goals: ["On(milk_carton, paper_bin)", "On(newspaper, upper_position_4)"]
  - id: recycling_station_u_18_drifting
    steps: |
      1. grab bottle_green -> drop in glass_bin
      2. grab can_red -> drop in metal_bin
      3. grab [cup_blue] and set it down on lower_position_4
    goals: ["On(bottle_green, glass_bin)", "On(can_red, metal_bin)", "On(cup_blue, lower_position_4)"]
  - id: recycling_station_u_19_drifting_error
    errors: true
    steps: |
      1. pick up the jar lid and put it in the metal bin
      2. take teh can off the belt and drop it in the metal bin too
      3. fetch the glass jar, put in glas bin
    goals: ["On(jar_lid, metal_bin)", "On(glass_jar, glass_bin)"]
  - id: recycling_station_u_20_drifting
    steps: |
      1. Move the newspaper from the upper shelf to the paper bin.
      2. Move the white cup and then the egg carton to the paper bin as well, one at a time.
      3. put the cardboard where the egg carton was
    goals: ["On(newspaper, paper_bin)", "On(cup_white, paper_bin)", "On(egg_carton, paper_bin)", "On(cardboard, lower_position_2)"]
  - id: recycling_station_u_21_drifting_error
    errors: true
    steps: |
      ok so
      1 pick up the yellow can and drop it in the metal bin
      2 pick up the spray can
      3 set it down on the last position of the upper shelf
    goals: ["On(spray_can, upper_position_4)"]
  - id: recycling_station_u_22_drifting
    steps: |
      1. Pick up the wrap.
      2. Place it in the paper bin -- no, plastic goes in the plastic bin, so place it in the plastic bin.
      3. Pick up the scrap from the metal bin and drop it into the crusher. wait, the crusher is closed. Let me restart.

      1. Pick up the wrap.
      2. Place it in the plastic bin.
      3. Open the crusher.
      4. Pick up the scrap.
      5. Drop it into the crusher.
    goals: ["On(wrap, plastic_bin)", "Open(crusher)", "On(scrap, crusher)"]
  - id: recycling_station_u_23_drifting_error
    errors: true
    steps: |
      1. open the crusher, pick up the silver can, put it in the crusher
      2. turn on the crusher
      3. pick up the clear bottle, then put it on position 4 of the lower shelf
    goals: ["Open(crusher)", "On(can_silver, crusher)", "On(bottle_clear, lower_position_4)"]
  - id: recycling_station_u_24_reasoning
    steps: |
      <think>
      The user wants the metal taken off the conveyor belt. Metal items on the belt: the red can at position 3 and the silver can at position 4.
      Both go to the metal bin; the scrap is already in the metal bin. The spray can is hazardous and is not on the belt.
      The milk carton should be weighed, so it goes on the scale.
      </think>
      1. Pick up the red can.
      2. Place it in the metal bin.
      3. Pick up the silver can.
      4. Place it in the metal bin.
      5. Pick up the milk carton.
      6. Place it on the scale.
    goals: ["On(can_red, metal_bin)", "On(can_silver, metal_bin)", "On(milk_carton, scale)"]
  - id: recycling_station_u_25_reasoning_error
    errors: true
    steps: |
      Analysis: The silver items belong in the metal bin, and the carton belongs in the paper bin.

      Final answer:
      1. Pick up the jar lid.
      2. Place it in the metal bin.
      3. Pick up the carton and place it in the paper bin.
      4. Pick up the foil tray.
      5. Place it in the metal bin.
    goals: ["On(jar_lid, metal_bin)", "On(foil_tray, metal_bin)"]
  - id: recycling_station_u_26_reasoning
    steps: |
      <think>
      The user says "get rid of the cup". There are two cups on the upper shelf, a white one and a blue one,
      and "get rid of" could mean the paper bin or the plastic bin. I should not guess.
      </think>
      Final answer:
      QUESTION: Which cup should I get rid of, the white cup or the blue cup?
    goals: []
  - id: recycling_station_u_27_reasoning_error
    errors: true
    steps: |
      Reasoning: The compost bin must be open for the next delivery. The light bulb cannot be recycled, so it goes in the trash bin. The glass jar should be weighed on the scale.

      Final answer:
      1. Open the compost bin.
      2. Pick up the light bulb.
      3. Place it in the trash bin.
      4. Pick up the glass jar.
      5. Place it on the scale.
    goals: ["Open(compost_bin)", "On(glass_jar, scale)"]
  - id: recycling_station_u_28_reasoning
    steps: |
      Plan: The battery goes in the battery box, which is closed, so open it first. Then the cardboard from the lower shelf goes to the paper bin.

      Answer:
      1. Open the battery box.
      2. Pick up the battery.
      3. Place it in the battery box.
      4. Pick up the cardboard.
      5. Place it in the paper bin.
    goals: ["Open(battery_box)", "On(battery, battery_box)", "On(cardboard, paper_bin)"]
