<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="table_six" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="table" name="table" kind="furniture" x="0.5" y="0" z="0" size_x="0.5" size_y="0.8" size_z="0.42"/>
  <object id="object_1" name="block" color="red" shape="cube" x="0.4" y="-0.2" z="0.445" size_x="0.05" size_y="0.05" size_z="0.05" on="table"/>
  <object id="object_2" name="cylinder" color="blue" shape="cylinder" x="0.4" y="0" z="0.45" size_x="0.05" size_y="0.05" size_z="0.06" on="table"/>
  <object id="object_3" name="ball" color="green" shape="sphere" x="0.4" y="0.2" z="0.445" size_x="0.05" size_y="0.05" size_z="0.05" on="table"/>
  <object id="object_4" name="block" color="yellow" shape="cube" x="0.6" y="-0.2" z="0.45" size_x="0.06" size_y="0.06" size_z="0.06" on="table"/>
  <object id="object_5" name="cylinder" color="red" shape="cylinder" x="0.6" y="0.02" z="0.455" size_x="0.04" size_y="0.04" size_z="0.07" on="table"/>
  <object id="object_6" name="ball" color="blue" shape="sphere" x="0.62" y="0.2" z="0.45" size_x="0.06" size_y="0.06" size_z="0.06" on="table"/>
</semantic_map>
