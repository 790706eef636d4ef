<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="lab_bench" frame="world" unit="m">
  <robot id="arm" kind="fixed_manipulator" x="0" y="0" z="0.75"/>

  <!-- the bench in front of the arm, with its work areas -->
  <location id="bench" name="lab bench" kind="furniture" x="0.5" y="0" z="0" size_x="0.6" size_y="1.4" size_z="0.75"/>
  <location id="work_mat" name="work mat" kind="surface" parent="bench" x="0.45" y="0" z="0.75" size_x="0.3" size_y="0.4" size_z="0.4"/>
  <location id="sample_tray" name="sample tray" kind="surface" parent="bench" x="0.45" y="0.45" z="0.76" size_x="0.3" size_y="0.36" size_z="0.3"/>
  <location id="scale" name="scale" kind="surface" parent="bench" x="0.45" y="-0.45" z="0.8" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="tube_rack" name="tube rack" kind="surface" parent="bench" x="0.7" y="0.25" z="0.8" size_x="0.08" size_y="0.34" size_z="0.15"/>
  <location id="rack_slot_1" name="slot 1 of the tube rack" kind="slot" parent="tube_rack" x="0.7" y="0.13" z="0.8" size_x="0.06" size_y="0.06" size_z="0.15"/>
  <location id="rack_slot_2" name="slot 2 of the tube rack" kind="slot" parent="tube_rack" x="0.7" y="0.21" z="0.8" size_x="0.06" size_y="0.06" size_z="0.15"/>
  <location id="rack_slot_3" name="slot 3 of the tube rack" kind="slot" parent="tube_rack" x="0.7" y="0.29" z="0.8" size_x="0.06" size_y="0.06" size_z="0.15"/>
  <location id="rack_slot_4" name="slot 4 of the tube rack" kind="slot" parent="tube_rack" x="0.7" y="0.37" z="0.8" size_x="0.06" size_y="0.06" size_z="0.15"/>
  <location id="drawer" name="drawer" kind="container" parent="bench" x="0.4" y="-0.15" z="0.55" size_x="0.4" size_y="0.4" size_z="0.15" open="false"/>

  <!-- the reagent shelf behind the bench -->
  <location id="reagent_shelf" name="reagent shelf" kind="furniture" x="0.95" y="0" z="0" size_x="0.25" size_y="1.0" size_z="1.6"/>
  <location id="lower_shelf" name="lower shelf" kind="layer" parent="reagent_shelf" x="0.95" y="0" z="0.95" size_x="0.25" size_y="1.0" size_z="0.25"/>
  <location id="lower_slot_1" name="slot 1 of the lower shelf" kind="slot" parent="lower_shelf" x="0.95" y="-0.3" z="0.95" size_x="0.12" size_y="0.12" size_z="0.25"/>
  <location id="lower_slot_2" name="slot 2 of the lower shelf" kind="slot" parent="lower_shelf" x="0.95" y="-0.1" z="0.95" size_x="0.12" size_y="0.12" size_z="0.25"/>
  <location id="lower_slot_3" name="slot 3 of the lower shelf" kind="slot" parent="lower_shelf" x="0.95" y="0.1" z="0.95" size_x="0.12" size_y="0.12" size_z="0.25"/>
  <location id="lower_slot_4" name="slot 4 of the lower shelf" kind="slot" parent="lower_shelf" x="0.95" y="0.3" z="0.95" size_x="0.12" size_y="0.12" size_z="0.25"/>
  <location id="upper_shelf" name="upper shelf" kind="layer" parent="reagent_shelf" x="0.95" y="0" z="1.25" size_x="0.25" size_y="1.0" size_z="0.3"/>

  <!-- the incubator beside the bench (closed) and the waste bin (open) -->
  <location id="incubator" name="incubator" kind="container" x="0.4" y="-1.0" z="0.75" size_x="0.4" size_y="0.4" size_z="0.45" open="false"/>
  <location id="incubator_slot_1" name="position 1 of the incubator" kind="slot" parent="incubator" x="0.4" y="-1.0" z="0.8" size_x="0.3" size_y="0.3" size_z="0.15"/>
  <location id="incubator_slot_2" name="position 2 of the incubator" kind="slot" parent="incubator" x="0.4" y="-1.0" z="1.0" size_x="0.3" size_y="0.3" size_z="0.15"/>
  <location id="waste_bin" name="waste bin" kind="container" x="0.3" y="0.9" z="0" size_x="0.3" size_y="0.3" size_z="0.6"/>

  <!-- on the work mat -->
  <object id="dish_red" name="petri dish" color="red" shape="cylinder" category="labware" x="0.4" y="-0.1" z="0.7575" size_x="0.09" size_y="0.09" size_z="0.015" on="work_mat"/>
  <object id="marker_black" name="marker" color="black" shape="cylinder" category="tool" x="0.52" y="0.12" z="0.7575" size_x="0.13" size_y="0.015" size_z="0.015" on="work_mat"/>
  <object id="tape" name="roll of tape" color="yellow" shape="cylinder" category="tool" x="0.38" y="0.1" z="0.7625" size_x="0.05" size_y="0.05" size_z="0.025" on="work_mat"/>
  <object id="flask" name="flask" color="clear" shape="cone" category="labware" x="0.52" y="-0.1" z="0.825" size_x="0.1" size_y="0.1" size_z="0.15" on="work_mat"/>
  <!-- on the sample tray -->
  <object id="glass" name="glass" color="clear" shape="cylinder" category="labware" x="0.4" y="0.38" z="0.81" size_x="0.07" size_y="0.07" size_z="0.1" on="sample_tray"/>
  <object id="pipette" name="pipette" color="white" shape="cylinder" category="tool" x="0.52" y="0.45" z="0.77" size_x="0.02" size_y="0.15" size_z="0.02" on="sample_tray"/>
  <object id="slide" name="microscope slide" color="clear" shape="cuboid" category="labware" x="0.4" y="0.53" z="0.761" size_x="0.025" size_y="0.075" size_z="0.002" on="sample_tray"/>
  <!-- on the scale -->
  <object id="box" name="box" color="brown" shape="cuboid" category="obstacle" x="0.45" y="-0.45" z="0.85" size_x="0.15" size_y="0.12" size_z="0.1" on="scale"/>
  <!-- in the tube rack -->
  <object id="tube_green" name="test tube" color="green" shape="cylinder" category="sample" x="0.7" y="0.13" z="0.86" size_x="0.016" size_y="0.016" size_z="0.12" on="rack_slot_1"/>
  <object id="tube_orange" name="test tube" color="orange" shape="cylinder" category="sample" x="0.7" y="0.21" z="0.86" size_x="0.016" size_y="0.016" size_z="0.12" on="rack_slot_2"/>
  <!-- in the closed drawer -->
  <object id="marker_red" name="marker" color="red" shape="cylinder" category="tool" x="0.35" y="-0.22" z="0.5575" size_x="0.13" size_y="0.015" size_z="0.015" on="drawer"/>
  <object id="clip" name="clip" color="black" shape="cuboid" category="tool" x="0.47" y="-0.08" z="0.555" size_x="0.03" size_y="0.02" size_z="0.01" on="drawer"/>
  <!-- on the reagent shelf -->
  <object id="bottle_brown" name="reagent bottle" color="brown" shape="cylinder" category="reagent" x="0.95" y="-0.3" z="1.025" size_x="0.06" size_y="0.06" size_z="0.15" on="lower_slot_1"/>
  <object id="bottle_white" name="reagent bottle" color="white" shape="cylinder" category="reagent" x="0.95" y="0.1" z="1.025" size_x="0.06" size_y="0.06" size_z="0.15" on="lower_slot_3"/>
  <object id="can" name="can" color="silver" shape="cylinder" category="reagent" x="0.95" y="-0.2" z="1.31" size_x="0.07" size_y="0.07" size_z="0.12" on="upper_shelf"/>
  <object id="gloves" name="box of gloves" color="blue" shape="cuboid" category="supply" x="0.95" y="0.2" z="1.29" size_x="0.12" size_y="0.14" size_z="0.08" on="upper_shelf"/>
  <!-- in the closed incubator -->
  <object id="dish_blue" name="petri dish" color="blue" shape="cylinder" category="labware" x="0.4" y="-1.0" z="0.8075" size_x="0.09" size_y="0.09" size_z="0.015" on="incubator_slot_1"/>
</semantic_map>
