<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="recycling_station" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <!-- conveyor belt in front of the arm, six numbered positions -->
  <location id="conveyor" name="conveyor belt" kind="furniture" x="0.65" y="0" z="0" size_x="0.3" size_y="1.1" size_z="0.75"/>
  <location id="belt_position_1" name="position 1 of the conveyor belt" kind="slot" parent="conveyor" x="0.65" y="-0.45" z="0.75" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="belt_position_2" name="position 2 of the conveyor belt" kind="slot" parent="conveyor" x="0.65" y="-0.27" z="0.75" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="belt_position_3" name="position 3 of the conveyor belt" kind="slot" parent="conveyor" x="0.65" y="-0.09" z="0.75" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="belt_position_4" name="position 4 of the conveyor belt" kind="slot" parent="conveyor" x="0.65" y="0.09" z="0.75" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="belt_position_5" name="position 5 of the conveyor belt" kind="slot" parent="conveyor" x="0.65" y="0.27" z="0.75" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="belt_position_6" name="position 6 of the conveyor belt" kind="slot" parent="conveyor" x="0.65" y="0.45" z="0.75" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <!-- sorting table on the left, four numbered slots -->
  <location id="sorting_table" name="sorting table" kind="furniture" x="0" y="0.6" z="0" size_x="0.8" size_y="0.3" size_z="0.7"/>
  <location id="slot_1" name="slot 1 of the sorting table" kind="slot" parent="sorting_table" x="-0.3" y="0.6" z="0.7" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="slot_2" name="slot 2 of the sorting table" kind="slot" parent="sorting_table" x="-0.1" y="0.6" z="0.7" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="slot_3" name="slot 3 of the sorting table" kind="slot" parent="sorting_table" x="0.1" y="0.6" z="0.7" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="slot_4" name="slot 4 of the sorting table" kind="slot" parent="sorting_table" x="0.3" y="0.6" z="0.7" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <!-- open sorting bins on the right -->
  <location id="plastic_bin" name="plastic bin" kind="container" x="-0.3" y="-0.75" z="0" size_x="0.28" size_y="0.28" size_z="0.6" open="true"/>
  <location id="glass_bin" name="glass bin" kind="container" x="0" y="-0.75" z="0" size_x="0.28" size_y="0.28" size_z="0.6" open="true"/>
  <location id="paper_bin" name="paper bin" kind="container" x="0.3" y="-0.75" z="0" size_x="0.28" size_y="0.28" size_z="0.6" open="true"/>
  <location id="metal_bin" name="metal bin" kind="container" x="0.6" y="-0.75" z="0" size_x="0.28" size_y="0.28" size_z="0.6" open="true"/>
  <!-- closed containers -->
  <location id="crusher" name="crusher" kind="container" x="-0.75" y="-0.65" z="0" size_x="0.4" size_y="0.4" size_z="0.9" open="false"/>
  <location id="compost_bin" name="compost bin" kind="container" x="-0.7" y="0.65" z="0" size_x="0.3" size_y="0.3" size_z="0.6" open="false"/>
  <!-- rack behind the arm, two shelves with four positions each -->
  <location id="rack" name="rack" kind="furniture" x="-0.7" y="0" z="0" size_x="0.3" size_y="0.8" size_z="1.3"/>
  <location id="lower_shelf" name="lower shelf" kind="layer" parent="rack" x="-0.7" y="0" z="0.45" size_x="0.3" size_y="0.8" size_z="0.4"/>
  <location id="lower_position_1" name="position 1 of the lower shelf" kind="slot" parent="lower_shelf" x="-0.7" y="-0.3" z="0.45" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="lower_position_2" name="position 2 of the lower shelf" kind="slot" parent="lower_shelf" x="-0.7" y="-0.1" z="0.45" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="lower_position_3" name="position 3 of the lower shelf" kind="slot" parent="lower_shelf" x="-0.7" y="0.1" z="0.45" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="lower_position_4" name="position 4 of the lower shelf" kind="slot" parent="lower_shelf" x="-0.7" y="0.3" z="0.45" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="upper_shelf" name="upper shelf" kind="layer" parent="rack" x="-0.7" y="0" z="0.95" size_x="0.3" size_y="0.8" size_z="0.3"/>
  <location id="upper_position_1" name="position 1 of the upper shelf" kind="slot" parent="upper_shelf" x="-0.7" y="-0.3" z="0.95" size_x="0.15" size_y="0.15" size_z="0.25"/>
  <location id="upper_position_2" name="position 2 of the upper shelf" kind="slot" parent="upper_shelf" x="-0.7" y="-0.1" z="0.95" size_x="0.15" size_y="0.15" size_z="0.25"/>
  <location id="upper_position_3" name="position 3 of the upper shelf" kind="slot" parent="upper_shelf" x="-0.7" y="0.1" z="0.95" size_x="0.15" size_y="0.15" size_z="0.25"/>
  <location id="upper_position_4" name="position 4 of the upper shelf" kind="slot" parent="upper_shelf" x="-0.7" y="0.3" z="0.95" size_x="0.15" size_y="0.15" size_z="0.25"/>
  <!-- inspection bench on the front left: reject tray, scale, closed battery box -->
  <location id="bench" name="inspection bench" kind="furniture" x="0.65" y="0.95" z="0" size_x="0.3" size_y="0.6" size_z="0.7"/>
  <location id="reject_tray" name="reject tray" kind="surface" parent="bench" x="0.65" y="0.77" z="0.72" size_x="0.25" size_y="0.2" size_z="0.2"/>
  <location id="scale" name="scale" kind="surface" parent="bench" x="0.65" y="0.97" z="0.74" size_x="0.2" size_y="0.18" size_z="0.3"/>
  <location id="battery_box" name="battery box" kind="container" parent="bench" x="0.65" y="1.15" z="0.7" size_x="0.2" size_y="0.16" size_z="0.12" open="false"/>
  <location id="compartment_1" name="compartment 1 of the battery box" kind="slot" parent="battery_box" x="0.65" y="1.11" z="0.71" size_x="0.08" size_y="0.07" size_z="0.1"/>
  <location id="compartment_2" name="compartment 2 of the battery box" kind="slot" parent="battery_box" x="0.65" y="1.19" z="0.71" size_x="0.08" size_y="0.07" size_z="0.1"/>
  <!-- objects on the conveyor belt -->
  <object id="bottle_green" name="bottle" color="green" shape="cylinder" category="glass" x="0.65" y="-0.45" z="0.875" size_x="0.07" size_y="0.07" size_z="0.25" on="belt_position_1"/>
  <object id="bottle_clear" name="bottle" color="clear" shape="cylinder" category="plastic" x="0.65" y="-0.27" z="0.875" size_x="0.07" size_y="0.07" size_z="0.25" on="belt_position_2"/>
  <object id="can_red" name="can" color="red" shape="cylinder" category="metal" x="0.65" y="-0.09" z="0.81" size_x="0.066" size_y="0.066" size_z="0.12" on="belt_position_3"/>
  <object id="can_silver" name="can" color="silver" shape="cylinder" category="metal" x="0.65" y="0.09" z="0.81" size_x="0.066" size_y="0.066" size_z="0.12" on="belt_position_4"/>
  <object id="milk_carton" name="milk carton" color="white" shape="cuboid" category="paper" x="0.65" y="0.27" z="0.85" size_x="0.07" size_y="0.07" size_z="0.2" on="belt_position_5"/>
  <object id="wrap" name="wrap" color="clear" shape="irregular" category="plastic" x="0.65" y="0.45" z="0.775" size_x="0.1" size_y="0.1" size_z="0.05" on="belt_position_6"/>
  <!-- objects on the sorting table -->
  <object id="glass_jar" name="glass jar" color="brown" shape="cylinder" category="glass" x="-0.3" y="0.6" z="0.76" size_x="0.08" size_y="0.08" size_z="0.12" on="slot_1"/>
  <object id="jar_lid" name="jar lid" color="silver" shape="cylinder" category="metal" x="-0.1" y="0.6" z="0.71" size_x="0.08" size_y="0.08" size_z="0.02" on="slot_2"/>
  <object id="battery" name="battery" color="black" shape="cylinder" category="hazardous" x="0.1" y="0.6" z="0.725" size_x="0.02" size_y="0.02" size_z="0.05" on="slot_3"/>
  <object id="light_bulb" name="light bulb" color="white" shape="sphere" category="hazardous" x="0.3" y="0.6" z="0.75" size_x="0.06" size_y="0.06" size_z="0.1" on="slot_4"/>
  <!-- objects on the rack -->
  <object id="cardboard" name="cardboard" color="brown" shape="cuboid" category="paper" x="-0.7" y="-0.3" z="0.465" size_x="0.12" size_y="0.12" size_z="0.03" on="lower_position_1"/>
  <object id="egg_carton" name="egg carton" color="grey" shape="cuboid" category="paper" x="-0.7" y="-0.1" z="0.485" size_x="0.12" size_y="0.1" size_z="0.07" on="lower_position_2"/>
  <object id="spray_can" name="spray can" color="orange" shape="cylinder" category="hazardous" x="-0.7" y="0.1" z="0.54" size_x="0.06" size_y="0.06" size_z="0.18" on="lower_position_3"/>
  <object id="cup_white" name="cup" color="white" shape="cylinder" category="paper" x="-0.7" y="-0.3" z="1.0" size_x="0.08" size_y="0.08" size_z="0.1" on="upper_position_1"/>
  <object id="cup_blue" name="cup" color="blue" shape="cylinder" category="plastic" x="-0.7" y="-0.1" z="1.0" size_x="0.08" size_y="0.08" size_z="0.1" on="upper_position_2"/>
  <object id="newspaper" name="newspaper" color="grey" shape="cuboid" category="paper" x="-0.7" y="0.1" z="0.965" size_x="0.14" size_y="0.1" size_z="0.03" on="upper_position_3"/>
  <!-- objects on the bench -->
  <object id="foil_tray" name="foil tray" color="silver" shape="cuboid" category="metal" x="0.65" y="0.72" z="0.735" size_x="0.1" size_y="0.08" size_z="0.03" on="reject_tray"/>
  <object id="tape" name="tape" color="brown" shape="cylinder" category="plastic" x="0.65" y="0.82" z="0.74" size_x="0.08" size_y="0.08" size_z="0.04" on="reject_tray"/>
  <object id="banana_peel" name="banana peel" color="yellow" shape="irregular" category="organic" x="0.65" y="0.97" z="0.755" size_x="0.1" size_y="0.06" size_z="0.03" on="scale"/>
  <!-- objects inside containers -->
  <object id="scrap" name="scrap" color="grey" shape="irregular" category="metal" x="0.6" y="-0.75" z="0.05" size_x="0.1" size_y="0.1" size_z="0.1" on="metal_bin"/>
  <object id="pizza_box" name="pizza box" color="brown" shape="cuboid" category="paper" x="0.3" y="-0.75" z="0.02" size_x="0.25" size_y="0.25" size_z="0.04" on="paper_bin"/>
  <object id="apple_core" name="apple core" color="brown" shape="irregular" category="organic" x="-0.7" y="0.65" z="0.04" size_x="0.05" size_y="0.05" size_z="0.08" on="compost_bin"/>
</semantic_map>
