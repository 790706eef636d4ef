<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="packing_station" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>

  <!-- packing table in front of the arm: six numbered positions, the scale, the tape dispenser,
       the label printer and a closed drawer under the top -->
  <location id="packing_table" name="packing table" kind="furniture" x="0.55" y="0" z="0" size_x="0.5" size_y="1.2" size_z="0.75"/>
  <location id="table_position_1" name="position 1 of the packing table" kind="slot" parent="packing_table" x="0.4" y="-0.5" z="0.75" size_x="0.18" size_y="0.18" size_z="0.3"/>
  <location id="table_position_2" name="position 2 of the packing table" kind="slot" parent="packing_table" x="0.4" y="-0.3" z="0.75" size_x="0.18" size_y="0.18" size_z="0.3"/>
  <location id="table_position_3" name="position 3 of the packing table" kind="slot" parent="packing_table" x="0.4" y="-0.1" z="0.75" size_x="0.18" size_y="0.18" size_z="0.3"/>
  <location id="table_position_4" name="position 4 of the packing table" kind="slot" parent="packing_table" x="0.4" y="0.1" z="0.75" size_x="0.18" size_y="0.18" size_z="0.3"/>
  <location id="table_position_5" name="position 5 of the packing table" kind="slot" parent="packing_table" x="0.4" y="0.3" z="0.75" size_x="0.18" size_y="0.18" size_z="0.3"/>
  <location id="table_position_6" name="position 6 of the packing table" kind="slot" parent="packing_table" x="0.4" y="0.5" z="0.75" size_x="0.18" size_y="0.18" size_z="0.3"/>
  <location id="scale" name="scale" kind="surface" parent="packing_table" x="0.68" y="-0.35" z="0.8" size_x="0.25" size_y="0.3" size_z="0.3"/>
  <location id="tape_dispenser" name="tape dispenser" kind="slot" parent="packing_table" x="0.68" y="0.05" z="0.8" size_x="0.14" size_y="0.14" size_z="0.15"/>
  <location id="label_printer" name="label printer" kind="surface" parent="packing_table" x="0.68" y="0.4" z="0.85" size_x="0.2" size_y="0.25" size_z="0.1"/>
  <location id="drawer" name="drawer" kind="container" parent="packing_table" x="0.55" y="0" z="0.55" size_x="0.4" size_y="0.5" size_z="0.15" open="false"/>

  <!-- bin shelf on the left: two shelves with four numbered bins each -->
  <location id="bin_shelf" name="bin shelf" kind="furniture" x="0.1" y="0.8" z="0" size_x="0.8" size_y="0.35" size_z="1.3"/>
  <location id="upper_shelf" name="upper shelf" kind="layer" parent="bin_shelf" x="0.1" y="0.8" z="1.0" size_x="0.8" size_y="0.35" size_z="0.25"/>
  <location id="bin_1" name="bin 1" kind="slot" parent="upper_shelf" x="-0.2" y="0.8" z="1.0" size_x="0.18" size_y="0.3" size_z="0.25"/>
  <location id="bin_2" name="bin 2" kind="slot" parent="upper_shelf" x="0.0" y="0.8" z="1.0" size_x="0.18" size_y="0.3" size_z="0.25"/>
  <location id="bin_3" name="bin 3" kind="slot" parent="upper_shelf" x="0.2" y="0.8" z="1.0" size_x="0.18" size_y="0.3" size_z="0.25"/>
  <location id="bin_4" name="bin 4" kind="slot" parent="upper_shelf" x="0.4" y="0.8" z="1.0" size_x="0.18" size_y="0.3" size_z="0.25"/>
  <location id="lower_shelf" name="lower shelf" kind="layer" parent="bin_shelf" x="0.1" y="0.8" z="0.55" size_x="0.8" size_y="0.35" size_z="0.4"/>
  <location id="bin_5" name="bin 5" kind="slot" parent="lower_shelf" x="-0.2" y="0.8" z="0.55" size_x="0.18" size_y="0.3" size_z="0.35"/>
  <location id="bin_6" name="bin 6" kind="slot" parent="lower_shelf" x="0.0" y="0.8" z="0.55" size_x="0.18" size_y="0.3" size_z="0.35"/>
  <location id="bin_7" name="bin 7" kind="slot" parent="lower_shelf" x="0.2" y="0.8" z="0.55" size_x="0.18" size_y="0.3" size_z="0.35"/>
  <location id="bin_8" name="bin 8" kind="slot" parent="lower_shelf" x="0.4" y="0.8" z="0.55" size_x="0.18" size_y="0.3" size_z="0.35"/>

  <!-- tote rack on the right: three totes, tote 3 has its lid closed -->
  <location id="tote_rack" name="tote rack" kind="furniture" x="0.25" y="-0.8" z="0" size_x="0.9" size_y="0.45" size_z="0.6"/>
  <location id="tote_1" name="tote 1" kind="container" parent="tote_rack" x="-0.05" y="-0.8" z="0.6" size_x="0.28" size_y="0.4" size_z="0.2" open="true"/>
  <location id="tote_2" name="tote 2" kind="container" parent="tote_rack" x="0.25" y="-0.8" z="0.6" size_x="0.28" size_y="0.4" size_z="0.2" open="true"/>
  <location id="tote_3" name="tote 3" kind="container" parent="tote_rack" x="0.55" y="-0.8" z="0.6" size_x="0.28" size_y="0.4" size_z="0.2" open="false"/>

  <!-- closed supply locker behind the arm, with two numbered positions inside -->
  <location id="supply_locker" name="supply locker" kind="container" x="-0.6" y="0.3" z="0" size_x="0.5" size_y="0.5" size_z="1.2" open="false"/>
  <location id="locker_position_1" name="position 1 of the supply locker" kind="slot" parent="supply_locker" x="-0.6" y="0.3" z="0.5" size_x="0.4" size_y="0.4" size_z="0.3"/>
  <location id="locker_position_2" name="position 2 of the supply locker" kind="slot" parent="supply_locker" x="-0.6" y="0.3" z="0.9" size_x="0.4" size_y="0.4" size_z="0.25"/>

  <!-- outbound conveyor with three numbered slots, and an open reject bin -->
  <location id="conveyor" name="outbound conveyor" kind="furniture" x="-0.55" y="-0.45" z="0" size_x="0.4" size_y="0.6" size_z="0.8"/>
  <location id="conveyor_slot_1" name="slot 1 of the conveyor" kind="slot" parent="conveyor" x="-0.55" y="-0.65" z="0.8" size_x="0.2" size_y="0.18" size_z="0.3"/>
  <location id="conveyor_slot_2" name="slot 2 of the conveyor" kind="slot" parent="conveyor" x="-0.55" y="-0.45" z="0.8" size_x="0.2" size_y="0.18" size_z="0.3"/>
  <location id="conveyor_slot_3" name="slot 3 of the conveyor" kind="slot" parent="conveyor" x="-0.55" y="-0.25" z="0.8" size_x="0.2" size_y="0.18" size_z="0.3"/>
  <location id="reject_bin" name="reject bin" kind="container" x="0.8" y="0.8" z="0" size_x="0.3" size_y="0.3" size_z="0.5"/>

  <!-- on the packing table -->
  <object id="box_1" name="box" color="brown" shape="cuboid" category="packaging" x="0.4" y="-0.5" z="0.81" size_x="0.16" size_y="0.16" size_z="0.12" on="table_position_1"/>
  <object id="box_2" name="box" color="white" shape="cuboid" category="packaging" x="0.4" y="-0.3" z="0.8" size_x="0.14" size_y="0.14" size_z="0.1" on="table_position_2"/>
  <object id="envelope" name="padded envelope" color="yellow" shape="flat" category="packaging" x="0.4" y="0.1" z="0.76" size_x="0.15" size_y="0.12" size_z="0.02" on="table_position_4"/>
  <object id="packing_slip" name="packing slip" color="white" shape="flat" category="paper" x="0.4" y="0.3" z="0.755" size_x="0.1" size_y="0.14" size_z="0.01" on="table_position_5"/>
  <object id="scanner" name="barcode scanner" color="black" shape="cuboid" category="tool" x="0.4" y="0.5" z="0.79" size_x="0.06" size_y="0.15" size_z="0.08" on="table_position_6"/>
  <object id="tape_1" name="tape" color="brown" shape="cylinder" category="supply" x="0.68" y="0.05" z="0.825" size_x="0.1" size_y="0.1" size_z="0.05" on="tape_dispenser"/>
  <object id="label" name="shipping label" color="white" shape="flat" category="paper" x="0.68" y="0.4" z="0.855" size_x="0.1" size_y="0.15" size_z="0.01" on="label_printer"/>
  <object id="weight" name="weight" color="grey" shape="cylinder" category="tool" x="0.68" y="-0.35" z="0.83" size_x="0.05" size_y="0.05" size_z="0.06" on="scale"/>

  <!-- in the closed drawer -->
  <object id="marker_1" name="marker" color="black" shape="cylinder" category="tool" x="0.5" y="-0.1" z="0.56" size_x="0.02" size_y="0.13" size_z="0.02" on="drawer"/>
  <object id="marker_2" name="marker" color="red" shape="cylinder" category="tool" x="0.5" y="0.0" z="0.56" size_x="0.02" size_y="0.13" size_z="0.02" on="drawer"/>
  <object id="cutter" name="box cutter" color="orange" shape="cuboid" category="tool" x="0.6" y="0.1" z="0.565" size_x="0.03" size_y="0.15" size_z="0.03" on="drawer"/>

  <!-- in the bins -->
  <object id="stamp" name="stamp" color="red" shape="cylinder" category="tool" x="-0.2" y="0.8" z="1.04" size_x="0.05" size_y="0.05" size_z="0.08" on="bin_1"/>
  <object id="seal" name="seal" color="yellow" shape="cuboid" category="supply" x="0.0" y="0.8" z="1.01" size_x="0.04" size_y="0.04" size_z="0.02" on="bin_2"/>
  <object id="ink_pad" name="ink pad" color="blue" shape="cuboid" category="supply" x="0.2" y="0.8" z="1.01" size_x="0.1" size_y="0.07" size_z="0.02" on="bin_3"/>
  <object id="bubble_wrap" name="bubble wrap" color="white" shape="cylinder" category="supply" x="-0.2" y="0.8" z="0.65" size_x="0.15" size_y="0.15" size_z="0.2" on="bin_5"/>
  <object id="kraft_paper" name="kraft paper" color="brown" shape="cylinder" category="supply" x="0.0" y="0.8" z="0.6" size_x="0.1" size_y="0.25" size_z="0.1" on="bin_6"/>
  <object id="level" name="level" color="yellow" shape="cuboid" category="product" x="0.2" y="0.8" z="0.57" size_x="0.05" size_y="0.25" size_z="0.04" on="bin_7"/>

  <!-- order items in the totes -->
  <object id="case_1" name="phone case" color="black" shape="flat" category="product" x="-0.1" y="-0.9" z="0.61" size_x="0.08" size_y="0.15" size_z="0.02" on="tote_1"/>
  <object id="socks" name="pair of socks" color="grey" shape="cuboid" category="product" x="0.0" y="-0.7" z="0.625" size_x="0.1" size_y="0.15" size_z="0.05" on="tote_1"/>
  <object id="case_2" name="phone case" color="blue" shape="flat" category="product" x="0.2" y="-0.9" z="0.61" size_x="0.08" size_y="0.15" size_z="0.02" on="tote_2"/>
  <object id="book" name="book" color="red" shape="cuboid" category="product" x="0.3" y="-0.7" z="0.615" size_x="0.15" size_y="0.2" size_z="0.03" on="tote_2"/>
  <object id="bottle" name="water bottle" color="green" shape="cylinder" category="product" x="0.5" y="-0.85" z="0.635" size_x="0.07" size_y="0.2" size_z="0.07" on="tote_3"/>
  <object id="charger" name="charger" color="white" shape="cuboid" category="product" x="0.6" y="-0.7" z="0.615" size_x="0.06" size_y="0.06" size_z="0.03" on="tote_3"/>

  <!-- in the closed supply locker -->
  <object id="tape_2" name="tape" color="white" shape="cylinder" category="supply" x="-0.6" y="0.3" z="0.525" size_x="0.1" size_y="0.1" size_z="0.05" on="locker_position_1"/>
  <object id="gloves" name="pair of gloves" color="green" shape="cuboid" category="supply" x="-0.6" y="0.3" z="0.92" size_x="0.12" size_y="0.2" size_z="0.04" on="locker_position_2"/>
</semantic_map>
