<?xml version="1.0" encoding="UTF-8"?>
<!-- Garage workshop (workbench, locked-style tool cabinet next to it, storage shelves with three
     boards) and the utility room with the washing machine. -->
<semantic_map version="1" scene="garage" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0" y="0" z="0" at="garage"/>
  <location id="garage" name="garage" kind="room" x="0" y="0" z="0"/>
  <location id="utility_room" name="utility room" kind="room" x="4.5" y="0" z="0"/>
  <location id="workbench" name="workbench" kind="furniture" parent="garage" x="1.2" y="1.5" z="0"/>
  <location id="tool_cabinet" name="tool cabinet" kind="container" parent="garage" x="0.0" y="1.6" z="0" open="false"/>
  <location id="storage_shelves" name="storage shelves" kind="furniture" parent="garage" x="-1.5" y="-0.5" z="0"/>
  <location id="shelf_bottom" name="bottom shelf" kind="layer" parent="storage_shelves" x="-1.5" y="-0.5" z="0.4"/>
  <location id="shelf_middle" name="middle shelf" kind="layer" parent="storage_shelves" x="-1.5" y="-0.5" z="0.8"/>
  <location id="shelf_top" name="top shelf" kind="layer" parent="storage_shelves" x="-1.5" y="-0.5" z="1.2"/>
  <location id="washing_machine" name="washing machine" kind="furniture" parent="utility_room" x="4.5" y="1.4" z="0"/>
  <object id="cordless_drill" name="cordless drill" color="green" shape="cuboid" category="tool"
          x="-0.1" y="1.6" z="0.40" size_x="0.18" size_y="0.07" size_z="0.20" on="tool_cabinet"/>
  <object id="tape_measure" name="tape measure" color="yellow" shape="cuboid" category="tool"
          x="0.15" y="1.5" z="0.32" size_x="0.07" size_y="0.07" size_z="0.04" on="tool_cabinet"/>
  <object id="paint_can" name="can of paint" color="white" shape="cylinder"
          x="-1.7" y="-0.5" z="0.46" size_x="0.11" size_y="0.11" size_z="0.12" on="shelf_bottom"/>
  <object id="nail_box" name="box of nails" color="red" shape="cuboid"
          x="-1.7" y="-0.5" z="0.82" size_x="0.10" size_y="0.06" size_z="0.04" on="shelf_middle"/>
  <object id="spray_can" name="can of spray lubricant" color="blue" shape="cylinder"
          x="-1.75" y="-0.5" z="1.23" on="shelf_top"/>
  <object id="flashlight" name="flashlight" color="black" shape="cylinder" category="tool"
          x="0.95" y="1.63" z="0.92" size_x="0.04" size_y="0.16" size_z="0.04" on="workbench"/>
  <object id="work_gloves" name="pair of work gloves" color="orange" shape="cuboid"
          x="1.35" y="1.65" z="0.915" size_x="0.20" size_y="0.12" size_z="0.03" on="workbench"/>
  <object id="detergent" name="bottle of detergent" color="purple" shape="cuboid"
          x="4.4" y="1.4" z="0.95" size_x="0.12" size_y="0.08" size_z="0.20" on="washing_machine"/>
</semantic_map>
