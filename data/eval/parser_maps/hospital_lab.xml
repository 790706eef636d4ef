<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="hospital_lab" frame="world" unit="m">
  <robot id="arm" kind="fixed_manipulator" x="0" y="0" z="0.75"/>
  <!-- the bench the arm is mounted at -->
  <location id="bench" name="lab bench" kind="furniture" x="0.55" y="0" z="0" size_x="0.7" size_y="1.6" size_z="0.75"/>
  <!-- sample racks with numbered slots -->
  <location id="rack_a" name="rack A" kind="surface" parent="bench" x="0.45" y="0.45" z="0.78" size_x="0.1" size_y="0.38" size_z="0.15"/>
  <location id="rack_a_slot_1" name="slot 1 of rack A" kind="slot" parent="rack_a" x="0.45" y="0.3" z="0.78" size_x="0.05" size_y="0.05" size_z="0.12"/>
  <location id="rack_a_slot_2" name="slot 2 of rack A" kind="slot" parent="rack_a" x="0.45" y="0.36" z="0.78" size_x="0.05" size_y="0.05" size_z="0.12"/>
  <location id="rack_a_slot_3" name="slot 3 of rack A" kind="slot" parent="rack_a" x="0.45" y="0.42" z="0.78" size_x="0.05" size_y="0.05" size_z="0.12"/>
  <location id="rack_a_slot_4" name="slot 4 of rack A" kind="slot" parent="rack_a" x="0.45" y="0.48" z="0.78" size_x="0.05" size_y="0.05" size_z="0.12"/>
  <location id="rack_a_slot_5" name="slot 5 of rack A" kind="slot" parent="rack_a" x="0.45" y="0.54" z="0.78" size_x="0.05" size_y="0.05" size_z="0.12"/>
  <location id="rack_a_slot_6" name="slot 6 of rack A" kind="slot" parent="rack_a" x="0.45" y="0.6" z="0.78" size_x="0.05" size_y="0.05" size_z="0.12"/>
  <location id="rack_b" name="rack B" kind="surface" parent="bench" x="0.45" y="-0.45" z="0.78" size_x="0.1" size_y="0.38" size_z="0.15"/>
  <location id="rack_b_slot_1" name="slot 1 of rack B" kind="slot" parent="rack_b" x="0.45" y="-0.3" z="0.78" size_x="0.05" size_y="0.05" size_z="0.12"/>
  <location id="rack_b_slot_2" name="slot 2 of rack B" kind="slot" parent="rack_b" x="0.45" y="-0.36" z="0.78" size_x="0.05" size_y="0.05" size_z="0.12"/>
  <location id="rack_b_slot_3" name="slot 3 of rack B" kind="slot" parent="rack_b" x="0.45" y="-0.42" z="0.78" size_x="0.05" size_y="0.05" size_z="0.12"/>
  <location id="rack_b_slot_4" name="slot 4 of rack B" kind="slot" parent="rack_b" x="0.45" y="-0.48" z="0.78" size_x="0.05" size_y="0.05" size_z="0.12"/>
  <location id="rack_b_slot_5" name="slot 5 of rack B" kind="slot" parent="rack_b" x="0.45" y="-0.54" z="0.78" size_x="0.05" size_y="0.05" size_z="0.12"/>
  <location id="rack_b_slot_6" name="slot 6 of rack B" kind="slot" parent="rack_b" x="0.45" y="-0.6" z="0.78" size_x="0.05" size_y="0.05" size_z="0.12"/>
  <!-- closed containers -->
  <location id="centrifuge" name="centrifuge" kind="container" parent="bench" x="0.7" y="0.35" z="0.75" size_x="0.3" size_y="0.3" size_z="0.3" open="false"/>
  <location id="centrifuge_position_1" name="position 1 of the centrifuge" kind="slot" parent="centrifuge" x="0.63" y="0.35" z="0.85" size_x="0.05" size_y="0.05" size_z="0.12"/>
  <location id="centrifuge_position_2" name="position 2 of the centrifuge" kind="slot" parent="centrifuge" x="0.7" y="0.42" z="0.85" size_x="0.05" size_y="0.05" size_z="0.12"/>
  <location id="centrifuge_position_3" name="position 3 of the centrifuge" kind="slot" parent="centrifuge" x="0.77" y="0.35" z="0.85" size_x="0.05" size_y="0.05" size_z="0.12"/>
  <location id="centrifuge_position_4" name="position 4 of the centrifuge" kind="slot" parent="centrifuge" x="0.7" y="0.28" z="0.85" size_x="0.05" size_y="0.05" size_z="0.12"/>
  <location id="fridge" name="sample fridge" kind="container" parent="bench" x="0.7" y="-0.35" z="0.75" size_x="0.3" size_y="0.3" size_z="0.45" open="false"/>
  <location id="fridge_position_1" name="position 1 of the fridge" kind="slot" parent="fridge" x="0.7" y="-0.42" z="0.8" size_x="0.1" size_y="0.1" size_z="0.15"/>
  <location id="fridge_position_2" name="position 2 of the fridge" kind="slot" parent="fridge" x="0.7" y="-0.28" z="0.8" size_x="0.1" size_y="0.1" size_z="0.15"/>
  <location id="fridge_position_3" name="position 3 of the fridge" kind="slot" parent="fridge" x="0.7" y="-0.35" z="1.0" size_x="0.1" size_y="0.1" size_z="0.15"/>
  <location id="cool_box" name="cool box" kind="container" parent="bench" x="0.7" y="0" z="0.75" size_x="0.25" size_y="0.2" size_z="0.2" open="false"/>
  <!-- an open container -->
  <location id="biohazard_bin" name="biohazard bin" kind="container" parent="bench" x="0.75" y="-0.67" z="0.75" size_x="0.15" size_y="0.15" size_z="0.2" open="true"/>
  <!-- trays and small surfaces -->
  <location id="left_tray" name="left tray" kind="surface" parent="bench" x="0.45" y="0.12" z="0.76" size_x="0.2" size_y="0.2" size_z="0.2"/>
  <location id="right_tray" name="right tray" kind="surface" parent="bench" x="0.45" y="-0.12" z="0.76" size_x="0.2" size_y="0.2" size_z="0.2"/>
  <location id="sorting_tray" name="sorting tray" kind="surface" parent="bench" x="0.28" y="0" z="0.76" size_x="0.08" size_y="0.2" size_z="0.2"/>
  <location id="sorting_tray_position_1" name="position 1 of the sorting tray" kind="slot" parent="sorting_tray" x="0.28" y="0.06" z="0.76" size_x="0.05" size_y="0.05" size_z="0.15"/>
  <location id="sorting_tray_position_2" name="position 2 of the sorting tray" kind="slot" parent="sorting_tray" x="0.28" y="0" z="0.76" size_x="0.05" size_y="0.05" size_z="0.15"/>
  <location id="sorting_tray_position_3" name="position 3 of the sorting tray" kind="slot" parent="sorting_tray" x="0.28" y="-0.06" z="0.76" size_x="0.05" size_y="0.05" size_z="0.15"/>
  <location id="pipette_stand" name="pipette stand" kind="surface" parent="bench" x="0.3" y="0.32" z="0.77" size_x="0.1" size_y="0.1" size_z="0.25"/>
  <location id="scale" name="scale" kind="surface" parent="bench" x="0.3" y="-0.32" z="0.8" size_x="0.12" size_y="0.12" size_z="0.2"/>
  <location id="microscope_stage" name="microscope stage" kind="surface" parent="bench" x="0.72" y="0.65" z="0.9" size_x="0.1" size_y="0.1" size_z="0.08"/>
  <!-- blood tubes: one name, several colors (two purple ones) -->
  <object id="tube_1" name="blood tube" color="purple" shape="cylinder" category="sample" x="0.45" y="0.3" z="0.83" size_x="0.016" size_y="0.016" size_z="0.1" on="rack_a_slot_1"/>
  <object id="tube_2" name="blood tube" color="purple" shape="cylinder" category="sample" x="0.45" y="0.36" z="0.83" size_x="0.016" size_y="0.016" size_z="0.1" on="rack_a_slot_2"/>
  <object id="tube_3" name="blood tube" color="red" shape="cylinder" category="sample" x="0.45" y="0.42" z="0.83" size_x="0.016" size_y="0.016" size_z="0.1" on="rack_a_slot_3"/>
  <object id="tube_4" name="blood tube" color="blue" shape="cylinder" category="sample" x="0.45" y="-0.3" z="0.83" size_x="0.016" size_y="0.016" size_z="0.1" on="rack_b_slot_1"/>
  <object id="tube_5" name="blood tube" color="green" shape="cylinder" category="sample" x="0.7" y="-0.42" z="0.85" size_x="0.016" size_y="0.016" size_z="0.1" on="fridge_position_1"/>
  <object id="centrifuge_tube" name="centrifuge tube" color="orange" shape="cylinder" category="sample" x="0.63" y="0.35" z="0.9" size_x="0.03" size_y="0.03" size_z="0.1" on="centrifuge_position_1"/>
  <object id="urine_cup" name="urine sample cup" color="yellow" shape="cylinder" category="sample" x="0.4" y="0.07" z="0.8" size_x="0.06" size_y="0.06" size_z="0.08" on="left_tray"/>
  <object id="tape" name="tape" color="white" shape="cylinder" category="supply" x="0.4" y="0.17" z="0.78" size_x="0.05" size_y="0.05" size_z="0.03" on="left_tray"/>
  <object id="label" name="label" color="white" shape="cuboid" category="supply" x="0.5" y="0.07" z="0.765" size_x="0.04" size_y="0.03" size_z="0.01" on="left_tray"/>
  <object id="timer" name="timer" color="black" shape="cuboid" category="tool" x="0.5" y="0.17" z="0.78" size_x="0.05" size_y="0.05" size_z="0.04" on="left_tray"/>
  <object id="marker_red" name="marker" color="red" shape="cylinder" category="tool" x="0.45" y="0.12" z="0.77" size_x="0.015" size_y="0.12" size_z="0.015" on="left_tray"/>
  <object id="marker_black" name="marker" color="black" shape="cylinder" category="tool" x="0.28" y="0.06" z="0.77" size_x="0.015" size_y="0.12" size_z="0.015" on="sorting_tray_position_1"/>
  <object id="glove_box" name="box of gloves" color="blue" shape="cuboid" category="supply" x="0.42" y="-0.07" z="0.79" size_x="0.12" size_y="0.07" size_z="0.06" on="right_tray"/>
  <object id="swab" name="swab" color="white" shape="cylinder" category="supply" x="0.52" y="-0.08" z="0.765" size_x="0.01" size_y="0.1" size_z="0.01" on="right_tray"/>
  <object id="spray" name="spray" color="green" shape="cylinder" category="supply" x="0.4" y="-0.17" z="0.84" size_x="0.05" size_y="0.05" size_z="0.16" on="right_tray"/>
  <object id="sample_bag" name="sample bag" color="transparent" shape="cuboid" category="supply" x="0.5" y="-0.17" z="0.765" size_x="0.08" size_y="0.06" size_z="0.01" on="right_tray"/>
  <object id="slide_box" name="box of slides" color="grey" shape="cuboid" category="supply" x="0.45" y="-0.12" z="0.78" size_x="0.05" size_y="0.04" size_z="0.04" on="right_tray"/>
  <object id="bottle_brown" name="reagent bottle" color="brown" shape="cylinder" category="reagent" x="0.3" y="-0.32" z="0.86" size_x="0.06" size_y="0.06" size_z="0.12" on="scale"/>
  <object id="bottle_white" name="reagent bottle" color="white" shape="cylinder" category="reagent" x="0.7" y="-0.28" z="0.86" size_x="0.06" size_y="0.06" size_z="0.12" on="fridge_position_2"/>
  <object id="culture_bottle" name="blood culture bottle" color="grey" shape="cylinder" category="sample" x="0.28" y="0" z="0.81" size_x="0.04" size_y="0.04" size_z="0.1" on="sorting_tray_position_2"/>
  <object id="pipette" name="pipette" color="white" shape="cylinder" category="tool" x="0.3" y="0.32" z="0.87" size_x="0.03" size_y="0.03" size_z="0.2" on="pipette_stand"/>
  <object id="slide" name="microscope slide" color="white" shape="cuboid" category="sample" x="0.72" y="0.65" z="0.901" size_x="0.075" size_y="0.025" size_z="0.002" on="microscope_stage"/>
  <object id="ice_pack" name="ice pack" color="blue" shape="cuboid" category="supply" x="0.7" y="0" z="0.775" size_x="0.12" size_y="0.08" size_z="0.05" on="cool_box"/>
</semantic_map>
