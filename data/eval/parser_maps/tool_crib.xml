<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="tool_crib" frame="world" unit="m">
  <robot id="arm" kind="fixed_manipulator" x="0" y="0" z="0.7"/>
  <!-- the issue counter in front of the arm: four numbered positions, three open bins, a scale and a tool case -->
  <location id="counter" name="counter" kind="furniture" x="0.55" y="0" z="0" size_x="0.5" size_y="1.6" size_z="0.9"/>
  <location id="counter_position_1" name="position 1 of the counter" kind="slot" parent="counter" x="0.42" y="-0.3" z="0.9" size_x="0.12" size_y="0.12" size_z="0.3"/>
  <location id="counter_position_2" name="position 2 of the counter" kind="slot" parent="counter" x="0.42" y="-0.1" z="0.9" size_x="0.12" size_y="0.12" size_z="0.3"/>
  <location id="counter_position_3" name="position 3 of the counter" kind="slot" parent="counter" x="0.42" y="0.1" z="0.9" size_x="0.12" size_y="0.12" size_z="0.3"/>
  <location id="counter_position_4" name="position 4 of the counter" kind="slot" parent="counter" x="0.42" y="0.3" z="0.9" size_x="0.12" size_y="0.12" size_z="0.3"/>
  <location id="bin_1" name="bin 1" kind="container" parent="counter" x="0.68" y="-0.4" z="0.9" size_x="0.2" size_y="0.25" size_z="0.15"/>
  <location id="bin_2" name="bin 2" kind="container" parent="counter" x="0.68" y="0" z="0.9" size_x="0.2" size_y="0.25" size_z="0.15"/>
  <location id="bin_3" name="bin 3" kind="container" parent="counter" x="0.68" y="0.4" z="0.9" size_x="0.2" size_y="0.25" size_z="0.15"/>
  <location id="weighing_scale" name="weighing scale" kind="surface" parent="counter" x="0.42" y="0.58" z="0.95" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="tool_case" name="tool case" kind="container" parent="counter" x="0.68" y="0.68" z="0.9" size_x="0.2" size_y="0.2" size_z="0.12" open="false"/>
  <!-- the rotating rack: three trays of three numbered slots each -->
  <location id="rack" name="rotating rack" kind="furniture" x="0" y="0.7" z="0" size_x="0.5" size_y="0.5" size_z="1.3"/>
  <location id="tray_1" name="tray 1" kind="surface" parent="rack" x="0" y="0.7" z="0.5" size_x="0.45" size_y="0.45" size_z="0.25"/>
  <location id="slot_11" name="slot 1 of tray 1" kind="slot" parent="tray_1" x="-0.14" y="0.7" z="0.5" size_x="0.12" size_y="0.3" size_z="0.25"/>
  <location id="slot_12" name="slot 2 of tray 1" kind="slot" parent="tray_1" x="0" y="0.7" z="0.5" size_x="0.12" size_y="0.3" size_z="0.25"/>
  <location id="slot_13" name="slot 3 of tray 1" kind="slot" parent="tray_1" x="0.14" y="0.7" z="0.5" size_x="0.12" size_y="0.3" size_z="0.25"/>
  <location id="tray_2" name="tray 2" kind="surface" parent="rack" x="0" y="0.7" z="0.8" size_x="0.45" size_y="0.45" size_z="0.25"/>
  <location id="slot_21" name="slot 1 of tray 2" kind="slot" parent="tray_2" x="-0.14" y="0.7" z="0.8" size_x="0.12" size_y="0.3" size_z="0.25"/>
  <location id="slot_22" name="slot 2 of tray 2" kind="slot" parent="tray_2" x="0" y="0.7" z="0.8" size_x="0.12" size_y="0.3" size_z="0.25"/>
  <location id="slot_23" name="slot 3 of tray 2" kind="slot" parent="tray_2" x="0.14" y="0.7" z="0.8" size_x="0.12" size_y="0.3" size_z="0.25"/>
  <location id="tray_3" name="tray 3" kind="surface" parent="rack" x="0" y="0.7" z="1.1" size_x="0.45" size_y="0.45" size_z="0.2"/>
  <location id="slot_31" name="slot 1 of tray 3" kind="slot" parent="tray_3" x="-0.14" y="0.7" z="1.1" size_x="0.12" size_y="0.3" size_z="0.2"/>
  <location id="slot_32" name="slot 2 of tray 3" kind="slot" parent="tray_3" x="0" y="0.7" z="1.1" size_x="0.12" size_y="0.3" size_z="0.2"/>
  <location id="slot_33" name="slot 3 of tray 3" kind="slot" parent="tray_3" x="0.14" y="0.7" z="1.1" size_x="0.12" size_y="0.3" size_z="0.2"/>
  <!-- the locked cabinet (closed), two numbered positions inside -->
  <location id="cabinet" name="cabinet" kind="container" x="0" y="-0.75" z="0" size_x="0.6" size_y="0.4" size_z="1.2" open="false"/>
  <location id="cabinet_position_1" name="position 1 of the cabinet" kind="slot" parent="cabinet" x="0" y="-0.75" z="0.4" size_x="0.5" size_y="0.3" size_z="0.3"/>
  <location id="cabinet_position_2" name="position 2 of the cabinet" kind="slot" parent="cabinet" x="0" y="-0.75" z="0.8" size_x="0.5" size_y="0.3" size_z="0.3"/>
  <!-- the hand-over hatch to the shop floor (closed) -->
  <location id="hatch" name="hand-over hatch" kind="container" x="-0.6" y="0" z="0.8" size_x="0.4" size_y="0.4" size_z="0.4" open="false"/>
  <!-- pegboard with four hooks, return shelf (free space) -->
  <location id="pegboard" name="pegboard" kind="furniture" x="-0.6" y="-0.6" z="0" size_x="0.1" size_y="0.8" size_z="1.6"/>
  <location id="hook_1" name="hook 1" kind="slot" parent="pegboard" x="-0.6" y="-0.9" z="1.2" size_x="0.1" size_y="0.15" size_z="0.35"/>
  <location id="hook_2" name="hook 2" kind="slot" parent="pegboard" x="-0.6" y="-0.7" z="1.2" size_x="0.1" size_y="0.15" size_z="0.35"/>
  <location id="hook_3" name="hook 3" kind="slot" parent="pegboard" x="-0.6" y="-0.5" z="1.2" size_x="0.1" size_y="0.15" size_z="0.35"/>
  <location id="hook_4" name="hook 4" kind="slot" parent="pegboard" x="-0.6" y="-0.3" z="1.2" size_x="0.1" size_y="0.15" size_z="0.35"/>
  <location id="return_shelf" name="return shelf" kind="furniture" x="-0.6" y="0.65" z="0" size_x="0.4" size_y="0.6" size_z="0.8"/>

  <!-- on the counter -->
  <object id="screwdriver_red" name="screwdriver" color="red" shape="cylinder" category="tool" x="0.42" y="-0.3" z="0.915" size_x="0.2" size_y="0.03" size_z="0.03" on="counter_position_1"/>
  <object id="tape_measure" name="tape measure" color="yellow" shape="cuboid" category="tool" x="0.42" y="-0.1" z="0.93" size_x="0.07" size_y="0.07" size_z="0.06" on="counter_position_2"/>
  <object id="tally_counter" name="tally counter" color="grey" shape="cuboid" category="tool" x="0.42" y="0.3" z="0.92" size_x="0.05" size_y="0.04" size_z="0.04" on="counter_position_4"/>
  <object id="clamp" name="clamp" color="orange" shape="cuboid" category="tool" x="0.65" y="-0.45" z="0.94" size_x="0.1" size_y="0.06" size_z="0.08" on="bin_1"/>
  <object id="marker_black" name="marker" color="black" shape="cylinder" category="consumable" x="0.72" y="-0.35" z="0.91" size_x="0.13" size_y="0.02" size_z="0.02" on="bin_1"/>
  <object id="gloves_grey" name="work gloves" color="grey" shape="cuboid" category="ppe" x="0.68" y="0" z="0.93" size_x="0.15" size_y="0.1" size_z="0.06" on="bin_2"/>
  <object id="gloves_orange" name="work gloves" color="orange" shape="cuboid" category="ppe" x="0.68" y="0.4" z="0.93" size_x="0.15" size_y="0.1" size_z="0.06" on="bin_3"/>
  <object id="hex_keys" name="hex key set" color="red" shape="cuboid" category="tool" x="0.68" y="0.68" z="0.915" size_x="0.1" size_y="0.05" size_z="0.03" on="tool_case"/>
  <!-- on the rotating rack -->
  <object id="screwdriver_blue" name="screwdriver" color="blue" shape="cylinder" category="tool" x="-0.14" y="0.7" z="0.515" size_x="0.03" size_y="0.2" size_z="0.03" on="slot_11"/>
  <object id="torque_wrench" name="torque wrench" color="black" shape="cylinder" category="tool" x="0" y="0.7" z="0.52" size_x="0.05" size_y="0.28" size_z="0.04" on="slot_12"/>
  <object id="marker_red" name="marker" color="red" shape="cylinder" category="consumable" x="0.14" y="0.7" z="0.51" size_x="0.02" size_y="0.13" size_z="0.02" on="slot_13"/>
  <object id="file" name="file" color="grey" shape="cuboid" category="tool" x="-0.14" y="0.7" z="0.81" size_x="0.03" size_y="0.25" size_z="0.02" on="slot_21"/>
  <object id="punch" name="punch" color="silver" shape="cylinder" category="tool" x="0" y="0.7" z="0.81" size_x="0.02" size_y="0.12" size_z="0.02" on="slot_22"/>
  <object id="wire_cutter" name="wire cutter" color="blue" shape="cuboid" category="tool" x="0.14" y="0.7" z="0.81" size_x="0.06" size_y="0.16" size_z="0.02" on="slot_23"/>
  <object id="safety_glasses" name="safety glasses" color="clear" shape="cuboid" category="ppe" x="-0.14" y="0.7" z="1.125" size_x="0.08" size_y="0.15" size_z="0.05" on="slot_31"/>
  <object id="oil_can" name="oil can" color="green" shape="cylinder" category="consumable" x="0" y="0.7" z="1.16" size_x="0.08" size_y="0.08" size_z="0.12" on="slot_32"/>
  <!-- in the cabinet and the hatch -->
  <object id="drill" name="drill" color="green" shape="cuboid" category="tool" x="0" y="-0.75" z="0.5" size_x="0.25" size_y="0.08" size_z="0.2" on="cabinet_position_1"/>
  <object id="drill_bits" name="box of drill bits" color="blue" shape="cuboid" category="consumable" x="0" y="-0.75" z="0.83" size_x="0.15" size_y="0.08" size_z="0.06" on="cabinet_position_2"/>
  <object id="caliper" name="caliper" color="silver" shape="cuboid" category="tool" x="-0.6" y="0" z="0.81" size_x="0.2" size_y="0.06" size_z="0.02" on="hatch"/>
  <!-- on the pegboard and the return shelf -->
  <object id="saw" name="saw" color="blue" shape="cuboid" category="tool" x="-0.6" y="-0.9" z="1.35" size_x="0.02" size_y="0.12" size_z="0.3" on="hook_1"/>
  <object id="cabinet_key" name="cabinet key" color="brass" shape="cuboid" category="key" x="-0.6" y="-0.7" z="1.225" size_x="0.01" size_y="0.03" size_z="0.05" on="hook_2"/>
  <object id="ear_defenders" name="ear defenders" color="red" shape="cuboid" category="ppe" x="-0.6" y="-0.5" z="1.29" size_x="0.08" size_y="0.14" size_z="0.18" on="hook_3"/>
  <object id="level" name="level" color="yellow" shape="cuboid" category="tool" x="-0.6" y="0.5" z="0.83" size_x="0.06" size_y="0.3" size_z="0.06" on="return_shelf"/>
  <object id="brush" name="brush" color="brown" shape="cuboid" category="consumable" x="-0.6" y="0.8" z="0.82" size_x="0.05" size_y="0.15" size_z="0.04" on="return_shelf"/>
</semantic_map>
