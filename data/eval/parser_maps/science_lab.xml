<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="science_lab" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0.9"/>

  <!-- the lab bench and what stands on it -->
  <location id="bench" name="lab bench" kind="furniture" x="0.5" y="0" z="0" size_x="0.6" size_y="1.2" size_z="0.9"/>
  <location id="bench_mat" name="bench mat" kind="surface" parent="bench" x="0.4" y="0" z="0.9" size_x="0.3" size_y="0.3" size_z="0.4"/>

  <location id="tube_rack" name="test tube rack" kind="surface" parent="bench" x="0.35" y="0.4" z="0.92" size_x="0.08" size_y="0.4" size_z="0.15"/>
  <location id="rack_slot_1" name="slot 1 of the test tube rack" kind="slot" parent="tube_rack" x="0.35" y="0.25" z="0.92" size_x="0.03" size_y="0.03" size_z="0.15"/>
  <location id="rack_slot_2" name="slot 2 of the test tube rack" kind="slot" parent="tube_rack" x="0.35" y="0.31" z="0.92" size_x="0.03" size_y="0.03" size_z="0.15"/>
  <location id="rack_slot_3" name="slot 3 of the test tube rack" kind="slot" parent="tube_rack" x="0.35" y="0.37" z="0.92" size_x="0.03" size_y="0.03" size_z="0.15"/>
  <location id="rack_slot_4" name="slot 4 of the test tube rack" kind="slot" parent="tube_rack" x="0.35" y="0.43" z="0.92" size_x="0.03" size_y="0.03" size_z="0.15"/>
  <location id="rack_slot_5" name="slot 5 of the test tube rack" kind="slot" parent="tube_rack" x="0.35" y="0.49" z="0.92" size_x="0.03" size_y="0.03" size_z="0.15"/>
  <location id="rack_slot_6" name="slot 6 of the test tube rack" kind="slot" parent="tube_rack" x="0.35" y="0.55" z="0.92" size_x="0.03" size_y="0.03" size_z="0.15"/>

  <location id="beaker_tray" name="beaker tray" kind="surface" parent="bench" x="0.45" y="-0.35" z="0.91" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="tray_position_1" name="position 1 of the beaker tray" kind="slot" parent="beaker_tray" x="0.38" y="-0.42" z="0.91" size_x="0.12" size_y="0.12" size_z="0.25"/>
  <location id="tray_position_2" name="position 2 of the beaker tray" kind="slot" parent="beaker_tray" x="0.52" y="-0.42" z="0.91" size_x="0.12" size_y="0.12" size_z="0.25"/>
  <location id="tray_position_3" name="position 3 of the beaker tray" kind="slot" parent="beaker_tray" x="0.38" y="-0.28" z="0.91" size_x="0.12" size_y="0.12" size_z="0.25"/>
  <location id="tray_position_4" name="position 4 of the beaker tray" kind="slot" parent="beaker_tray" x="0.52" y="-0.28" z="0.91" size_x="0.12" size_y="0.12" size_z="0.25"/>

  <location id="water_bath" name="water bath" kind="container" parent="bench" x="0.6" y="0.4" z="0.9" size_x="0.2" size_y="0.25" size_z="0.15" open="true"/>
  <location id="hot_plate" name="hot plate" kind="surface" parent="bench" x="0.68" y="0" z="0.95" size_x="0.18" size_y="0.18" size_z="0.3"/>
  <location id="sink" name="sink" kind="surface" parent="bench" x="0.7" y="-0.4" z="0.75" size_x="0.16" size_y="0.3" size_z="0.3"/>

  <!-- two drawers under the bench top, both shut -->
  <location id="drawer_top" name="top drawer" kind="container" parent="bench" x="0.3" y="-0.3" z="0.72" size_x="0.35" size_y="0.4" size_z="0.12" open="false"/>
  <location id="drawer_bottom" name="bottom drawer" kind="container" parent="bench" x="0.3" y="-0.3" z="0.5" size_x="0.35" size_y="0.4" size_z="0.15" open="false"/>

  <!-- the fume cupboard at the end of the bench, sash down -->
  <location id="fume_cupboard" name="fume cupboard" kind="container" x="0.5" y="-0.95" z="0.9" size_x="0.5" size_y="0.5" size_z="0.8" open="false"/>
  <location id="fume_position_1" name="position 1 of the fume cupboard" kind="slot" parent="fume_cupboard" x="0.5" y="-1.1" z="0.9" size_x="0.12" size_y="0.12" size_z="0.3"/>
  <location id="fume_position_2" name="position 2 of the fume cupboard" kind="slot" parent="fume_cupboard" x="0.5" y="-0.95" z="0.9" size_x="0.12" size_y="0.12" size_z="0.3"/>
  <location id="fume_position_3" name="position 3 of the fume cupboard" kind="slot" parent="fume_cupboard" x="0.5" y="-0.8" z="0.9" size_x="0.12" size_y="0.12" size_z="0.3"/>

  <!-- a glass waste bin on the floor beside the bench -->
  <location id="waste_bin" name="glass waste bin" kind="container" x="0.45" y="0.8" z="0" size_x="0.25" size_y="0.25" size_z="0.6"/>

  <!-- the reagent shelf behind the bench -->
  <location id="reagent_shelf" name="reagent shelf" kind="furniture" x="0.95" y="0" z="0" size_x="0.25" size_y="1.0" size_z="1.6"/>
  <location id="shelf_1" name="shelf 1" kind="layer" parent="reagent_shelf" x="0.95" y="0" z="1.1" size_x="0.25" size_y="1.0" size_z="0.25"/>
  <location id="position_11" name="position 1 of shelf 1" kind="slot" parent="shelf_1" x="0.95" y="-0.3" z="1.1" size_x="0.15" size_y="0.15" size_z="0.22"/>
  <location id="position_12" name="position 2 of shelf 1" kind="slot" parent="shelf_1" x="0.95" y="-0.1" z="1.1" size_x="0.15" size_y="0.15" size_z="0.22"/>
  <location id="position_13" name="position 3 of shelf 1" kind="slot" parent="shelf_1" x="0.95" y="0.1" z="1.1" size_x="0.15" size_y="0.15" size_z="0.22"/>
  <location id="position_14" name="position 4 of shelf 1" kind="slot" parent="shelf_1" x="0.95" y="0.3" z="1.1" size_x="0.15" size_y="0.15" size_z="0.22"/>
  <location id="shelf_2" name="shelf 2" kind="layer" parent="reagent_shelf" x="0.95" y="0" z="1.4" size_x="0.25" size_y="1.0" size_z="0.2"/>
  <location id="position_21" name="position 1 of shelf 2" kind="slot" parent="shelf_2" x="0.95" y="-0.3" z="1.4" size_x="0.15" size_y="0.15" size_z="0.18"/>
  <location id="position_22" name="position 2 of shelf 2" kind="slot" parent="shelf_2" x="0.95" y="-0.1" z="1.4" size_x="0.15" size_y="0.15" size_z="0.18"/>
  <location id="position_23" name="position 3 of shelf 2" kind="slot" parent="shelf_2" x="0.95" y="0.1" z="1.4" size_x="0.15" size_y="0.15" size_z="0.18"/>
  <location id="position_24" name="position 4 of shelf 2" kind="slot" parent="shelf_2" x="0.95" y="0.3" z="1.4" size_x="0.15" size_y="0.15" size_z="0.18"/>

  <!-- test tubes: one name, four colors -->
  <object id="tube_1" name="test tube" color="red" shape="cylinder" category="glassware" x="0.35" y="0.25" z="0.98" size_x="0.02" size_y="0.02" size_z="0.12" on="rack_slot_1"/>
  <object id="tube_2" name="test tube" color="blue" shape="cylinder" category="glassware" x="0.35" y="0.31" z="0.98" size_x="0.02" size_y="0.02" size_z="0.12" on="rack_slot_2"/>
  <object id="tube_3" name="test tube" color="green" shape="cylinder" category="glassware" x="0.35" y="0.43" z="0.98" size_x="0.02" size_y="0.02" size_z="0.12" on="rack_slot_4"/>
  <object id="tube_4" name="test tube" color="yellow" shape="cylinder" category="glassware" x="0.35" y="0.49" z="0.98" size_x="0.02" size_y="0.02" size_z="0.12" on="rack_slot_5"/>

  <!-- the beaker tray -->
  <object id="beaker_1" name="beaker" color="red" shape="cylinder" category="glassware" x="0.38" y="-0.42" z="0.96" size_x="0.08" size_y="0.08" size_z="0.1" on="tray_position_1"/>
  <object id="beaker_2" name="beaker" color="blue" shape="cylinder" category="glassware" x="0.52" y="-0.42" z="0.96" size_x="0.08" size_y="0.08" size_z="0.1" on="tray_position_2"/>
  <object id="flask" name="conical flask" color="clear" shape="cone" category="glassware" x="0.38" y="-0.28" z="0.98" size_x="0.09" size_y="0.09" size_z="0.14" on="tray_position_3"/>

  <!-- the bench mat -->
  <object id="measuring_cylinder" name="measuring cylinder" color="clear" shape="cylinder" category="glassware" x="0.33" y="-0.08" z="1.0" size_x="0.05" size_y="0.05" size_z="0.2" on="bench_mat"/>
  <object id="water_bottle" name="water bottle" color="white" shape="cylinder" category="bottle" x="0.46" y="0.0" z="0.99" size_x="0.07" size_y="0.07" size_z="0.18" on="bench_mat"/>
  <object id="pipette" name="pipette" color="white" shape="cylinder" category="tool" x="0.33" y="0.08" z="0.91" size_x="0.15" size_y="0.02" size_z="0.02" on="bench_mat"/>

  <!-- in the fume cupboard -->
  <object id="petri_dish" name="petri dish" color="clear" shape="cylinder" category="glassware" x="0.5" y="-1.1" z="0.91" size_x="0.09" size_y="0.09" size_z="0.02" on="fume_position_1"/>
  <object id="bunsen_burner" name="bunsen burner" color="blue" shape="cylinder" category="tool" x="0.5" y="-0.95" z="0.975" size_x="0.08" size_y="0.08" size_z="0.15" on="fume_position_2"/>

  <!-- in the drawers -->
  <object id="brush" name="brush" color="black" shape="cylinder" category="tool" x="0.22" y="-0.4" z="0.735" size_x="0.2" size_y="0.03" size_z="0.03" on="drawer_top"/>
  <object id="spatula" name="spatula" color="grey" shape="cuboid" category="tool" x="0.3" y="-0.28" z="0.725" size_x="0.15" size_y="0.03" size_z="0.01" on="drawer_top"/>
  <object id="stopper" name="rubber stopper" color="black" shape="cylinder" category="tool" x="0.38" y="-0.18" z="0.735" size_x="0.03" size_y="0.03" size_z="0.03" on="drawer_top"/>
  <object id="clamp" name="clamp" color="grey" shape="cuboid" category="tool" x="0.24" y="-0.36" z="0.52" size_x="0.12" size_y="0.05" size_z="0.04" on="drawer_bottom"/>
  <object id="tape" name="tape" color="white" shape="cylinder" category="tool" x="0.36" y="-0.22" z="0.515" size_x="0.06" size_y="0.06" size_z="0.03" on="drawer_bottom"/>

  <!-- in the water bath -->
  <object id="thermometer" name="thermometer" color="red" shape="cylinder" category="tool" x="0.6" y="0.4" z="1.0" size_x="0.02" size_y="0.02" size_z="0.2" on="water_bath"/>

  <!-- on the reagent shelf -->
  <object id="ethanol" name="bottle of ethanol" color="brown" shape="cylinder" category="reagent" x="0.95" y="-0.3" z="1.175" size_x="0.06" size_y="0.06" size_z="0.15" on="position_11"/>
  <object id="scoop" name="scoop" color="grey" shape="cuboid" category="tool" x="0.95" y="-0.1" z="1.115" size_x="0.1" size_y="0.04" size_z="0.03" on="position_12"/>
  <object id="iodine" name="bottle of iodine" color="brown" shape="cylinder" category="reagent" x="0.95" y="0.1" z="1.16" size_x="0.06" size_y="0.06" size_z="0.12" on="position_13"/>
  <object id="goggles" name="safety goggles" color="black" shape="cuboid" category="safety" x="0.95" y="-0.3" z="1.425" size_x="0.14" size_y="0.06" size_z="0.05" on="position_21"/>
  <object id="funnel" name="funnel" color="white" shape="cone" category="glassware" x="0.95" y="-0.1" z="1.445" size_x="0.08" size_y="0.08" size_z="0.09" on="position_22"/>
</semantic_map>
