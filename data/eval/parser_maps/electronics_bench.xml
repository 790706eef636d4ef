<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="electronics_bench" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>

  <!-- the bench: its top is at z = 0 -->
  <location id="bench" name="workbench" kind="furniture" x="0.5" y="0" z="-0.75" size_x="0.8" size_y="1.6" size_z="0.75"/>

  <!-- assembly mat with four numbered positions -->
  <location id="assembly_mat" name="assembly mat" kind="surface" parent="bench" x="0.36" y="0" z="0" size_x="0.3" size_y="0.4" size_z="0.3"/>
  <location id="mat_position_1" name="position 1 of the assembly mat" kind="slot" parent="assembly_mat" x="0.3" y="-0.1" z="0" size_x="0.1" size_y="0.1" size_z="0.15"/>
  <location id="mat_position_2" name="position 2 of the assembly mat" kind="slot" parent="assembly_mat" x="0.3" y="0.1" z="0" size_x="0.1" size_y="0.1" size_z="0.15"/>
  <location id="mat_position_3" name="position 3 of the assembly mat" kind="slot" parent="assembly_mat" x="0.42" y="-0.1" z="0" size_x="0.1" size_y="0.1" size_z="0.15"/>
  <location id="mat_position_4" name="position 4 of the assembly mat" kind="slot" parent="assembly_mat" x="0.42" y="0.1" z="0" size_x="0.1" size_y="0.1" size_z="0.15"/>

  <!-- two parts trays with six numbered slots each -->
  <location id="left_tray" name="left tray" kind="surface" parent="bench" x="0.55" y="0.4" z="0.02" size_x="0.2" size_y="0.3" size_z="0.1"/>
  <location id="slot_11" name="slot 1 of the left tray" kind="slot" parent="left_tray" x="0.5" y="0.3" z="0.02" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="slot_12" name="slot 2 of the left tray" kind="slot" parent="left_tray" x="0.5" y="0.4" z="0.02" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="slot_13" name="slot 3 of the left tray" kind="slot" parent="left_tray" x="0.5" y="0.5" z="0.02" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="slot_14" name="slot 4 of the left tray" kind="slot" parent="left_tray" x="0.6" y="0.3" z="0.02" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="slot_15" name="slot 5 of the left tray" kind="slot" parent="left_tray" x="0.6" y="0.4" z="0.02" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="slot_16" name="slot 6 of the left tray" kind="slot" parent="left_tray" x="0.6" y="0.5" z="0.02" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="right_tray" name="right tray" kind="surface" parent="bench" x="0.55" y="-0.4" z="0.02" size_x="0.2" size_y="0.3" size_z="0.1"/>
  <location id="slot_21" name="slot 1 of the right tray" kind="slot" parent="right_tray" x="0.5" y="-0.5" z="0.02" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="slot_22" name="slot 2 of the right tray" kind="slot" parent="right_tray" x="0.5" y="-0.4" z="0.02" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="slot_23" name="slot 3 of the right tray" kind="slot" parent="right_tray" x="0.5" y="-0.3" z="0.02" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="slot_24" name="slot 4 of the right tray" kind="slot" parent="right_tray" x="0.6" y="-0.5" z="0.02" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="slot_25" name="slot 5 of the right tray" kind="slot" parent="right_tray" x="0.6" y="-0.4" z="0.02" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="slot_26" name="slot 6 of the right tray" kind="slot" parent="right_tray" x="0.6" y="-0.3" z="0.02" size_x="0.08" size_y="0.08" size_z="0.1"/>

  <!-- soldering station: a raised base with an iron stand and a solder reel holder -->
  <location id="soldering_station" name="soldering station" kind="surface" parent="bench" x="0.25" y="0.45" z="0.1" size_x="0.2" size_y="0.25" size_z="0.3"/>
  <location id="iron_stand" name="iron stand" kind="slot" parent="soldering_station" x="0.25" y="0.39" z="0.1" size_x="0.1" size_y="0.1" size_z="0.25"/>
  <location id="reel_holder" name="solder reel holder" kind="slot" parent="soldering_station" x="0.25" y="0.51" z="0.1" size_x="0.1" size_y="0.1" size_z="0.15"/>

  <!-- other places on the bench -->
  <location id="board_holder" name="board holder" kind="slot" parent="bench" x="0.3" y="-0.45" z="0" size_x="0.15" size_y="0.12" size_z="0.1"/>
  <location id="cable_tray" name="cable tray" kind="surface" parent="bench" x="0.75" y="0.65" z="0" size_x="0.15" size_y="0.2" size_z="0.1"/>
  <location id="test_pad" name="test pad" kind="surface" parent="bench" x="0.7" y="0" z="0" size_x="0.15" size_y="0.3" size_z="0.2"/>
  <location id="storage_box" name="storage box" kind="container" parent="bench" x="0.3" y="-0.66" z="0" size_x="0.2" size_y="0.18" size_z="0.1" open="false"/>
  <location id="tool_rack" name="tool rack" kind="furniture" parent="bench" x="0.85" y="0" z="0" size_x="0.1" size_y="0.6" size_z="0.4"/>
  <location id="hook_1" name="hook 1 of the tool rack" kind="slot" parent="tool_rack" x="0.85" y="-0.2" z="0.25" size_x="0.08" size_y="0.1" size_z="0.15"/>
  <location id="hook_2" name="hook 2 of the tool rack" kind="slot" parent="tool_rack" x="0.85" y="0" z="0.25" size_x="0.08" size_y="0.1" size_z="0.15"/>
  <location id="hook_3" name="hook 3 of the tool rack" kind="slot" parent="tool_rack" x="0.85" y="0.2" z="0.25" size_x="0.08" size_y="0.1" size_z="0.15"/>

  <!-- parts drawers beside the bench: a cabinet with two closed drawers -->
  <location id="parts_cabinet" name="parts cabinet" kind="furniture" x="0.4" y="1.05" z="-0.75" size_x="0.4" size_y="0.4" size_z="0.75"/>
  <location id="top_drawer" name="top drawer" kind="container" parent="parts_cabinet" x="0.4" y="1.05" z="-0.2" size_x="0.35" size_y="0.35" size_z="0.15" open="false"/>
  <location id="top_drawer_1" name="position 1 of the top drawer" kind="slot" parent="top_drawer" x="0.4" y="0.97" z="-0.2" size_x="0.15" size_y="0.15" size_z="0.12"/>
  <location id="top_drawer_2" name="position 2 of the top drawer" kind="slot" parent="top_drawer" x="0.4" y="1.13" z="-0.2" size_x="0.15" size_y="0.15" size_z="0.12"/>
  <location id="bottom_drawer" name="bottom drawer" kind="container" parent="parts_cabinet" x="0.4" y="1.05" z="-0.5" size_x="0.35" size_y="0.35" size_z="0.2" open="false"/>

  <!-- an open scrap bin on the floor -->
  <location id="scrap_bin" name="scrap bin" kind="container" x="0.5" y="-1.05" z="-0.75" size_x="0.25" size_y="0.25" size_z="0.4" open="true"/>

  <!-- parts in the trays -->
  <object id="item_1" name="wire spool" color="red" shape="cylinder" category="part" x="0.5" y="0.3" z="0.045" size_x="0.06" size_y="0.06" size_z="0.05" on="slot_11"/>
  <object id="item_2" name="wire spool" color="black" shape="cylinder" category="part" x="0.5" y="0.4" z="0.045" size_x="0.06" size_y="0.06" size_z="0.05" on="slot_12"/>
  <object id="item_3" name="capacitor" color="blue" shape="cylinder" category="part" x="0.5" y="0.5" z="0.04" size_x="0.03" size_y="0.03" size_z="0.04" on="slot_13"/>
  <object id="item_4" name="pack of resistors" color="brown" shape="cuboid" category="part" x="0.6" y="0.3" z="0.035" size_x="0.06" size_y="0.04" size_z="0.03" on="slot_14"/>
  <object id="item_5" name="capacitor" color="black" shape="cylinder" category="part" x="0.5" y="-0.5" z="0.04" size_x="0.03" size_y="0.03" size_z="0.04" on="slot_21"/>
  <object id="item_6" name="LED" color="green" shape="cylinder" category="part" x="0.5" y="-0.4" z="0.03" size_x="0.02" size_y="0.02" size_z="0.02" on="slot_22"/>
  <object id="item_7" name="switch" color="black" shape="cuboid" category="part" x="0.5" y="-0.3" z="0.035" size_x="0.04" size_y="0.02" size_z="0.03" on="slot_23"/>
  <object id="item_8" name="clip" color="red" shape="cuboid" category="tool" x="0.6" y="-0.5" z="0.03" size_x="0.05" size_y="0.02" size_z="0.02" on="slot_24"/>
  <object id="item_9" name="fuse" color="white" shape="cylinder" category="part" x="0.6" y="-0.4" z="0.03" size_x="0.02" size_y="0.02" size_z="0.02" on="slot_25"/>

  <!-- on the assembly mat -->
  <object id="item_10" name="fan" color="grey" shape="cuboid" category="part" x="0.3" y="-0.1" z="0.0125" size_x="0.06" size_y="0.06" size_z="0.025" on="mat_position_1"/>
  <object id="item_11" name="flux pen" color="yellow" shape="cylinder" category="consumable" x="0.3" y="0.1" z="0.01" size_x="0.13" size_y="0.02" size_z="0.02" on="mat_position_2"/>
  <object id="item_12" name="tape" color="blue" shape="cylinder" category="consumable" x="0.42" y="-0.1" z="0.0125" size_x="0.07" size_y="0.07" size_z="0.025" on="mat_position_3"/>

  <!-- in the closed drawers and the closed box -->
  <object id="item_13" name="bag of screws" color="grey" shape="cuboid" category="part" x="0.4" y="0.97" z="-0.18" size_x="0.1" size_y="0.08" size_z="0.04" on="top_drawer_1"/>
  <object id="item_14" name="battery" color="black" shape="cuboid" category="part" x="0.4" y="1.05" z="-0.475" size_x="0.05" size_y="0.03" size_z="0.05" on="bottom_drawer"/>
  <object id="item_15" name="heat shrink tube" color="black" shape="cylinder" category="consumable" x="0.3" y="-0.66" z="0.01" size_x="0.12" size_y="0.02" size_z="0.02" on="storage_box"/>

  <!-- tools hanging on the rack -->
  <object id="item_16" name="tweezers" color="silver" shape="cuboid" category="tool" x="0.85" y="-0.2" z="0.31" size_x="0.02" size_y="0.01" size_z="0.12" on="hook_1"/>
  <object id="item_17" name="wire cutter" color="red" shape="cuboid" category="tool" x="0.85" y="0" z="0.31" size_x="0.05" size_y="0.02" size_z="0.12" on="hook_2"/>
  <object id="item_18" name="pick" color="silver" shape="cylinder" category="tool" x="0.85" y="0.2" z="0.32" size_x="0.01" size_y="0.01" size_z="0.14" on="hook_3"/>

  <!-- the rest of the bench -->
  <object id="item_19" name="USB cable" color="white" shape="cuboid" category="part" x="0.75" y="0.65" z="0.015" size_x="0.1" size_y="0.1" size_z="0.03" on="cable_tray"/>
  <object id="item_20" name="multimeter" color="yellow" shape="cuboid" category="tool" x="0.7" y="-0.07" z="0.025" size_x="0.08" size_y="0.14" size_z="0.05" on="test_pad"/>
  <object id="item_21" name="brush" color="black" shape="cylinder" category="tool" x="0.7" y="0.09" z="0.01" size_x="0.12" size_y="0.02" size_z="0.02" on="test_pad"/>
  <object id="item_22" name="circuit board" color="green" shape="cuboid" category="part" x="0.3" y="-0.45" z="0.005" size_x="0.1" size_y="0.08" size_z="0.01" on="board_holder"/>
  <object id="item_23" name="soldering iron" color="blue" shape="cylinder" category="tool" x="0.25" y="0.39" z="0.2" size_x="0.03" size_y="0.03" size_z="0.2" on="iron_stand"/>
  <object id="item_24" name="solder reel" color="silver" shape="cylinder" category="consumable" x="0.25" y="0.51" z="0.125" size_x="0.07" size_y="0.07" size_z="0.05" on="reel_holder"/>
</semantic_map>
