<?xml version="1.0" encoding="UTF-8"?>
<!-- A table with two objects, and a side table that table_no_extents.xml does not know. -->
<semantic_map version="1" scene="side_table" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="table" name="table" kind="furniture" x="0.5" y="0" z="0" size_x="0.5" size_y="0.6" size_z="0.42"/>
  <location id="side_table" name="side table" kind="furniture" x="0.55" y="0.5" z="0" size_x="0.25" size_y="0.25" size_z="0.5"/>
  <object id="object_1" name="block" color="red" shape="cube" x="0.4" y="-0.2" z="0.445" size_x="0.05" size_y="0.05" size_z="0.05" on="table"/>
  <object id="object_2" name="cylinder" color="blue" shape="cylinder" x="0.55" y="0.05" z="0.45" size_x="0.05" size_y="0.05" size_z="0.06" on="table"/>
  <object id="object_3" name="block" color="green" shape="cube" x="0.55" y="0.5" z="0.525" size_x="0.05" size_y="0.05" size_z="0.05" on="side_table"/>
</semantic_map>
