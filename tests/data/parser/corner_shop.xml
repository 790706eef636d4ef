<?xml version="1.0" encoding="UTF-8"?>
<!-- A test map for the parser: names of several words, names that are everyday words, two
     objects that share a name. Written for tests/parser_context_test.cpp. -->
<semantic_map version="1" scene="corner_shop" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="counter" name="counter" kind="furniture" x="0.5" y="0" z="0" size_x="0.5" size_y="1.2" size_z="0.9"/>
  <location id="counter_spot_1" name="spot 1 of the counter" kind="slot" parent="counter" x="0.5" y="-0.4" z="0.9" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="counter_spot_2" name="spot 2 of the counter" kind="slot" parent="counter" x="0.5" y="0" z="0.9" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="counter_spot_3" name="spot 3 of the counter" kind="slot" parent="counter" x="0.5" y="0.4" z="0.9" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="rack" name="rack" kind="furniture" x="-0.6" y="0" z="0" size_x="0.3" size_y="1.0" size_z="1.4"/>
  <location id="rack_shelf_1" name="shelf 1" kind="layer" parent="rack" x="-0.6" y="0" z="0.4"/>
  <location id="rack_slot_11" name="slot 1 of shelf 1" kind="slot" parent="rack_shelf_1" x="-0.6" y="-0.3" z="0.4" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="rack_slot_12" name="slot 2 of shelf 1" kind="slot" parent="rack_shelf_1" x="-0.6" y="0" z="0.4" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="rack_slot_13" name="slot 3 of shelf 1" kind="slot" parent="rack_shelf_1" x="-0.6" y="0.3" z="0.4" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="rack_shelf_2" name="shelf 2" kind="layer" parent="rack" x="-0.6" y="0" z="0.9"/>
  <location id="rack_slot_21" name="slot 1 of shelf 2" kind="slot" parent="rack_shelf_2" x="-0.6" y="-0.3" z="0.9" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="rack_slot_22" name="slot 2 of shelf 2" kind="slot" parent="rack_shelf_2" x="-0.6" y="0" z="0.9" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="rack_slot_23" name="slot 3 of shelf 2" kind="slot" parent="rack_shelf_2" x="-0.6" y="0.3" z="0.9" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <object id="item_1" name="soda can" color="red" shape="cylinder" category="drink" x="0.5" y="-0.4" z="0.9" size_x="0.07" size_y="0.07" size_z="0.12" on="counter_spot_1"/>
  <object id="item_2" name="can" color="silver" shape="cylinder" category="food" x="0.5" y="0" z="0.9" size_x="0.08" size_y="0.08" size_z="0.11" on="counter_spot_2"/>
  <object id="item_3" name="paper towels" color="white" shape="cylinder" category="household" x="-0.6" y="-0.3" z="0.4" size_x="0.12" size_y="0.12" size_z="0.25" on="rack_slot_11"/>
  <object id="item_4" name="cube" color="blue" shape="box" category="toy" x="-0.6" y="0" z="0.4" size_x="0.05" size_y="0.05" size_z="0.05" on="rack_slot_12"/>
  <object id="item_5" name="cube" color="blue" shape="box" category="toy" x="-0.6" y="-0.3" z="0.9" size_x="0.05" size_y="0.05" size_z="0.05" on="rack_slot_21"/>
  <object id="item_6" name="hot sauce" color="orange" shape="bottle" category="food" x="0.5" y="0.4" z="0.9" size_x="0.05" size_y="0.05" size_z="0.18" on="counter_spot_3"/>
  <object id="item_7" name="cup" color="green" shape="cylinder" category="kitchenware" x="-0.6" y="0.3" z="0.9" size_x="0.08" size_y="0.08" size_z="0.1" on="rack_slot_23"/>
</semantic_map>
