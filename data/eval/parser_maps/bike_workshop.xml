<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="bike_workshop" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0" y="0" z="0" at="workshop"/>
  <location id="workshop" name="workshop" kind="room" x="0" y="0" z="0" size_x="6" size_y="5" size_z="3"/>
  <location id="storeroom" name="storeroom" kind="room" x="5.5" y="0" z="0" size_x="4" size_y="4" size_z="3"/>
  <location id="work_stand" name="work stand" kind="furniture" parent="workshop" x="1.5" y="1.5" z="0" size_x="0.6" size_y="0.6" size_z="1.0"/>
  <location id="stand_tray" name="tray of the work stand" kind="surface" parent="work_stand" x="1.5" y="1.5" z="1.0" size_x="0.4" size_y="0.3" size_z="0.4"/>
  <location id="workbench" name="workbench" kind="furniture" parent="workshop" x="-1.5" y="1.8" z="0" size_x="1.8" size_y="0.6" size_z="0.9"/>
  <location id="bench_position_1" name="position 1 of the workbench" kind="slot" parent="workbench" x="-2.25" y="1.8" z="0.9" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="bench_position_2" name="position 2 of the workbench" kind="slot" parent="workbench" x="-1.95" y="1.8" z="0.9" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="bench_position_3" name="position 3 of the workbench" kind="slot" parent="workbench" x="-1.65" y="1.8" z="0.9" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="bench_position_4" name="position 4 of the workbench" kind="slot" parent="workbench" x="-1.35" y="1.8" z="0.9" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="bench_position_5" name="position 5 of the workbench" kind="slot" parent="workbench" x="-1.05" y="1.8" z="0.9" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="bench_position_6" name="position 6 of the workbench" kind="slot" parent="workbench" x="-0.75" y="1.8" z="0.9" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="pegboard" name="pegboard" kind="furniture" parent="workshop" x="-2.8" y="-0.5" z="0" size_x="0.1" size_y="1.5" size_z="1.5"/>
  <location id="hook_1" name="hook 1" kind="slot" parent="pegboard" x="-2.8" y="-1.1" z="1.5" size_x="0.1" size_y="0.25" size_z="0.4"/>
  <location id="hook_2" name="hook 2" kind="slot" parent="pegboard" x="-2.8" y="-0.8" z="1.5" size_x="0.1" size_y="0.25" size_z="0.4"/>
  <location id="hook_3" name="hook 3" kind="slot" parent="pegboard" x="-2.8" y="-0.5" z="1.5" size_x="0.1" size_y="0.25" size_z="0.4"/>
  <location id="hook_4" name="hook 4" kind="slot" parent="pegboard" x="-2.8" y="-0.2" z="1.5" size_x="0.1" size_y="0.25" size_z="0.4"/>
  <location id="hook_5" name="hook 5" kind="slot" parent="pegboard" x="-2.8" y="0.1" z="1.5" size_x="0.1" size_y="0.25" size_z="0.4"/>
  <location id="parts_rack" name="parts bins" kind="furniture" parent="workshop" x="0.5" y="-2.0" z="0" size_x="1.2" size_y="0.4" size_z="1.4"/>
  <location id="bin_row_1" name="bin row 1" kind="layer" parent="parts_rack" x="0.5" y="-2.0" z="0.5" size_x="1.2" size_y="0.4" size_z="0.3"/>
  <location id="bin_11" name="slot 1 of bin row 1" kind="slot" parent="bin_row_1" x="0.05" y="-2.0" z="0.5" size_x="0.25" size_y="0.3" size_z="0.25"/>
  <location id="bin_12" name="slot 2 of bin row 1" kind="slot" parent="bin_row_1" x="0.35" y="-2.0" z="0.5" size_x="0.25" size_y="0.3" size_z="0.25"/>
  <location id="bin_13" name="slot 3 of bin row 1" kind="slot" parent="bin_row_1" x="0.65" y="-2.0" z="0.5" size_x="0.25" size_y="0.3" size_z="0.25"/>
  <location id="bin_14" name="slot 4 of bin row 1" kind="slot" parent="bin_row_1" x="0.95" y="-2.0" z="0.5" size_x="0.25" size_y="0.3" size_z="0.25"/>
  <location id="bin_row_2" name="bin row 2" kind="layer" parent="parts_rack" x="0.5" y="-2.0" z="1.0" size_x="1.2" size_y="0.4" size_z="0.3"/>
  <location id="bin_21" name="slot 1 of bin row 2" kind="slot" parent="bin_row_2" x="0.05" y="-2.0" z="1.0" size_x="0.25" size_y="0.3" size_z="0.25"/>
  <location id="bin_22" name="slot 2 of bin row 2" kind="slot" parent="bin_row_2" x="0.35" y="-2.0" z="1.0" size_x="0.25" size_y="0.3" size_z="0.25"/>
  <location id="bin_23" name="slot 3 of bin row 2" kind="slot" parent="bin_row_2" x="0.65" y="-2.0" z="1.0" size_x="0.25" size_y="0.3" size_z="0.25"/>
  <location id="bin_24" name="slot 4 of bin row 2" kind="slot" parent="bin_row_2" x="0.95" y="-2.0" z="1.0" size_x="0.25" size_y="0.3" size_z="0.25"/>
  <location id="tool_cabinet" name="tool cabinet" kind="container" parent="workshop" x="2.3" y="-1.5" z="0" size_x="0.6" size_y="0.5" size_z="1.2" open="false"/>
  <location id="cabinet_position_1" name="position 1 of the tool cabinet" kind="slot" parent="tool_cabinet" x="2.3" y="-1.5" z="0.3" size_x="0.5" size_y="0.4" size_z="0.25"/>
  <location id="cabinet_position_2" name="position 2 of the tool cabinet" kind="slot" parent="tool_cabinet" x="2.3" y="-1.5" z="0.65" size_x="0.5" size_y="0.4" size_z="0.25"/>
  <location id="cabinet_position_3" name="position 3 of the tool cabinet" kind="slot" parent="tool_cabinet" x="2.3" y="-1.5" z="0.95" size_x="0.5" size_y="0.4" size_z="0.2"/>
  <location id="scrap_bin" name="scrap bin" kind="container" parent="workshop" x="2.5" y="1.8" z="0" size_x="0.4" size_y="0.4" size_z="0.6" open="true"/>
  <location id="tire_rack" name="tire rack" kind="furniture" parent="storeroom" x="4.5" y="1.5" z="0" size_x="1.0" size_y="0.4" size_z="0.8"/>
  <location id="storage_shelf" name="storage shelf" kind="furniture" parent="storeroom" x="6.8" y="1.2" z="0" size_x="0.4" size_y="1.2" size_z="1.6"/>
  <location id="top_shelf" name="top shelf" kind="layer" parent="storage_shelf" x="6.8" y="1.2" z="1.2" size_x="0.4" size_y="1.2" size_z="0.35"/>
  <location id="bottom_shelf" name="bottom shelf" kind="layer" parent="storage_shelf" x="6.8" y="1.2" z="0.4" size_x="0.4" size_y="1.2" size_z="0.35"/>
  <location id="parts_box" name="spare parts box" kind="container" parent="storeroom" x="6.5" y="-1.2" z="0" size_x="0.5" size_y="0.4" size_z="0.4" open="false"/>
  <object id="bottle_red" name="water bottle" color="red" shape="cylinder" category="accessory" x="-2.25" y="1.8" z="1.0" size_x="0.07" size_y="0.07" size_z="0.2" on="bench_position_1"/>
  <object id="bottle_blue" name="water bottle" color="blue" shape="cylinder" category="accessory" x="6.8" y="0.9" z="1.3" size_x="0.07" size_y="0.07" size_z="0.2" on="top_shelf"/>
  <object id="lever_yellow" name="tire lever" color="yellow" shape="cuboid" category="tool" x="-1.95" y="1.8" z="0.905" size_x="0.12" size_y="0.02" size_z="0.01" on="bench_position_2"/>
  <object id="lever_blue" name="tire lever" color="blue" shape="cuboid" category="tool" x="0.05" y="-2.0" z="0.505" size_x="0.12" size_y="0.02" size_z="0.01" on="bin_11"/>
  <object id="chain" name="chain" color="silver" shape="cuboid" category="part" x="1.5" y="1.5" z="1.015" size_x="0.15" size_y="0.1" size_z="0.03" on="stand_tray"/>
  <object id="chain_checker" name="chain checker" color="black" shape="cuboid" category="tool" x="0.35" y="-2.0" z="0.51" size_x="0.1" size_y="0.03" size_z="0.02" on="bin_12"/>
  <object id="light" name="light" color="white" shape="cylinder" category="accessory" x="0.65" y="-2.0" z="0.54" size_x="0.05" size_y="0.05" size_z="0.08" on="bin_13"/>
  <object id="inner_tube" name="inner tube" color="black" shape="cylinder" category="part" x="0.05" y="-2.0" z="1.025" size_x="0.15" size_y="0.15" size_z="0.05" on="bin_21"/>
  <object id="brake_pads" name="brake pads" color="grey" shape="cuboid" category="part" x="0.35" y="-2.0" z="1.01" size_x="0.05" size_y="0.04" size_z="0.02" on="bin_22"/>
  <object id="bell" name="bell" color="silver" shape="cylinder" category="accessory" x="0.65" y="-2.0" z="1.025" size_x="0.06" size_y="0.06" size_z="0.05" on="bin_23"/>
  <object id="hex_keys" name="hex key set" color="red" shape="cuboid" category="tool" x="-1.65" y="1.8" z="0.915" size_x="0.12" size_y="0.06" size_z="0.03" on="bench_position_3"/>
  <object id="file" name="file" color="grey" shape="cuboid" category="tool" x="-1.35" y="1.8" z="0.905" size_x="0.2" size_y="0.03" size_z="0.01" on="bench_position_4"/>
  <object id="spoke_wrench" name="spoke wrench" color="red" shape="cylinder" category="tool" x="-1.05" y="1.8" z="0.905" size_x="0.06" size_y="0.06" size_z="0.01" on="bench_position_5"/>
  <object id="brush" name="brush" color="green" shape="cuboid" category="tool" x="-2.8" y="-1.1" z="1.625" size_x="0.05" size_y="0.05" size_z="0.25" on="hook_1"/>
  <object id="lock" name="lock" color="black" shape="cuboid" category="accessory" x="-2.8" y="-0.8" z="1.625" size_x="0.05" size_y="0.15" size_z="0.25" on="hook_2"/>
  <object id="torque_wrench" name="torque wrench" color="black" shape="cuboid" category="tool" x="2.3" y="-1.5" z="0.325" size_x="0.4" size_y="0.05" size_z="0.05" on="cabinet_position_1"/>
  <object id="cassette_tool" name="cassette tool" color="grey" shape="cylinder" category="tool" x="2.3" y="-1.5" z="0.7" size_x="0.05" size_y="0.05" size_z="0.1" on="cabinet_position_2"/>
  <object id="stand_pump" name="stand pump" color="blue" shape="cylinder" category="tool" x="1.0" y="-0.6" z="0.325" size_x="0.2" size_y="0.2" size_z="0.65" on="workshop"/>
  <object id="rag" name="rag" color="white" shape="cuboid" category="consumable" x="2.5" y="1.8" z="0.015" size_x="0.2" size_y="0.2" size_z="0.03" on="scrap_bin"/>
  <object id="tire" name="tire" color="black" shape="cylinder" category="part" x="4.5" y="1.5" z="1.1" size_x="0.6" size_y="0.05" size_z="0.6" on="tire_rack"/>
  <object id="saddle" name="saddle" color="black" shape="cuboid" category="part" x="6.8" y="1.2" z="0.45" size_x="0.28" size_y="0.15" size_z="0.1" on="bottom_shelf"/>
  <object id="grease" name="grease" color="yellow" shape="cylinder" category="consumable" x="6.8" y="1.5" z="1.23" size_x="0.08" size_y="0.08" size_z="0.06" on="top_shelf"/>
  <object id="brake_cable" name="brake cable" color="silver" shape="cuboid" category="part" x="6.5" y="-1.2" z="0.01" size_x="0.2" size_y="0.2" size_z="0.02" on="parts_box"/>
</semantic_map>
