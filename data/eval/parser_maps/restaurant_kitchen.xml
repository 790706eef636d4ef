<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="restaurant_kitchen" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0" y="0" z="0" at="hot_line"/>

  <!-- rooms -->
  <location id="hot_line" name="hot line" kind="room" x="0" y="0" z="0" size_x="6" size_y="4" size_z="3"/>
  <location id="prep_room" name="prep room" kind="room" x="6" y="0" z="0" size_x="4" size_y="4" size_z="3"/>
  <location id="dish_pit" name="dish pit" kind="room" x="0" y="-4.5" z="0" size_x="4" size_y="3" size_z="3"/>

  <!-- hot line: the pass with six numbered positions -->
  <location id="pass" name="pass" kind="furniture" parent="hot_line" x="1.5" y="1.3" z="0" size_x="1.8" size_y="0.6" size_z="1.0"/>
  <location id="pass_position_1" name="position 1 of the pass" kind="slot" parent="pass" x="0.75" y="1.3" z="1.0" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="pass_position_2" name="position 2 of the pass" kind="slot" parent="pass" x="1.05" y="1.3" z="1.0" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="pass_position_3" name="position 3 of the pass" kind="slot" parent="pass" x="1.35" y="1.3" z="1.0" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="pass_position_4" name="position 4 of the pass" kind="slot" parent="pass" x="1.65" y="1.3" z="1.0" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="pass_position_5" name="position 5 of the pass" kind="slot" parent="pass" x="1.95" y="1.3" z="1.0" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="pass_position_6" name="position 6 of the pass" kind="slot" parent="pass" x="2.25" y="1.3" z="1.0" size_x="0.25" size_y="0.25" size_z="0.3"/>

  <!-- hot line: the heat lamp shelf behind the pass, four numbered slots -->
  <location id="heat_lamp_shelf" name="heat lamp shelf" kind="furniture" parent="hot_line" x="1.5" y="1.85" z="0" size_x="1.2" size_y="0.3" size_z="1.4"/>
  <location id="lamp_slot_1" name="slot 1 of the heat lamp shelf" kind="slot" parent="heat_lamp_shelf" x="1.05" y="1.85" z="1.4" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="lamp_slot_2" name="slot 2 of the heat lamp shelf" kind="slot" parent="heat_lamp_shelf" x="1.35" y="1.85" z="1.4" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="lamp_slot_3" name="slot 3 of the heat lamp shelf" kind="slot" parent="heat_lamp_shelf" x="1.65" y="1.85" z="1.4" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="lamp_slot_4" name="slot 4 of the heat lamp shelf" kind="slot" parent="heat_lamp_shelf" x="1.95" y="1.85" z="1.4" size_x="0.25" size_y="0.25" size_z="0.3"/>

  <!-- hot line: the stove with four numbered burners -->
  <location id="stove" name="stove" kind="furniture" parent="hot_line" x="-1.5" y="1.5" z="0" size_x="1.0" size_y="0.7" size_z="0.9"/>
  <location id="burner_1" name="burner 1 of the stove" kind="slot" parent="stove" x="-1.75" y="1.35" z="0.9" size_x="0.3" size_y="0.3" size_z="0.4"/>
  <location id="burner_2" name="burner 2 of the stove" kind="slot" parent="stove" x="-1.25" y="1.35" z="0.9" size_x="0.3" size_y="0.3" size_z="0.4"/>
  <location id="burner_3" name="burner 3 of the stove" kind="slot" parent="stove" x="-1.75" y="1.65" z="0.9" size_x="0.3" size_y="0.3" size_z="0.4"/>
  <location id="burner_4" name="burner 4 of the stove" kind="slot" parent="stove" x="-1.25" y="1.65" z="0.9" size_x="0.3" size_y="0.3" size_z="0.4"/>

  <!-- hot line: the plate shelf with two layers -->
  <location id="plate_shelf" name="plate shelf" kind="furniture" parent="hot_line" x="-2.5" y="-1.2" z="0" size_x="0.4" size_y="1.0" size_z="1.6"/>
  <location id="plate_shelf_top" name="top layer of the plate shelf" kind="layer" parent="plate_shelf" x="-2.5" y="-1.2" z="1.2" size_x="0.4" size_y="1.0" size_z="0.35"/>
  <location id="plate_shelf_bottom" name="bottom layer of the plate shelf" kind="layer" parent="plate_shelf" x="-2.5" y="-1.2" z="0.5" size_x="0.4" size_y="1.0" size_z="0.35"/>

  <!-- prep room -->
  <location id="prep_table" name="prep table" kind="furniture" parent="prep_room" x="5.5" y="1.2" z="0" size_x="1.6" size_y="0.8" size_z="0.9"/>
  <location id="prep_table_top" name="top of the prep table" kind="surface" parent="prep_table" x="5.5" y="1.2" z="0.9" size_x="1.6" size_y="0.8" size_z="0.5"/>
  <location id="walk_in_fridge" name="walk-in fridge" kind="container" parent="prep_room" x="7.3" y="1.2" z="0" size_x="1.2" size_y="1.2" size_z="2.2" open="false"/>
  <location id="walk_in_shelf_1" name="shelf 1 of the walk-in fridge" kind="slot" parent="walk_in_fridge" x="7.3" y="1.2" z="0.3" size_x="0.8" size_y="0.8" size_z="0.4"/>
  <location id="walk_in_shelf_2" name="shelf 2 of the walk-in fridge" kind="slot" parent="walk_in_fridge" x="7.3" y="1.2" z="0.8" size_x="0.8" size_y="0.8" size_z="0.4"/>
  <location id="walk_in_shelf_3" name="shelf 3 of the walk-in fridge" kind="slot" parent="walk_in_fridge" x="7.3" y="1.2" z="1.3" size_x="0.8" size_y="0.8" size_z="0.4"/>
  <location id="walk_in_shelf_4" name="shelf 4 of the walk-in fridge" kind="slot" parent="walk_in_fridge" x="7.3" y="1.2" z="1.8" size_x="0.8" size_y="0.8" size_z="0.35"/>
  <location id="spice_cabinet" name="spice cabinet" kind="container" parent="prep_room" x="5.0" y="-1.5" z="0" size_x="0.8" size_y="0.4" size_z="0.8" open="false"/>

  <!-- dish pit -->
  <location id="dish_rack" name="dish rack" kind="furniture" parent="dish_pit" x="-1.0" y="-5.5" z="0" size_x="1.0" size_y="0.4" size_z="1.2"/>
  <location id="dish_rack_slot_1" name="slot 1 of the dish rack" kind="slot" parent="dish_rack" x="-1.4" y="-5.5" z="1.2" size_x="0.18" size_y="0.3" size_z="0.35"/>
  <location id="dish_rack_slot_2" name="slot 2 of the dish rack" kind="slot" parent="dish_rack" x="-1.2" y="-5.5" z="1.2" size_x="0.18" size_y="0.3" size_z="0.35"/>
  <location id="dish_rack_slot_3" name="slot 3 of the dish rack" kind="slot" parent="dish_rack" x="-1.0" y="-5.5" z="1.2" size_x="0.18" size_y="0.3" size_z="0.35"/>
  <location id="dish_rack_slot_4" name="slot 4 of the dish rack" kind="slot" parent="dish_rack" x="-0.8" y="-5.5" z="1.2" size_x="0.18" size_y="0.3" size_z="0.35"/>
  <location id="dish_rack_slot_5" name="slot 5 of the dish rack" kind="slot" parent="dish_rack" x="-0.6" y="-5.5" z="1.2" size_x="0.18" size_y="0.3" size_z="0.35"/>
  <location id="dishwasher" name="dishwasher" kind="container" parent="dish_pit" x="1.0" y="-5.5" z="0" size_x="0.6" size_y="0.6" size_z="0.85" open="false"/>

  <!-- objects: heat lamp shelf and pass -->
  <object id="bowl_of_soup" name="bowl of soup" color="white" shape="cylinder" category="dish" x="1.05" y="1.85" z="1.44" size_x="0.16" size_y="0.16" size_z="0.08" on="lamp_slot_1"/>
  <object id="burger" name="burger" color="brown" shape="cylinder" category="dish" x="1.35" y="1.85" z="1.45" size_x="0.12" size_y="0.12" size_z="0.1" on="lamp_slot_2"/>
  <object id="basket_of_fries" name="basket of fries" color="yellow" shape="cuboid" category="dish" x="1.95" y="1.85" z="1.45" size_x="0.18" size_y="0.12" size_z="0.1" on="lamp_slot_4"/>
  <object id="caesar_salad" name="caesar salad" color="green" shape="cylinder" category="dish" x="1.05" y="1.3" z="1.04" size_x="0.2" size_y="0.2" size_z="0.08" on="pass_position_2"/>
  <object id="squeeze_bottle_red" name="squeeze bottle" color="red" shape="cylinder" category="sauce" x="1.95" y="1.3" z="1.1" size_x="0.06" size_y="0.06" size_z="0.2" on="pass_position_5"/>

  <!-- objects: stove and plate shelf -->
  <object id="frying_pan" name="frying pan" color="black" shape="cylinder" category="cookware" x="-1.75" y="1.35" z="0.93" size_x="0.26" size_y="0.26" size_z="0.06" on="burner_1"/>
  <object id="stock_pot" name="stock pot" color="silver" shape="cylinder" category="cookware" x="-1.25" y="1.35" z="1.05" size_x="0.26" size_y="0.26" size_z="0.3" on="burner_2"/>
  <object id="plate_white" name="plate" color="white" shape="cylinder" category="dish" x="-2.5" y="-1.2" z="1.21" size_x="0.26" size_y="0.26" size_z="0.02" on="plate_shelf_top"/>
  <object id="towel" name="towel" color="blue" shape="cuboid" category="linen" x="-2.5" y="-1.2" z="0.52" size_x="0.3" size_y="0.2" size_z="0.04" on="plate_shelf_bottom"/>

  <!-- objects: prep table -->
  <object id="cutting_board_green" name="cutting board" color="green" shape="cuboid" category="utensil" x="5.0" y="1.35" z="0.91" size_x="0.4" size_y="0.3" size_z="0.02" on="prep_table_top"/>
  <object id="cutting_board_red" name="cutting board" color="red" shape="cuboid" category="utensil" x="5.5" y="1.35" z="0.91" size_x="0.4" size_y="0.3" size_z="0.02" on="prep_table_top"/>
  <object id="whisk" name="whisk" color="silver" shape="cylinder" category="utensil" x="6.0" y="1.4" z="0.92" size_x="0.25" size_y="0.06" size_z="0.04" on="prep_table_top"/>
  <object id="ladle" name="ladle" color="silver" shape="cylinder" category="utensil" x="6.1" y="1.0" z="0.92" size_x="0.3" size_y="0.08" size_z="0.04" on="prep_table_top"/>
  <object id="squeeze_bottle_yellow" name="squeeze bottle" color="yellow" shape="cylinder" category="sauce" x="4.9" y="0.95" z="1.0" size_x="0.06" size_y="0.06" size_z="0.2" on="prep_table_top"/>
  <object id="box_of_eggs" name="box of eggs" color="brown" shape="cuboid" category="food" x="5.4" y="0.95" z="0.94" size_x="0.3" size_y="0.12" size_z="0.08" on="prep_table_top"/>

  <!-- objects: walk-in fridge (closed) -->
  <object id="butter" name="butter" color="yellow" shape="cuboid" category="food" x="7.3" y="1.2" z="0.33" size_x="0.12" size_y="0.07" size_z="0.06" on="walk_in_shelf_1"/>
  <object id="cream" name="cream" color="white" shape="cuboid" category="food" x="7.3" y="1.2" z="0.9" size_x="0.08" size_y="0.08" size_z="0.2" on="walk_in_shelf_2"/>
  <object id="rack_of_lamb" name="rack of lamb" color="red" shape="cuboid" category="food" x="7.3" y="1.2" z="1.35" size_x="0.3" size_y="0.15" size_z="0.1" on="walk_in_shelf_3"/>

  <!-- objects: spice cabinet (closed) -->
  <object id="salt" name="salt" color="white" shape="cylinder" category="spice" x="4.85" y="-1.5" z="0.06" size_x="0.06" size_y="0.06" size_z="0.12" on="spice_cabinet"/>
  <object id="pepper_grinder" name="pepper grinder" color="black" shape="cylinder" category="spice" x="5.15" y="-1.5" z="0.1" size_x="0.06" size_y="0.06" size_z="0.2" on="spice_cabinet"/>

  <!-- objects: dish pit -->
  <object id="plate_black" name="plate" color="black" shape="cylinder" category="dish" x="-1.4" y="-5.5" z="1.33" size_x="0.03" size_y="0.26" size_z="0.26" on="dish_rack_slot_1"/>
  <object id="tongs" name="tongs" color="silver" shape="cuboid" category="utensil" x="-1.2" y="-5.5" z="1.22" size_x="0.05" size_y="0.25" size_z="0.04" on="dish_rack_slot_2"/>
  <object id="scoop" name="scoop" color="silver" shape="cylinder" category="utensil" x="-1.0" y="-5.5" z="1.23" size_x="0.06" size_y="0.2" size_z="0.06" on="dish_rack_slot_3"/>
  <object id="glass" name="glass" color="clear" shape="cylinder" category="dish" x="1.0" y="-5.5" z="0.07" size_x="0.08" size_y="0.08" size_z="0.14" on="dishwasher"/>
</semantic_map>
