<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="laundry_room" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0.5" y="0.2" z="0" at="laundry_room"/>
  <location id="laundry_room" name="laundry room" kind="room" x="0" y="0" z="0" size_x="5" size_y="4" size_z="2.6"/>
  <location id="hallway" name="hallway" kind="room" x="4.5" y="0" z="0" size_x="3" size_y="4" size_z="2.6"/>
  <location id="washer" name="washer" kind="container" parent="laundry_room" x="-2.0" y="1.5" z="0" size_x="0.6" size_y="0.6" size_z="0.85" open="false"/>
  <location id="dryer" name="dryer" kind="container" parent="laundry_room" x="-1.3" y="1.5" z="0" size_x="0.6" size_y="0.6" size_z="0.85" open="false"/>
  <location id="supply_cupboard" name="supply cupboard" kind="container" parent="laundry_room" x="2.0" y="1.6" z="0" size_x="0.8" size_y="0.4" size_z="1.8" open="false"/>
  <location id="cupboard_position_1" name="position 1 of the supply cupboard" kind="slot" parent="supply_cupboard" x="1.75" y="1.6" z="0.6" size_x="0.2" size_y="0.3" size_z="0.4"/>
  <location id="cupboard_position_2" name="position 2 of the supply cupboard" kind="slot" parent="supply_cupboard" x="2.0" y="1.6" z="0.6" size_x="0.2" size_y="0.3" size_z="0.4"/>
  <location id="cupboard_position_3" name="position 3 of the supply cupboard" kind="slot" parent="supply_cupboard" x="2.25" y="1.6" z="0.6" size_x="0.2" size_y="0.3" size_z="0.4"/>
  <location id="folding_table" name="folding table" kind="furniture" parent="laundry_room" x="0" y="-1.5" z="0" size_x="1.2" size_y="0.6" size_z="0.8"/>
  <location id="table_position_1" name="position 1 of the folding table" kind="slot" parent="folding_table" x="-0.5" y="-1.5" z="0.8" size_x="0.18" size_y="0.3" size_z="0.3"/>
  <location id="table_position_2" name="position 2 of the folding table" kind="slot" parent="folding_table" x="-0.3" y="-1.5" z="0.8" size_x="0.18" size_y="0.3" size_z="0.3"/>
  <location id="table_position_3" name="position 3 of the folding table" kind="slot" parent="folding_table" x="-0.1" y="-1.5" z="0.8" size_x="0.18" size_y="0.3" size_z="0.3"/>
  <location id="table_position_4" name="position 4 of the folding table" kind="slot" parent="folding_table" x="0.1" y="-1.5" z="0.8" size_x="0.18" size_y="0.3" size_z="0.3"/>
  <location id="table_position_5" name="position 5 of the folding table" kind="slot" parent="folding_table" x="0.3" y="-1.5" z="0.8" size_x="0.18" size_y="0.3" size_z="0.3"/>
  <location id="table_position_6" name="position 6 of the folding table" kind="slot" parent="folding_table" x="0.5" y="-1.5" z="0.8" size_x="0.18" size_y="0.3" size_z="0.3"/>
  <location id="ironing_board" name="ironing board" kind="furniture" parent="laundry_room" x="1.2" y="0" z="0" size_x="0.35" size_y="1.2" size_z="0.9"/>
  <location id="ironing_board_top" name="top of the ironing board" kind="surface" parent="ironing_board" x="1.2" y="-0.15" z="0.9" size_x="0.35" size_y="0.8" size_z="0.4"/>
  <location id="iron_rest" name="iron rest" kind="surface" parent="ironing_board" x="1.2" y="0.45" z="0.9" size_x="0.3" size_y="0.25" size_z="0.3"/>
  <location id="wall_shelf" name="wall shelf" kind="furniture" parent="laundry_room" x="-2.3" y="-0.5" z="0" size_x="0.3" size_y="1.0" size_z="1.6"/>
  <location id="bottom_shelf" name="bottom shelf" kind="layer" parent="wall_shelf" x="-2.3" y="-0.5" z="0.5" size_x="0.3" size_y="1.0" size_z="0.5"/>
  <location id="bottom_shelf_slot_1" name="slot 1 of the bottom shelf" kind="slot" parent="bottom_shelf" x="-2.3" y="-0.875" z="0.5" size_x="0.2" size_y="0.2" size_z="0.4"/>
  <location id="bottom_shelf_slot_2" name="slot 2 of the bottom shelf" kind="slot" parent="bottom_shelf" x="-2.3" y="-0.625" z="0.5" size_x="0.2" size_y="0.2" size_z="0.4"/>
  <location id="bottom_shelf_slot_3" name="slot 3 of the bottom shelf" kind="slot" parent="bottom_shelf" x="-2.3" y="-0.375" z="0.5" size_x="0.2" size_y="0.2" size_z="0.4"/>
  <location id="bottom_shelf_slot_4" name="slot 4 of the bottom shelf" kind="slot" parent="bottom_shelf" x="-2.3" y="-0.125" z="0.5" size_x="0.2" size_y="0.2" size_z="0.4"/>
  <location id="top_shelf" name="top shelf" kind="layer" parent="wall_shelf" x="-2.3" y="-0.5" z="1.1" size_x="0.3" size_y="1.0" size_z="0.4"/>
  <location id="top_shelf_slot_1" name="slot 1 of the top shelf" kind="slot" parent="top_shelf" x="-2.3" y="-0.875" z="1.1" size_x="0.2" size_y="0.2" size_z="0.35"/>
  <location id="top_shelf_slot_2" name="slot 2 of the top shelf" kind="slot" parent="top_shelf" x="-2.3" y="-0.625" z="1.1" size_x="0.2" size_y="0.2" size_z="0.35"/>
  <location id="top_shelf_slot_3" name="slot 3 of the top shelf" kind="slot" parent="top_shelf" x="-2.3" y="-0.375" z="1.1" size_x="0.2" size_y="0.2" size_z="0.35"/>
  <location id="top_shelf_slot_4" name="slot 4 of the top shelf" kind="slot" parent="top_shelf" x="-2.3" y="-0.125" z="1.1" size_x="0.2" size_y="0.2" size_z="0.35"/>
  <location id="laundry_basket" name="laundry basket" kind="container" parent="laundry_room" x="-0.5" y="0.8" z="0" size_x="0.5" size_y="0.4" size_z="0.5"/>
  <location id="drying_rack" name="drying rack" kind="furniture" parent="laundry_room" x="0.8" y="1.5" z="0" size_x="0.8" size_y="0.5" size_z="1.2"/>
  <location id="towel_rail" name="towel rail" kind="furniture" parent="laundry_room" x="2.3" y="-1.5" z="0" size_x="0.15" size_y="0.8" size_z="1.0"/>
  <location id="hall_table" name="hall table" kind="furniture" parent="hallway" x="4.5" y="1.5" z="0" size_x="1.0" size_y="0.5" size_z="0.8"/>
  <location id="wicker_basket" name="wicker basket" kind="container" parent="hallway" x="4.0" y="-1.5" z="0" size_x="0.5" size_y="0.5" size_z="0.4"/>
  <object id="towel_1" name="towel" color="blue" shape="cuboid" category="laundry" x="-0.62" y="0.8" z="0.04" size_x="0.22" size_y="0.25" size_z="0.08" on="laundry_basket"/>
  <object id="jeans" name="jeans" color="blue" shape="cuboid" category="laundry" x="-0.38" y="0.8" z="0.05" size_x="0.2" size_y="0.2" size_z="0.1" on="laundry_basket"/>
  <object id="towel_2" name="towel" color="white" shape="cuboid" category="laundry" x="-1.3" y="1.5" z="0.04" size_x="0.3" size_y="0.25" size_z="0.08" on="dryer"/>
  <object id="shirt" name="shirt" color="green" shape="cuboid" category="laundry" x="-2.0" y="1.5" z="0.04" size_x="0.3" size_y="0.25" size_z="0.08" on="washer"/>
  <object id="sock_1" name="sock" color="black" shape="cuboid" category="laundry" x="-0.5" y="-1.5" z="0.815" size_x="0.1" size_y="0.2" size_z="0.03" on="table_position_1"/>
  <object id="sock_2" name="sock" color="white" shape="cuboid" category="laundry" x="-0.3" y="-1.5" z="0.815" size_x="0.1" size_y="0.2" size_z="0.03" on="table_position_2"/>
  <object id="lint_roller" name="lint roller" color="red" shape="cylinder" category="tool" x="-0.1" y="-1.5" z="0.83" size_x="0.06" size_y="0.15" size_z="0.06" on="table_position_3"/>
  <object id="stain_remover" name="stain remover" color="green" shape="cylinder" category="supply" x="0.1" y="-1.5" z="0.9" size_x="0.07" size_y="0.07" size_z="0.2" on="table_position_4"/>
  <object id="iron" name="iron" color="grey" shape="cuboid" category="tool" x="1.2" y="0.45" z="0.975" size_x="0.12" size_y="0.22" size_z="0.15" on="iron_rest"/>
  <object id="pillowcase" name="pillowcase" color="white" shape="cuboid" category="laundry" x="1.2" y="-0.15" z="0.91" size_x="0.3" size_y="0.4" size_z="0.02" on="ironing_board_top"/>
  <object id="starch_spray" name="starch spray" color="white" shape="cylinder" category="supply" x="-2.3" y="-0.875" z="1.21" size_x="0.07" size_y="0.07" size_z="0.22" on="top_shelf_slot_1"/>
  <object id="detergent" name="laundry detergent" color="blue" shape="cuboid" category="supply" x="-2.3" y="-0.625" z="1.24" size_x="0.12" size_y="0.18" size_z="0.28" on="top_shelf_slot_2"/>
  <object id="softener" name="fabric softener" color="pink" shape="cuboid" category="supply" x="-2.3" y="-0.375" z="1.23" size_x="0.1" size_y="0.15" size_z="0.26" on="top_shelf_slot_3"/>
  <object id="brush" name="brush" color="brown" shape="cuboid" category="tool" x="-2.3" y="-0.875" z="0.53" size_x="0.06" size_y="0.18" size_z="0.06" on="bottom_shelf_slot_1"/>
  <object id="clothespins" name="box of clothespins" color="yellow" shape="cuboid" category="supply" x="-2.3" y="-0.625" z="0.54" size_x="0.15" size_y="0.1" size_z="0.08" on="bottom_shelf_slot_2"/>
  <object id="bleach" name="bottle of bleach" color="white" shape="cylinder" category="supply" x="1.75" y="1.6" z="0.74" size_x="0.1" size_y="0.1" size_z="0.28" on="cupboard_position_1"/>
  <object id="dryer_sheets" name="box of dryer sheets" color="orange" shape="cuboid" category="supply" x="2.0" y="1.6" z="0.66" size_x="0.18" size_y="0.12" size_z="0.12" on="cupboard_position_2"/>
  <object id="hanger_1" name="hanger" color="red" shape="cuboid" category="tool" x="0.6" y="1.5" z="1.3" size_x="0.4" size_y="0.05" size_z="0.2" on="drying_rack"/>
  <object id="hanger_2" name="hanger" color="black" shape="cuboid" category="tool" x="1.0" y="1.5" z="1.3" size_x="0.4" size_y="0.05" size_z="0.2" on="drying_rack"/>
  <object id="sweater" name="wool sweater" color="grey" shape="cuboid" category="laundry" x="4.0" y="-1.5" z="0.05" size_x="0.3" size_y="0.3" size_z="0.1" on="wicker_basket"/>
  <object id="scoop" name="scoop" color="green" shape="cuboid" category="tool" x="4.2" y="1.5" z="0.83" size_x="0.1" size_y="0.08" size_z="0.06" on="hall_table"/>
  <object id="press_cloth" name="press cloth" color="white" shape="cuboid" category="laundry" x="4.55" y="1.5" z="0.805" size_x="0.3" size_y="0.3" size_z="0.01" on="hall_table"/>
  <object id="measuring_cup" name="measuring cup" color="clear" shape="cylinder" category="tool" x="4.88" y="1.5" z="0.85" size_x="0.08" size_y="0.08" size_z="0.1" on="hall_table"/>
</semantic_map>
