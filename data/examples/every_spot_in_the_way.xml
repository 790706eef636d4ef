<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="every_spot_in_the_way" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="table" name="table" kind="furniture" x="0.4" y="0" z="-0.7" size_x="0.35" size_y="0.7" size_z="0.7"/>
  <location id="table_slot_1" name="slot 1 of the table" kind="slot" parent="table" x="0.32" y="0.24" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="table_slot_2" name="slot 2 of the table" kind="slot" parent="table" x="0.32" y="0.12" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="table_slot_3" name="slot 3 of the table" kind="slot" parent="table" x="0.32" y="-0.12" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="table_slot_4" name="slot 4 of the table" kind="slot" parent="table" x="0.47" y="0.24" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <object id="item_1" name="cup" color="yellow" shape="cube" x="0.32" y="-0.12" z="0.03" size_x="0.04" size_y="0.06" size_z="0.06" on="table_slot_3"/>
  <object id="item_2" name="block" color="blue" shape="sphere" x="0.47" y="0.24" z="0.025" size_x="0.06" size_y="0.06" size_z="0.05" on="table_slot_4"/>
  <object id="item_3" name="can" color="white" shape="cylinder" x="0.32" y="0.12" z="0.025" size_x="0.06" size_y="0.04" size_z="0.05" on="table_slot_2"/>
</semantic_map>
