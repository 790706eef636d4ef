<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="stockroom" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0.5" y="0" z="0" at="stockroom"/>

  <!-- rooms -->
  <location id="stockroom" name="stockroom" kind="room" x="0" y="0" z="0" size_x="8" size_y="6" size_z="3"/>
  <location id="loading_bay" name="loading bay" kind="room" x="-6.5" y="0" z="0" size_x="5" size_y="6" size_z="3"/>
  <location id="shop_floor" name="shop floor" kind="room" x="9" y="0" z="0" size_x="10" size_y="8" size_z="3"/>

  <!-- stockroom: storage rack with two layers of numbered slots -->
  <location id="storage_rack" name="storage rack" kind="furniture" parent="stockroom" x="-2" y="2.5" z="0" size_x="0.5" size_y="1.5" size_z="1.6"/>
  <location id="rack_layer_1" name="bottom layer of the storage rack" kind="layer" parent="storage_rack" x="-2" y="2.5" z="0.4" size_x="0.5" size_y="1.5" size_z="0.6"/>
  <location id="rack_slot_1" name="rack slot 1" kind="slot" parent="rack_layer_1" x="-2" y="2.0" z="0.4" size_x="0.4" size_y="0.45" size_z="0.45"/>
  <location id="rack_slot_2" name="rack slot 2" kind="slot" parent="rack_layer_1" x="-2" y="2.5" z="0.4" size_x="0.4" size_y="0.45" size_z="0.45"/>
  <location id="rack_slot_3" name="rack slot 3" kind="slot" parent="rack_layer_1" x="-2" y="3.0" z="0.4" size_x="0.4" size_y="0.45" size_z="0.45"/>
  <location id="rack_layer_2" name="top layer of the storage rack" kind="layer" parent="storage_rack" x="-2" y="2.5" z="1.1" size_x="0.5" size_y="1.5" size_z="0.5"/>
  <location id="rack_slot_4" name="rack slot 4" kind="slot" parent="rack_layer_2" x="-2" y="2.0" z="1.1" size_x="0.4" size_y="0.45" size_z="0.45"/>
  <location id="rack_slot_5" name="rack slot 5" kind="slot" parent="rack_layer_2" x="-2" y="2.5" z="1.1" size_x="0.4" size_y="0.45" size_z="0.45"/>
  <location id="rack_slot_6" name="rack slot 6" kind="slot" parent="rack_layer_2" x="-2" y="3.0" z="1.1" size_x="0.4" size_y="0.45" size_z="0.45"/>

  <!-- stockroom: walk-in chiller (closed) with three shelf positions -->
  <location id="chiller" name="chiller" kind="container" parent="stockroom" x="2.5" y="2.3" z="0" size_x="1.2" size_y="1.0" size_z="2.0" open="false"/>
  <location id="chiller_position_1" name="position 1 of the chiller" kind="slot" parent="chiller" x="2.5" y="2.3" z="0.5" size_x="1.0" size_y="0.8" size_z="0.4"/>
  <location id="chiller_position_2" name="position 2 of the chiller" kind="slot" parent="chiller" x="2.5" y="2.3" z="1.0" size_x="1.0" size_y="0.8" size_z="0.4"/>
  <location id="chiller_position_3" name="position 3 of the chiller" kind="slot" parent="chiller" x="2.5" y="2.3" z="1.5" size_x="1.0" size_y="0.8" size_z="0.4"/>

  <!-- stockroom: a closed crate with a lid, and a packing table -->
  <location id="lidded_crate" name="lidded crate" kind="container" parent="stockroom" x="1.0" y="-2.0" z="0" size_x="0.6" size_y="0.4" size_z="0.35" open="false"/>
  <location id="packing_table" name="packing table" kind="furniture" parent="stockroom" x="-1.0" y="-2.0" z="0" size_x="1.2" size_y="0.7" size_z="0.9"/>

  <!-- loading bay -->
  <location id="pallet" name="pallet" kind="furniture" parent="loading_bay" x="-7" y="1.5" z="0" size_x="1.2" size_y="1.0" size_z="0.15"/>
  <location id="trolley" name="trolley" kind="furniture" parent="loading_bay" x="-6" y="-1.5" z="0" size_x="0.9" size_y="0.6" size_z="0.8"/>
  <location id="returns_bin" name="returns bin" kind="container" parent="loading_bay" x="-8" y="-2" z="0" size_x="0.6" size_y="0.6" size_z="0.8" open="true"/>

  <!-- shop floor: checkout counter with three positions -->
  <location id="checkout_counter" name="checkout counter" kind="furniture" parent="shop_floor" x="6" y="-2.5" z="0" size_x="0.6" size_y="2.0" size_z="0.9"/>
  <location id="checkout_position_1" name="position 1 of the checkout counter" kind="slot" parent="checkout_counter" x="6" y="-3.2" z="0.9" size_x="0.4" size_y="0.5" size_z="0.35"/>
  <location id="checkout_position_2" name="position 2 of the checkout counter" kind="slot" parent="checkout_counter" x="6" y="-2.5" z="0.9" size_x="0.4" size_y="0.5" size_z="0.35"/>
  <location id="checkout_position_3" name="position 3 of the checkout counter" kind="slot" parent="checkout_counter" x="6" y="-1.8" z="0.9" size_x="0.4" size_y="0.5" size_z="0.35"/>

  <!-- shop floor: display shelf with two layers of three positions -->
  <location id="display_shelf" name="display shelf" kind="furniture" parent="shop_floor" x="10" y="3.2" z="0" size_x="0.5" size_y="1.8" size_z="1.6"/>
  <location id="display_layer_1" name="layer 1 of the display shelf" kind="layer" parent="display_shelf" x="10" y="3.2" z="0.5" size_x="0.5" size_y="1.8" size_z="0.55"/>
  <location id="display_position_11" name="position 1 of layer 1 of the display shelf" kind="slot" parent="display_layer_1" x="10" y="2.6" z="0.5" size_x="0.4" size_y="0.5" size_z="0.45"/>
  <location id="display_position_12" name="position 2 of layer 1 of the display shelf" kind="slot" parent="display_layer_1" x="10" y="3.2" z="0.5" size_x="0.4" size_y="0.5" size_z="0.45"/>
  <location id="display_position_13" name="position 3 of layer 1 of the display shelf" kind="slot" parent="display_layer_1" x="10" y="3.8" z="0.5" size_x="0.4" size_y="0.5" size_z="0.45"/>
  <location id="display_layer_2" name="layer 2 of the display shelf" kind="layer" parent="display_shelf" x="10" y="3.2" z="1.1" size_x="0.5" size_y="1.8" size_z="0.5"/>
  <location id="display_position_21" name="position 1 of layer 2 of the display shelf" kind="slot" parent="display_layer_2" x="10" y="2.6" z="1.1" size_x="0.4" size_y="0.5" size_z="0.45"/>
  <location id="display_position_22" name="position 2 of layer 2 of the display shelf" kind="slot" parent="display_layer_2" x="10" y="3.2" z="1.1" size_x="0.4" size_y="0.5" size_z="0.45"/>
  <location id="display_position_23" name="position 3 of layer 2 of the display shelf" kind="slot" parent="display_layer_2" x="10" y="3.8" z="1.1" size_x="0.4" size_y="0.5" size_z="0.45"/>

  <!-- shop floor: bread shelf, fruit stand, closed ice cream freezer -->
  <location id="bread_shelf" name="bread shelf" kind="furniture" parent="shop_floor" x="12" y="3.2" z="0" size_x="0.5" size_y="1.2" size_z="1.0"/>
  <location id="fruit_stand" name="fruit stand" kind="furniture" parent="shop_floor" x="9" y="-1" z="0" size_x="1.0" size_y="0.8" size_z="0.8"/>
  <location id="freezer" name="ice cream freezer" kind="container" parent="shop_floor" x="12.5" y="-2.5" z="0" size_x="1.5" size_y="0.8" size_z="0.9" open="false"/>

  <!-- objects: storage rack -->
  <object id="rice_bag" name="bag of rice" color="white" shape="cuboid" category="dry_goods" x="-2" y="2.0" z="0.55" size_x="0.2" size_y="0.3" size_z="0.3" on="rack_slot_1"/>
  <object id="olive_oil" name="bottle of olive oil" color="green" shape="cylinder" category="dry_goods" x="-2" y="2.5" z="0.54" size_x="0.08" size_y="0.08" size_z="0.28" on="rack_slot_2"/>
  <object id="tomato_tin" name="tin of tomatoes" color="red" shape="cylinder" category="dry_goods" x="-2" y="2.0" z="1.155" size_x="0.08" size_y="0.08" size_z="0.11" on="rack_slot_4"/>
  <object id="toilet_paper" name="pack of toilet paper" color="white" shape="cuboid" category="household" x="-2" y="2.5" z="1.25" size_x="0.25" size_y="0.25" size_z="0.3" on="rack_slot_5"/>
  <object id="spray" name="spray" color="blue" shape="cylinder" category="household" x="-2" y="3.0" z="1.225" size_x="0.07" size_y="0.07" size_z="0.25" on="rack_slot_6"/>
  <!-- objects: chiller (closed) -->
  <object id="milk" name="milk" color="white" shape="cuboid" category="dairy" x="2.5" y="2.3" z="0.6" size_x="0.07" size_y="0.07" size_z="0.2" on="chiller_position_1"/>
  <object id="yogurt" name="yogurt" color="pink" shape="cylinder" category="dairy" x="2.5" y="2.3" z="1.04" size_x="0.08" size_y="0.08" size_z="0.08" on="chiller_position_2"/>
  <!-- objects: lidded crate (closed) -->
  <object id="egg_carton" name="carton of eggs" color="brown" shape="cuboid" category="dairy" x="1.0" y="-2.0" z="0.035" size_x="0.3" size_y="0.1" size_z="0.07" on="lidded_crate"/>
  <!-- objects: packing table -->
  <object id="tape" name="tape" color="brown" shape="cylinder" category="supplies" x="-1.3" y="-2.0" z="0.925" size_x="0.1" size_y="0.1" size_z="0.05" on="packing_table"/>
  <object id="wrap" name="wrap" color="transparent" shape="cylinder" category="supplies" x="-0.7" y="-2.0" z="0.925" size_x="0.3" size_y="0.05" size_z="0.05" on="packing_table"/>
  <!-- objects: loading bay -->
  <object id="crate_red" name="crate" color="red" shape="cuboid" category="crate" x="-7.3" y="1.5" z="0.3" size_x="0.4" size_y="0.3" size_z="0.3" on="pallet"/>
  <object id="crate_blue" name="crate" color="blue" shape="cuboid" category="crate" x="-6.7" y="1.5" z="0.3" size_x="0.4" size_y="0.3" size_z="0.3" on="pallet"/>
  <object id="water_pack" name="pack of water" color="blue" shape="cuboid" category="drink" x="-6" y="-1.5" z="0.925" size_x="0.3" size_y="0.2" size_z="0.25" on="trolley"/>
  <!-- objects: checkout counter -->
  <object id="can_red" name="can" color="red" shape="cylinder" category="drink" x="6" y="-3.2" z="0.96" size_x="0.066" size_y="0.066" size_z="0.12" on="checkout_position_1"/>
  <object id="can_green" name="can" color="green" shape="cylinder" category="drink" x="6" y="-2.5" z="0.96" size_x="0.066" size_y="0.066" size_z="0.12" on="checkout_position_2"/>
  <!-- objects: display shelf -->
  <object id="cereal" name="box of cereal" color="yellow" shape="cuboid" category="dry_goods" x="10" y="2.6" z="0.65" size_x="0.2" size_y="0.07" size_z="0.3" on="display_position_11"/>
  <object id="coffee" name="coffee" color="brown" shape="cuboid" category="dry_goods" x="10" y="3.2" z="0.58" size_x="0.1" size_y="0.1" size_z="0.16" on="display_position_12"/>
  <object id="tea" name="tea" color="green" shape="cuboid" category="dry_goods" x="10" y="2.6" z="1.15" size_x="0.15" size_y="0.08" size_z="0.1" on="display_position_21"/>
  <!-- objects: bread shelf -->
  <object id="bread" name="bread" color="yellow" shape="cuboid" category="bakery" x="12" y="2.9" z="1.06" size_x="0.3" size_y="0.12" size_z="0.12" on="bread_shelf"/>
  <object id="roll" name="roll" color="brown" shape="sphere" category="bakery" x="12" y="3.5" z="1.04" size_x="0.08" size_y="0.08" size_z="0.08" on="bread_shelf"/>
  <!-- objects: fruit stand -->
  <object id="apple_red" name="apple" color="red" shape="sphere" category="fruit" x="8.8" y="-1.1" z="0.84" size_x="0.08" size_y="0.08" size_z="0.08" on="fruit_stand"/>
  <object id="apple_green" name="apple" color="green" shape="sphere" category="fruit" x="9.0" y="-0.8" z="0.84" size_x="0.08" size_y="0.08" size_z="0.08" on="fruit_stand"/>
  <object id="squash" name="squash" color="yellow" shape="sphere" category="vegetable" x="9.3" y="-1.1" z="0.86" size_x="0.12" size_y="0.12" size_z="0.12" on="fruit_stand"/>
  <!-- objects: ice cream freezer (closed) -->
  <object id="ice_cream" name="ice cream" color="white" shape="cylinder" category="frozen" x="12.5" y="-2.5" z="0.06" size_x="0.15" size_y="0.15" size_z="0.12" on="freezer"/>
</semantic_map>
