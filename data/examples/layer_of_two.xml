<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="layer_of_two" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="table" name="table" kind="furniture" x="0.4" y="0" z="-0.7" size_x="0.35" size_y="0.7" size_z="0.7"/>
  <location id="table_slot_1" name="slot 1 of the table" kind="slot" parent="table" x="0.32" y="0" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="table_slot_2" name="slot 2 of the table" kind="slot" parent="table" x="0.32" y="0.12" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="table_slot_3" name="slot 3 of the table" kind="slot" parent="table" x="0.32" y="0.24" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="table_slot_4" name="slot 4 of the table" kind="slot" parent="table" x="0.32" y="-0.24" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="table_slot_5" name="slot 5 of the table" kind="slot" parent="table" x="0.47" y="0" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="table_slot_6" name="slot 6 of the table" kind="slot" parent="table" x="0.47" y="0.12" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="shelf" name="shelf" kind="furniture" x="0.75" y="0" z="0" size_x="0.15" size_y="0.6" size_z="0.9"/>
  <location id="layer_1" name="layer 1" kind="layer" parent="shelf" x="0.75" y="0" z="0.3" size_x="0.15" size_y="0.6" size_z="0.25"/>
  <location id="layer_1_slot_1" name="slot 1 of the layer_1" kind="slot" parent="layer_1" x="0.75" y="-0.2" z="0.3" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="layer_1_slot_2" name="slot 2 of the layer_1" kind="slot" parent="layer_1" x="0.75" y="0.2" z="0.3" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="far_table" name="far table" kind="furniture" x="1.5" y="0.3" z="-0.7" size_x="0.3" size_y="0.3" size_z="0.7"/>
  <location id="far_table_slot_1" name="slot 1 of the far_table" kind="slot" parent="far_table" x="1.5" y="0.3" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <object id="item_1" name="cup" color="blue" shape="cuboid" x="0.47" y="0.12" z="0.04" size_x="0.04" size_y="0.05" size_z="0.08" on="table_slot_6"/>
  <object id="item_2" name="ball" color="yellow" shape="cuboid" x="0.32" y="0.12" z="0.05" size_x="0.06" size_y="0.05" size_z="0.1" on="table_slot_2"/>
  <object id="item_3" name="bottle" color="yellow" shape="cube" x="0.47" y="0" z="0.02" size_x="0.04" size_y="0.04" size_z="0.04" on="table_slot_5"/>
  <object id="item_4" name="box" color="green" shape="cube" x="0.75" y="0.2" z="0.33999999999999997" size_x="0.05" size_y="0.04" size_z="0.08" on="layer_1_slot_2"/>
</semantic_map>
