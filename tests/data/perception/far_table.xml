<?xml version="1.0" encoding="UTF-8"?>
<!-- A table with its extent, far from where table_six.xml's table stands. -->
<semantic_map version="1" scene="far_table" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="desk" name="desk" kind="furniture" x="0.5" y="1.6" z="0" size_x="0.5" size_y="0.8" size_z="0.75"/>
</semantic_map>
