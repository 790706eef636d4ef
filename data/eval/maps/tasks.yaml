# Tasks for the maps in this directory. expect: success = some sequence of the robot's actions
# achieves all goals; unachievable = no sequence can.

# --- electronics_bench.xml (fixed arm) ---
- map: electronics_bench.xml
  goals: "On(resistor_box, assembly_bench)"
  expect: success
  why: "box of resistors moves from the lower shelf to the free front half of the bench"
- map: electronics_bench.xml
  goals: "On(multimeter, upper_shelf)"
  expect: success
  why: "multimeter goes from the bench to the free right end of the upper shelf"
- map: electronics_bench.xml
  goals: "On(solder_spool, lower_shelf); On(screwdriver, lower_shelf)"
  expect: success
  why: "two bench items onto the lower shelf, which holds only the resistor box"
- map: electronics_bench.xml
  goals: "On(circuit_board, component_shelf)"
  expect: success
  why: "board goes onto either layer of the component shelf"
- map: electronics_bench.xml
  goals: "On(resistor_box, assembly_bench); On(usb_cable, assembly_bench); On(flux_pen, assembly_bench)"
  expect: success
  why: "three shelf items onto the bench, whose front half is empty"
- map: electronics_bench.xml
  goals: "On(multimeter, storage_rack)"
  expect: unachievable
  why: "the storage rack is about 1.3-1.8 m from the arm's base, beyond its 0.9 m reach"

# --- parcel_sorting.xml (fixed arm) ---
- map: parcel_sorting.xml
  goals: "On(small_parcel, blue_tote)"
  expect: success
  why: "parcel moves from the conveyor into the blue tote"
- map: parcel_sorting.xml
  goals: "On(padded_envelope, grey_tote); On(phone_box, grey_tote)"
  expect: success
  why: "two items from the conveyor into the grey tote, which holds only a tape roll"
- map: parcel_sorting.xml
  goals: "On(small_parcel, grey_tote); On(padded_envelope, grey_tote); On(phone_box, grey_tote)"
  expect: success
  why: "all three conveyor items fit in the 0.6 x 0.4 m grey tote"
- map: parcel_sorting.xml
  goals: "On(tape_roll, conveyor_end)"
  expect: success
  why: "tape roll from the grey tote onto the conveyor end"
- map: parcel_sorting.xml
  goals: "On(shampoo_bottle, grey_tote); On(small_parcel, blue_tote)"
  expect: success
  why: "shampoo moves to the grey tote, parcel into the blue tote"
- map: parcel_sorting.xml
  goals: "On(small_parcel, rejects_bin)"
  expect: success
  # Was `unachievable` (the fixed ATL knew no containers) until the ATL gained OpenDoor within
  # reach (issue 14); the expectation, not the run, was wrong.
  why: "the rejects bin is a closed container within the arm's reach: it opens it and puts the parcel in"

# --- parts_tray_crowded.xml (fixed arm, small crowded tray) ---
- map: parts_tray_crowded.xml
  goals: "On(washer_box, parts_tray)"
  expect: success
  why: "the tray is full with two items; one is moved to the bench first, then the washers go in"
- map: parts_tray_crowded.xml
  goals: "On(glue_bottle, parts_tray); On(screw_box, parts_tray)"
  expect: success
  why: "the tape roll is moved off the tray to make room for the glue next to the screws"
- map: parts_tray_crowded.xml
  goals: "On(glue_bottle, parts_tray); On(wire_spool, parts_tray); On(screw_box, parts_tray)"
  expect: unachievable
  why: "the 0.30 x 0.16 m tray holds only two of these items, even with everything else moved away"
- map: parts_tray_crowded.xml
  goals: "On(screw_box, workbench); On(tape_roll, workbench)"
  expect: success
  why: "both tray items go onto the roomy workbench"
- map: parts_tray_crowded.xml
  goals: "Holding(tape_roll)"
  expect: success
  why: "the tape roll on the tray is in reach and nothing covers it"
- map: parts_tray_crowded.xml
  goals: "On(tape_measure, parts_tray); HandEmpty()"
  expect: success
  why: "make room on the full tray, set the tape measure there and end with an empty gripper"

# --- kitting_station.xml (fixed arm, fixture with three slots) ---
- map: kitting_station.xml
  goals: "On(motor, kit_fixture)"
  expect: success
  why: "two of the three kit slots are free"
- map: kitting_station.xml
  goals: "On(gearbox, kit_slot_3)"
  expect: success
  why: "the third slot is free and in reach"
- map: kitting_station.xml
  goals: "On(motor, kit_fixture); On(gearbox, kit_fixture)"
  expect: success
  why: "motor and gearbox fill the two free slots"
- map: kitting_station.xml
  goals: "On(motor, kit_fixture); On(gearbox, kit_fixture); On(bracket, kit_fixture)"
  expect: success
  why: "three parts for three slots: the controller board is moved to the supply table first"
- map: kitting_station.xml
  goals: "On(motor, kit_fixture); On(gearbox, kit_fixture); On(bracket, kit_fixture); On(controller_board, kit_fixture)"
  expect: unachievable
  why: "four objects for a fixture that takes only objects on its three slots"
- map: kitting_station.xml
  goals: "On(cable_harness, kit_slot_1)"
  expect: success
  why: "the controller board occupying slot 1 is moved away, then the harness goes there"

# --- flat.xml (mobile) ---
- map: flat.xml
  goals: "On(milk, dining_table)"
  expect: success
  why: "open the closed fridge, take the milk out and put it on the dining table"
- map: flat.xml
  goals: "On(mug, kitchen_counter); On(apple, coffee_table)"
  expect: success
  why: "mug to the kitchen, apple to the living room"
- map: flat.xml
  goals: "On(yogurt, coffee_table); Near(sofa)"
  expect: success
  why: "yogurt from the closed fridge to the coffee table, then stay by the sofa"
- map: flat.xml
  goals: "On(apple, fridge)"
  expect: success
  why: "open the fridge (the counter next to it is free to set things on) and put the apple inside"
- map: flat.xml
  goals: "On(paperback, top_shelf); On(game_controller, top_shelf)"
  expect: success
  why: "book and controller onto the top shelf, which holds only a photo frame"
- map: flat.xml
  goals: "Holding(mug); Holding(apple)"
  expect: unachievable
  why: "one gripper: it cannot hold two objects at once"
- map: flat.xml
  goals: "Open(fridge); Holding(yogurt); Near(sofa)"
  expect: success
  why: "open the fridge, take the yogurt and carry it to the sofa"
- map: flat.xml
  goals: "On(remote, kitchen)"
  expect: success
  why: "remote from the sofa onto any place in the kitchen"

# --- office.xml (mobile) ---
- map: office.xml
  goals: "On(sticky_notes, desk_window)"
  expect: success
  why: "open the stationery cupboard and bring the sticky notes to the desk"
- map: office.xml
  goals: "On(coffee_mug, kitchenette_counter); Near(desk_door)"
  expect: success
  why: "mug to the kitchenette, then drive back to the desk by the door"
- map: office.xml
  goals: "On(stapler, meeting_table); On(notebook, meeting_table); On(box_of_pens, meeting_table)"
  expect: success
  why: "three items (one from the closed cupboard) onto the meeting table that has only a bottle"
- map: office.xml
  goals: "On(envelope, stationery_cupboard)"
  expect: success
  why: "open the cupboard first, then fetch the envelope and put it inside (nothing near the cupboard to set things on)"
- map: office.xml
  goals: "Holding(headphones); Near(meeting_table)"
  expect: success
  why: "pick the headphones and carry them into the meeting room"
- map: office.xml
  goals: "Open(stationery_cupboard); HandEmpty(); Near(printer_table)"
  expect: success
  why: "open the cupboard door, then wait at the printer with an empty hand"
- map: office.xml
  goals: "On(water_bottle, desk_door); On(water_bottle, meeting_table)"
  expect: unachievable
  why: "one bottle cannot stand on two different tables in two rooms at once"

# --- lab.xml (mobile) ---
- map: lab.xml
  goals: "On(enzyme_box, lab_bench)"
  expect: success
  why: "open the sample fridge and bring the enzymes to the bench"
- map: lab.xml
  goals: "On(beaker, upper_shelf); On(lab_timer, upper_shelf)"
  expect: success
  why: "two bench items onto the upper reagent shelf, which holds only the tip box"
- map: lab.xml
  goals: "On(delivery_box, lab_cart); Near(sample_fridge)"
  expect: success
  why: "delivery box from the corridor floor onto the cart, then wait by the fridge"
- map: lab.xml
  goals: "On(tube_rack, lab_cart); On(buffer_bottle, lab_cart)"
  expect: success
  why: "tube rack from the closed fridge and buffer from the shelf onto the cart"
- map: lab.xml
  goals: "On(beaker, corridor)"
  expect: success
  why: "the corridor has no furniture, so the beaker goes on its floor"
- map: lab.xml
  goals: "Holding(tip_box); Open(sample_fridge)"
  expect: success
  why: "open the fridge with an empty hand first, then pick the tip box"
- map: lab.xml
  goals: "On(buffer_bottle, sample_fridge); HandEmpty()"
  expect: success
  why: "side bench by the fridge lets the robot free its hand to open the door"

# --- garage.xml (mobile) ---
- map: garage.xml
  goals: "On(cordless_drill, workbench); Near(workbench)"
  expect: success
  why: "open the tool cabinet, put the drill on the workbench next to it"
- map: garage.xml
  goals: "On(paint_can, shelf_top); On(flashlight, shelf_top)"
  expect: success
  why: "paint can and flashlight onto the top shelf, which holds only a spray can"
- map: garage.xml
  goals: "On(work_gloves, tool_cabinet)"
  expect: success
  why: "open the cabinet (the workbench next to it is there to set things down) and put the gloves in"
- map: garage.xml
  goals: "On(detergent, storage_shelves)"
  expect: success
  why: "detergent from the utility room onto any board of the storage shelves"
- map: garage.xml
  goals: "Holding(tape_measure); Near(washing_machine)"
  expect: success
  why: "take the tape measure out of the closed cabinet and carry it to the utility room"
- map: garage.xml
  goals: "On(nail_box, workbench); On(spray_can, workbench); On(tape_measure, workbench)"
  expect: success
  why: "two shelf items and one from the closed cabinet onto the workbench's free front row"

# --- warehouse_corner.xml (mobile) ---
- map: warehouse_corner.xml
  goals: "On(small_parcel, rack_high); On(label_box, rack_high)"
  expect: success
  why: "both onto the upper rack level, which holds only the scanner"
- map: warehouse_corner.xml
  goals: "On(returned_item, packing_table); Near(pallet_rack)"
  expect: success
  why: "returned box from the open bin to the packing table, then drive to the rack"
- map: warehouse_corner.xml
  goals: "On(delivery_box, packing_table); On(small_parcel, staging_area)"
  expect: success
  why: "delivery box in from the staging floor, the parcel out onto it"
- map: warehouse_corner.xml
  goals: "On(tape_gun, returns_bin)"
  expect: success
  why: "the returns bin is open and has room"
- map: warehouse_corner.xml
  goals: "Holding(scanner); Near(delivery_box)"
  expect: success
  why: "take the scanner from the upper rack level and carry it to the delivery box in the staging area"
- map: warehouse_corner.xml
  goals: "On(phone_case_box, packing_table); On(returned_item, packing_table); HandEmpty()"
  expect: success
  why: "both returns from the bin onto the packing table's free front row"
