# Hand-written evaluation answers for the household service scene (mobile robot): descriptive
# steps as a chat model would write them, with the goal conditions they mean. Never used for training.
scene: scenes/household_service.xml
lists:
  - id: household_01
    steps: |
      Sure, here's how I'd handle it. The coke is on the bar in the kitchen, and the robot is currently in the living room. The robot should first drive to the kitchen. There it should grab the coke from the bar. Once it is holding the coke, it should head back to the living room. Finally, it should place the coke on top of the desk.
    goals: ["On(coke, desk_top)"]

  - id: household_02
    steps: |
      Here's a plan for the robot:
      **Step 1:** Navigate into the kitchen.
      **Step 2:** Open the fridge so the juice can be reached.
      **Step 3:** Take the juice out of the fridge.
      **Step 4:** Head back to the living room.
      **Step 5:** Put the juice down on the desk for the user.
      Enjoy your juice!
    goals: ["Open(fridge)", "On(juice, desk)"]

  - id: household_03
    steps: |
      The juice is stored in the fridge, which is closed, so its door has to be dealt with first. First, go to the kitchen. After that, approach the fridge. Then open the fridge. Next, retrieve the juice from position 1 of the fridge. Once the juice is in the gripper, walk back to the living room. Finally, set it down on top of the desk.
    goals: ["Open(fridge)", "On(juice, desk_top)"]

  - id: household_04
    steps: |
      Okay, the chocolate is on the table in the living room, so there is no need to visit the kitchen.
      i. Walk up to the table.
      ii. Pick the chocolate up from position 1 of the table.
      iii. Move across to the desk.
      iv. Lay it flat on the desk.
    goals: ["On(chocolate, desk)"]

  - id: household_05_them
    steps: |
      Both snacks are on the table, so this is quick:
      - Approach the table.
      - Grab the chocolate and the cookie one after the other.
      - Proceed to the desk.
      - Put them down side by side on top of the desk.
    goals: ["On(chocolate, desk_top)", "On(cookie, desk_top)"]

  - id: household_06
    steps: |
      Sure! Putting the candy away on the shelf:
      Step one: drive up to the table.
      Step two: fetch the candy there.
      Step three: travel to the shelf.
      Step four: place it on position 3 of layer 1, which is empty.
      The candy is then stored on the shelf.
    goals: ["On(candy, position_13)"]

  - id: household_07
    steps: |
      Of course. The milk sits on the bar, at position 4.
      [1] Head into the kitchen.
      [2] Collect the milk from the bar.
      [3] Come back to the living room.
      [4] Drop it off at position 8 of the table.
    goals: ["On(milk, table_position_8)"]

  - id: household_08
    steps: |
      No problem, that's a single trip:
      1. Travel to the kitchen.
      That's the whole plan.
    goals: ["Near(kitchen)"]

  - id: household_09
    steps: |
      Here is what I suggest:
      • Drive up to the table.
      • Lift the potato chips off the table.
      • With the chips in hand, navigate to the desk.
      • Leave them on the desk.
      • Afterwards, head to the kitchen.
    goals: ["On(potato_chips, desk)", "Near(kitchen)"]

  - id: household_10
    steps: |
      The yellow block should end up one layer higher:
      1. Navigate to the shelf in the living room.
      2. Grasp the yellow block on layer 2.
      3. Place it one level higher, on position 3 of layer 3.
      The yellow block is now on the top layer.
    goals: ["On(object_4, position_33)"]

  - id: household_11
    steps: |
      Alright. The box of cookies is on the table, at position 7.
      Step 1 — Move up to the table.
      Step 2 — Get the box of cookies.
      Step 3 — Drive all the way to the bar in the kitchen.
      Step 4 — Put it down in front of position 2 of the bar.
    goals: ["On(cookie_box, bar_front_2)"]

  - id: household_12
    steps: |
      Here's the plan for the bread:
      - First, the robot should go to the table.
      - Then it should grab the bread from position 2 of the table.
      - Next, it should drive to the kitchen.
      - After that, it should approach the counter.
      - Finally, it should set the bread on top of the counter.
    goals: ["On(bread, counter_top)"]

  - id: household_13
    steps: |
      The milk should be kept cold, so I'd store it in the fridge:
      1. Go to the kitchen first.
      2. Open the fridge with the gripper.
      3. Pick up the milk, which stands on the bar.
      4. Bring it to the fridge.
      5. Put it on position 2 of the fridge, above the juice.
    goals: ["Open(fridge)", "On(milk, fridge_position_2)"]

  - id: household_14_them
    steps: |
      The coke and the water are both on the bar.
      Step 1. Head through to the bar in the kitchen.
      Step 2. Take the coke and the water one after the other.
      Step 3. Walk back to the living room.
      Step 4. Place them next to each other on the table.
    goals: ["On(coke, table)", "On(water, table)"]

  - id: household_15
    steps: |
      Sure! The robot should navigate to the kitchen, where the tea stands on the bar. Next, it should fetch the tea. Then the robot should come back to the living room. Lastly, it should deliver the tea to the desk. Enjoy your tea!
    goals: ["On(tea, desk)"]

  - id: household_16
    steps: |
      Both snacks belong on the shelf, so one at a time:
      1. Drive up to the table.
      2. Grab the nut with the gripper.
      3. Drive across to the shelf.
      4. Place it on position 4 of layer 1, which is empty.
      5. Drive back to the table.
      6. Grab the candy the same way.
      7. Drive back to the shelf.
      8. Place it on position 5 of layer 1, next to the nut.
      Both snacks are now on layer 1.
    goals: ["On(nut, position_14)", "On(candy, position_15)"]

  - id: household_17_them
    steps: |
      Sure, here is the plan:
      a) Navigate up to the table.
      b) Pick up the bread and the chocolate one after the other.
      c) Go straight to the shelf.
      d) Lay them down on layer 2.
    goals: ["On(bread, layer_2)", "On(chocolate, layer_2)"]

  - id: household_18_them
    steps: |
      The green block is on layer 1 and the yellow block on layer 2. First, the robot should go to the shelf. There, it should collect the green block and the yellow block one after the other. After that, it should head to the table. Then it should set them down on the table.
    goals: ["On(object_2, table)", "On(object_4, table)"]

  - id: household_19
    steps: |
      Got it. The robot just has to open the fridge and be back in the living room afterwards.
      1. Proceed to the kitchen.
      2. Approach the fridge.
      3. Open the fridge all the way.
      4. Come back to the living room.
    goals: ["Open(fridge)", "Near(living_room)"]

  - id: household_20
    steps: |
      Plan:
      Step 1 - Navigate into the kitchen.
      Step 2 - Move up to the fridge.
      Step 3 - Open the fridge carefully.
      Step 4 - Reach in and grasp the orange juice.
      Step 5 - Travel back to the living room.
      Step 6 - Set it on position 9 of the table.
      The juice is then ready on the table.
    goals: ["Open(fridge)", "On(juice, table_position_9)"]

  - id: household_21
    steps: |
      Two things to do, so I'd start with the milk:
      **1.** Drive to the kitchen first.
      **2.** Grab the milk off the bar.
      **3.** Head back to the living room.
      **4.** Put it down on top of the desk.
      **5.** Then go over to the table.
      **6.** Pick up the chocolate at position 1 of the table.
      **7.** Navigate to the shelf with it.
      **8.** Place it on position 2 of layer 2 and you're done.
      Hope this helps!
    goals: ["On(milk, desk_top)", "On(chocolate, position_22)"]

  - id: household_22
    steps: |
      Okay, the water is already in the kitchen, on the bar.
      Step one. Go into the kitchen.
      Step two. Retrieve the water from position 2 of the bar.
      Step three. Move closer to the counter.
      Step four. Leave it on the counter.
    goals: ["On(water, counter)"]

  - id: household_23
    steps: |
      Since the box of cookies is already in the living room, I'd deal with it first. The robot should go to the table. Next, it should lift the box of cookies. Then it should proceed to the desk. It should lay the box of cookies on the desk.

      After that, the robot should travel to the kitchen. Next, it should fetch the milk from the bar. Then it should drive back to the living room. Finally, it should position the milk on top of the desk, next to the cookies.
    goals: ["On(cookie_box, desk)", "On(milk, desk_top)"]

  - id: household_24
    steps: |
      The brown box on the bar is in the way; the counter is a better spot for it.
      1. Head for the kitchen.
      2. Approach the bar.
      3. Pick up the brown box that sits on position 5 of the bar.
      4. Carry it to the counter.
      5. Finally, put it down on top of the counter.
    goals: ["On(box, counter_top)"]

  - id: household_25
    steps: |
      Both blocks are on the shelf, so the robot can do this in two trips:
      Step 1 -> Drive to the shelf first.
      Step 2 -> Grasp the blue block on layer 3.
      Step 3 -> Go with it to the desk.
      Step 4 -> Set it down on the desk.
      Step 5 -> Go back to the shelf.
      Step 6 -> Grab the red block on layer 1.
      Step 7 -> Walk over to the table.
      Step 8 -> Place it at position 12 of the table, which is free.
      Let me know if you'd prefer other spots for the blocks.
    goals: ["On(object_6, desk)", "On(object_1, table_position_12)"]

  - id: household_26_unknown_object
    steps: |
      Sure! The banana should be in the kitchen:
      1. Go into the kitchen.
      2. Grab the banana lying on the counter.
      3. Bring it to the desk.
    goals: []        # Near(kitchen) is dropped: steps follow it, even though they fail
    errors: true

  - id: household_27_unknown_action
    steps: |
      Here's the plan:
      1. Drive into the kitchen.
      2. Open the fridge wide.
      3. Take the juice out.
      4. Close the fridge.
      5. Head back to the living room.
      6. Put the juice down on top of the desk.
    goals: ["Open(fridge)", "On(juice, desk_top)"]   # "close" is no known action
    errors: true

  - id: household_28_unknown_action
    steps: |
      First, go to the kitchen. Then grab the milk from the bar. Next, pour it into a glass. After that, walk back to the living room. Finally, place the milk on the desk.
    goals: ["On(milk, desk)"]
    errors: true

  - id: household_29_unknown_object_it
    steps: |
      Sure, two tasks:
      1. Go to the kitchen, where the bar is.
      2. Fetch the tea off the bar.
      3. Put it down on the counter.
      4. Grab the pizza that is on the counter.
      5. Heat it in the microwave.
      6. Bring it to the table.
    goals: ["On(tea, counter)"]   # "it" after the pizza names nothing: no goal, not the tea
    errors: true

  - id: household_30_ambiguous
    steps: |
      Sure! To tidy the shelf:
      1. Navigate to the shelf in the living room.
      2. Pick up the red block from there.
      3. Place it on position 5 of layer 2 instead.
      4. Grasp the blue block on layer 2.
      5. Put it on position 4 of layer 3 as well.
    goals: ["On(object_3, position_34)"]   # "the red block": object_1 and object_5
    errors: true
