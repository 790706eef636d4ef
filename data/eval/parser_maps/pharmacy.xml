<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="pharmacy_dispensing" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>

  <!-- dispensing counter in front of the arm; its top is at the arm's base height -->
  <location id="counter" name="dispensing counter" kind="furniture" x="0.45" y="0" z="-0.8" size_x="0.4" size_y="1.2" size_z="0.8"/>
  <location id="counter_position_1" name="position 1 of the counter" kind="slot" parent="counter" x="0.4" y="-0.5" z="0" size_x="0.12" size_y="0.12" size_z="0.25"/>
  <location id="counter_position_2" name="position 2 of the counter" kind="slot" parent="counter" x="0.4" y="-0.35" z="0" size_x="0.12" size_y="0.12" size_z="0.25"/>
  <location id="counter_position_3" name="position 3 of the counter" kind="slot" parent="counter" x="0.4" y="-0.2" z="0" size_x="0.12" size_y="0.12" size_z="0.25"/>
  <location id="counter_position_4" name="position 4 of the counter" kind="slot" parent="counter" x="0.4" y="-0.05" z="0" size_x="0.12" size_y="0.12" size_z="0.25"/>
  <location id="pickup_tray" name="pickup tray" kind="surface" parent="counter" x="0.45" y="0.35" z="0.02" size_x="0.3" size_y="0.45" size_z="0.3"/>
  <location id="tray_slot_1" name="slot 1 of the pickup tray" kind="slot" parent="pickup_tray" x="0.45" y="0.2" z="0.02" size_x="0.12" size_y="0.12" size_z="0.3"/>
  <location id="tray_slot_2" name="slot 2 of the pickup tray" kind="slot" parent="pickup_tray" x="0.45" y="0.35" z="0.02" size_x="0.12" size_y="0.12" size_z="0.3"/>
  <location id="tray_slot_3" name="slot 3 of the pickup tray" kind="slot" parent="pickup_tray" x="0.45" y="0.5" z="0.02" size_x="0.12" size_y="0.12" size_z="0.3"/>

  <!-- medicine shelf to the left of the arm: three boards with four positions each -->
  <location id="medicine_shelf" name="medicine shelf" kind="furniture" x="0" y="0.75" z="-0.8" size_x="0.8" size_y="0.25" size_z="1.6"/>
  <location id="bottom_shelf" name="bottom shelf" kind="layer" parent="medicine_shelf" x="0" y="0.75" z="-0.3" size_x="0.8" size_y="0.25" size_z="0.35"/>
  <location id="middle_shelf" name="middle shelf" kind="layer" parent="medicine_shelf" x="0" y="0.75" z="0.1" size_x="0.8" size_y="0.25" size_z="0.35"/>
  <location id="top_shelf" name="top shelf" kind="layer" parent="medicine_shelf" x="0" y="0.75" z="0.5" size_x="0.8" size_y="0.25" size_z="0.3"/>
  <location id="bottom_shelf_1" name="position 1 of the bottom shelf" kind="slot" parent="bottom_shelf" x="-0.3" y="0.75" z="-0.3" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="bottom_shelf_2" name="position 2 of the bottom shelf" kind="slot" parent="bottom_shelf" x="-0.1" y="0.75" z="-0.3" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="bottom_shelf_3" name="position 3 of the bottom shelf" kind="slot" parent="bottom_shelf" x="0.1" y="0.75" z="-0.3" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="bottom_shelf_4" name="position 4 of the bottom shelf" kind="slot" parent="bottom_shelf" x="0.3" y="0.75" z="-0.3" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="middle_shelf_1" name="position 1 of the middle shelf" kind="slot" parent="middle_shelf" x="-0.3" y="0.75" z="0.1" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="middle_shelf_2" name="position 2 of the middle shelf" kind="slot" parent="middle_shelf" x="-0.1" y="0.75" z="0.1" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="middle_shelf_3" name="position 3 of the middle shelf" kind="slot" parent="middle_shelf" x="0.1" y="0.75" z="0.1" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="middle_shelf_4" name="position 4 of the middle shelf" kind="slot" parent="middle_shelf" x="0.3" y="0.75" z="0.1" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="top_shelf_1" name="position 1 of the top shelf" kind="slot" parent="top_shelf" x="-0.3" y="0.75" z="0.5" size_x="0.15" size_y="0.15" size_z="0.25"/>
  <location id="top_shelf_2" name="position 2 of the top shelf" kind="slot" parent="top_shelf" x="-0.1" y="0.75" z="0.5" size_x="0.15" size_y="0.15" size_z="0.25"/>
  <location id="top_shelf_3" name="position 3 of the top shelf" kind="slot" parent="top_shelf" x="0.1" y="0.75" z="0.5" size_x="0.15" size_y="0.15" size_z="0.25"/>
  <location id="top_shelf_4" name="position 4 of the top shelf" kind="slot" parent="top_shelf" x="0.3" y="0.75" z="0.5" size_x="0.15" size_y="0.15" size_z="0.25"/>

  <!-- drawer cabinet to the right: two closed drawers -->
  <location id="drawer_cabinet" name="drawer cabinet" kind="furniture" x="-0.1" y="-0.8" z="-0.8" size_x="0.6" size_y="0.4" size_z="0.7"/>
  <location id="upper_drawer" name="upper drawer" kind="container" parent="drawer_cabinet" x="-0.1" y="-0.8" z="-0.4" size_x="0.5" size_y="0.35" size_z="0.2" open="false"/>
  <location id="lower_drawer" name="lower drawer" kind="container" parent="drawer_cabinet" x="-0.1" y="-0.8" z="-0.7" size_x="0.5" size_y="0.35" size_z="0.2" open="false"/>

  <!-- vaccine fridge behind the arm, closed, with four slots on two racks -->
  <location id="vaccine_fridge" name="vaccine fridge" kind="container" x="-0.6" y="0" z="-0.8" size_x="0.5" size_y="0.6" size_z="0.9" open="false"/>
  <location id="fridge_slot_1" name="slot 1 of the vaccine fridge" kind="slot" parent="vaccine_fridge" x="-0.6" y="-0.12" z="-0.5" size_x="0.15" size_y="0.15" size_z="0.2"/>
  <location id="fridge_slot_2" name="slot 2 of the vaccine fridge" kind="slot" parent="vaccine_fridge" x="-0.6" y="0.12" z="-0.5" size_x="0.15" size_y="0.15" size_z="0.2"/>
  <location id="fridge_slot_3" name="slot 3 of the vaccine fridge" kind="slot" parent="vaccine_fridge" x="-0.6" y="-0.12" z="-0.2" size_x="0.15" size_y="0.15" size_z="0.2"/>
  <location id="fridge_slot_4" name="slot 4 of the vaccine fridge" kind="slot" parent="vaccine_fridge" x="-0.6" y="0.12" z="-0.2" size_x="0.15" size_y="0.15" size_z="0.2"/>

  <!-- side table (free space) and an open returns box -->
  <location id="side_table" name="side table" kind="furniture" x="0.45" y="-0.95" z="-0.8" size_x="0.4" size_y="0.4" size_z="0.75"/>
  <location id="side_table_top" name="top of the side table" kind="surface" parent="side_table" x="0.45" y="-0.95" z="-0.05" size_x="0.4" size_y="0.4" size_z="0.4"/>
  <location id="returns_box" name="returns box" kind="container" x="-0.6" y="0.6" z="-0.8" size_x="0.3" size_y="0.3" size_z="0.4" open="true"/>

  <!-- top shelf -->
  <object id="pill_bottle_white" name="pill bottle" color="white" shape="cylinder" category="medicine" x="-0.3" y="0.75" z="0.55" size_x="0.05" size_y="0.05" size_z="0.1" on="top_shelf_1"/>
  <object id="pill_bottle_orange" name="pill bottle" color="orange" shape="cylinder" category="medicine" x="-0.1" y="0.75" z="0.55" size_x="0.05" size_y="0.05" size_z="0.1" on="top_shelf_2"/>
  <object id="cough_syrup" name="bottle of cough syrup" color="brown" shape="cylinder" category="medicine" x="0.3" y="0.75" z="0.58" size_x="0.07" size_y="0.07" size_z="0.16" on="top_shelf_4"/>
  <!-- middle shelf -->
  <object id="inhaler_blue" name="inhaler" color="blue" shape="cuboid" category="medicine" x="-0.3" y="0.75" z="0.15" size_x="0.04" size_y="0.06" size_z="0.1" on="middle_shelf_1"/>
  <object id="ointment" name="tube of ointment" color="white" shape="cuboid" category="medicine" x="-0.1" y="0.75" z="0.115" size_x="0.04" size_y="0.14" size_z="0.03" on="middle_shelf_2"/>
  <object id="inhaler_red" name="inhaler" color="red" shape="cuboid" category="medicine" x="0.1" y="0.75" z="0.15" size_x="0.04" size_y="0.06" size_z="0.1" on="middle_shelf_3"/>
  <!-- bottom shelf -->
  <object id="plasters" name="box of plasters" color="yellow" shape="cuboid" category="first_aid" x="-0.3" y="0.75" z="-0.275" size_x="0.1" size_y="0.06" size_z="0.05" on="bottom_shelf_1"/>
  <object id="spray" name="spray" color="green" shape="cylinder" category="medicine" x="-0.1" y="0.75" z="-0.23" size_x="0.04" size_y="0.04" size_z="0.14" on="bottom_shelf_2"/>
  <object id="rub" name="rub" color="red" shape="cylinder" category="medicine" x="0.1" y="0.75" z="-0.275" size_x="0.07" size_y="0.07" size_z="0.05" on="bottom_shelf_3"/>
  <!-- upper drawer (closed) -->
  <object id="drops" name="drops" color="white" shape="cylinder" category="medicine" x="-0.2" y="-0.8" z="-0.365" size_x="0.03" size_y="0.03" size_z="0.07" on="upper_drawer"/>
  <object id="patch" name="patch" color="beige" shape="cuboid" category="medicine" x="0.0" y="-0.8" z="-0.395" size_x="0.08" size_y="0.08" size_z="0.01" on="upper_drawer"/>
  <!-- lower drawer (closed) -->
  <object id="tape" name="tape" color="white" shape="cylinder" category="first_aid" x="-0.2" y="-0.8" z="-0.685" size_x="0.05" size_y="0.05" size_z="0.03" on="lower_drawer"/>
  <object id="gauze" name="gauze" color="white" shape="cuboid" category="first_aid" x="0.0" y="-0.8" z="-0.68" size_x="0.1" size_y="0.1" size_z="0.04" on="lower_drawer"/>
  <!-- vaccine fridge (closed) -->
  <object id="vaccine_vial_yellow" name="vaccine vial" color="yellow" shape="cylinder" category="vaccine" x="-0.6" y="-0.12" z="-0.47" size_x="0.03" size_y="0.03" size_z="0.06" on="fridge_slot_1"/>
  <object id="vaccine_vial_green" name="vaccine vial" color="green" shape="cylinder" category="vaccine" x="-0.6" y="0.12" z="-0.47" size_x="0.03" size_y="0.03" size_z="0.06" on="fridge_slot_2"/>
  <object id="insulin_pen" name="insulin pen" color="grey" shape="cylinder" category="medicine" x="-0.6" y="-0.12" z="-0.19" size_x="0.02" size_y="0.15" size_z="0.02" on="fridge_slot_3"/>
  <!-- counter and pickup tray -->
  <object id="counting_tray" name="counting tray" color="blue" shape="cuboid" category="tool" x="0.4" y="-0.5" z="0.015" size_x="0.1" size_y="0.1" size_z="0.03" on="counter_position_1"/>
  <object id="measuring_cup" name="measuring cup" color="transparent" shape="cylinder" category="tool" x="0.4" y="-0.35" z="0.04" size_x="0.06" size_y="0.06" size_z="0.08" on="counter_position_2"/>
  <object id="prescription_bag" name="prescription bag" color="white" shape="cuboid" category="order" x="0.45" y="0.2" z="0.095" size_x="0.1" size_y="0.08" size_z="0.15" on="tray_slot_1"/>
  <!-- side table -->
  <object id="thermometer" name="thermometer" color="white" shape="cuboid" category="device" x="0.35" y="-0.95" z="-0.04" size_x="0.02" size_y="0.12" size_z="0.02" on="side_table_top"/>
  <object id="bp_monitor" name="blood pressure monitor" color="grey" shape="cuboid" category="device" x="0.53" y="-0.95" z="-0.02" size_x="0.12" size_y="0.1" size_z="0.06" on="side_table_top"/>
  <object id="lozenges" name="tin of lozenges" color="silver" shape="cylinder" category="medicine" x="0.45" y="-1.07" z="-0.04" size_x="0.06" size_y="0.06" size_z="0.02" on="side_table_top"/>
</semantic_map>
