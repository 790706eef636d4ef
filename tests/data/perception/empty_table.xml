<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="empty_table" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="table" name="table" kind="furniture" x="0.5" y="0" z="0" size_x="0.5" size_y="0.8" size_z="0.42"/>
</semantic_map>
