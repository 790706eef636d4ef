<?xml version="1.0" encoding="UTF-8"?>
<!-- A fixed arm at a workbench: two trays and a bin, no slots, no sizes but the bench's. -->
<semantic_map version="1" scene="workbench" frame="world" unit="m">
  <robot id="arm" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="bench" name="workbench" kind="furniture" x="0.45" y="0" z="0"
            size_x="0.6" size_y="1.0" size_z="0.72"/>
  <location id="left_tray" name="left tray" kind="surface" parent="bench" x="0.45" y="0.3" z="0.74"/>
  <location id="right_tray" name="right tray" kind="surface" parent="bench" x="0.45" y="-0.3" z="0.74"/>
  <object id="bolt_box" name="box of bolts" color="blue" shape="cuboid" category="part"
          x="0.4" y="0.3" z="0.77" size_x="0.08" size_y="0.05" size_z="0.06" on="left_tray"/>
  <object id="red_cube" name="cube" color="red" shape="cube" x="0.5" y="0.25" z="0.765"
          size_x="0.05" size_y="0.05" size_z="0.05" on="left_tray"/>
  <object id="gear" name="gear" color="grey" shape="cylinder" x="0.45" y="-0.3" z="0.77" on="right_tray"/>
</semantic_map>
