<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="two_tables" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="table" name="table" kind="furniture" x="0.45" y="-0.3" z="0" size_x="0.4" size_y="0.4" size_z="0.42"/>
  <location id="low_table" name="low table" kind="furniture" x="0.5" y="0.33" z="0" size_x="0.4" size_y="0.4" size_z="0.3"/>
  <object id="object_1" name="block" color="green" shape="cube" x="0.4" y="-0.35" z="0.445" size_x="0.05" size_y="0.05" size_z="0.05" on="table"/>
  <object id="object_2" name="cylinder" color="yellow" shape="cylinder" x="0.52" y="-0.22" z="0.45" size_x="0.05" size_y="0.05" size_z="0.06" on="table"/>
  <object id="object_3" name="ball" color="red" shape="sphere" x="0.45" y="0.3" z="0.325" size_x="0.05" size_y="0.05" size_z="0.05" on="low_table"/>
  <object id="object_4" name="block" color="blue" shape="cube" x="0.58" y="0.4" z="0.33" size_x="0.06" size_y="0.06" size_z="0.06" on="low_table"/>
</semantic_map>
