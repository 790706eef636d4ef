<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="repair_bench" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="bench" name="bench" kind="furniture" x="0.4" y="0" z="-0.75" size_x="0.8" size_y="1.6" size_z="0.75"/>
  <location id="mat" name="mat" kind="surface" parent="bench" x="0.35" y="0" z="0.005" size_x="0.25" size_y="0.5" size_z="0.3"/>
  <location id="mat_position_1" name="position 1 of the mat" kind="slot" parent="mat" x="0.3" y="-0.15" z="0.005" size_x="0.1" size_y="0.12" size_z="0.2"/>
  <location id="mat_position_2" name="position 2 of the mat" kind="slot" parent="mat" x="0.3" y="0" z="0.005" size_x="0.1" size_y="0.12" size_z="0.2"/>
  <location id="mat_position_3" name="position 3 of the mat" kind="slot" parent="mat" x="0.3" y="0.15" z="0.005" size_x="0.1" size_y="0.12" size_z="0.2"/>
  <location id="mat_position_4" name="position 4 of the mat" kind="slot" parent="mat" x="0.4" y="-0.15" z="0.005" size_x="0.1" size_y="0.12" size_z="0.2"/>
  <location id="mat_position_5" name="position 5 of the mat" kind="slot" parent="mat" x="0.4" y="0" z="0.005" size_x="0.1" size_y="0.12" size_z="0.2"/>
  <location id="mat_position_6" name="position 6 of the mat" kind="slot" parent="mat" x="0.4" y="0.15" z="0.005" size_x="0.1" size_y="0.12" size_z="0.2"/>
  <location id="parts_tray" name="parts tray" kind="surface" parent="bench" x="0.35" y="0.505" z="0.02" size_x="0.2" size_y="0.3" size_z="0.1"/>
  <location id="tray_slot_1" name="slot 1 of the parts tray" kind="slot" parent="parts_tray" x="0.3" y="0.4" z="0.02" size_x="0.08" size_y="0.065" size_z="0.08"/>
  <location id="tray_slot_2" name="slot 2 of the parts tray" kind="slot" parent="parts_tray" x="0.3" y="0.47" z="0.02" size_x="0.08" size_y="0.065" size_z="0.08"/>
  <location id="tray_slot_3" name="slot 3 of the parts tray" kind="slot" parent="parts_tray" x="0.3" y="0.54" z="0.02" size_x="0.08" size_y="0.065" size_z="0.08"/>
  <location id="tray_slot_4" name="slot 4 of the parts tray" kind="slot" parent="parts_tray" x="0.3" y="0.61" z="0.02" size_x="0.08" size_y="0.065" size_z="0.08"/>
  <location id="tray_slot_5" name="slot 5 of the parts tray" kind="slot" parent="parts_tray" x="0.4" y="0.4" z="0.02" size_x="0.08" size_y="0.065" size_z="0.08"/>
  <location id="tray_slot_6" name="slot 6 of the parts tray" kind="slot" parent="parts_tray" x="0.4" y="0.47" z="0.02" size_x="0.08" size_y="0.065" size_z="0.08"/>
  <location id="tray_slot_7" name="slot 7 of the parts tray" kind="slot" parent="parts_tray" x="0.4" y="0.54" z="0.02" size_x="0.08" size_y="0.065" size_z="0.08"/>
  <location id="tray_slot_8" name="slot 8 of the parts tray" kind="slot" parent="parts_tray" x="0.4" y="0.61" z="0.02" size_x="0.08" size_y="0.065" size_z="0.08"/>
  <location id="soldering_station" name="soldering station" kind="surface" parent="bench" x="0.35" y="-0.5" z="0.04" size_x="0.2" size_y="0.25" size_z="0.3"/>
  <location id="iron_stand" name="iron stand" kind="slot" parent="soldering_station" x="0.35" y="-0.56" z="0.04" size_x="0.2" size_y="0.1" size_z="0.25"/>
  <location id="sponge_holder" name="sponge holder" kind="slot" parent="soldering_station" x="0.35" y="-0.44" z="0.04" size_x="0.1" size_y="0.1" size_z="0.1"/>
  <location id="drawer_cabinet" name="drawer cabinet" kind="furniture" parent="bench" x="0.675" y="-0.35" z="0" size_x="0.15" size_y="0.3" size_z="0.3"/>
  <location id="top_drawer" name="top drawer" kind="container" parent="drawer_cabinet" x="0.675" y="-0.35" z="0.16" size_x="0.14" size_y="0.28" size_z="0.1" open="false"/>
  <location id="drawer_compartment_1" name="compartment 1 of the top drawer" kind="slot" parent="top_drawer" x="0.675" y="-0.44" z="0.16" size_x="0.12" size_y="0.08" size_z="0.1"/>
  <location id="drawer_compartment_2" name="compartment 2 of the top drawer" kind="slot" parent="top_drawer" x="0.675" y="-0.35" z="0.16" size_x="0.12" size_y="0.08" size_z="0.1"/>
  <location id="drawer_compartment_3" name="compartment 3 of the top drawer" kind="slot" parent="top_drawer" x="0.675" y="-0.26" z="0.16" size_x="0.12" size_y="0.08" size_z="0.1"/>
  <location id="bottom_drawer" name="bottom drawer" kind="container" parent="drawer_cabinet" x="0.675" y="-0.35" z="0.02" size_x="0.14" size_y="0.28" size_z="0.1" open="false"/>
  <location id="parts_bin" name="parts bin" kind="container" parent="bench" x="0.675" y="-0.08" z="0.005" size_x="0.14" size_y="0.2" size_z="0.12" open="false"/>
  <location id="scrap_bin" name="scrap bin" kind="container" parent="bench" x="0.675" y="0.12" z="0.005" size_x="0.12" size_y="0.15" size_z="0.15" open="true"/>
  <location id="component_rack" name="component rack" kind="furniture" parent="bench" x="0.675" y="0.45" z="0" size_x="0.15" size_y="0.35" size_z="0.45"/>
  <location id="lower_rack" name="lower rack" kind="layer" parent="component_rack" x="0.675" y="0.45" z="0.02" size_x="0.15" size_y="0.35" size_z="0.2"/>
  <location id="rack_slot_1" name="slot 1 of the lower rack" kind="slot" parent="lower_rack" x="0.675" y="0.315" z="0.02" size_x="0.12" size_y="0.08" size_z="0.2"/>
  <location id="rack_slot_2" name="slot 2 of the lower rack" kind="slot" parent="lower_rack" x="0.675" y="0.405" z="0.02" size_x="0.12" size_y="0.08" size_z="0.2"/>
  <location id="rack_slot_3" name="slot 3 of the lower rack" kind="slot" parent="lower_rack" x="0.675" y="0.495" z="0.02" size_x="0.12" size_y="0.08" size_z="0.2"/>
  <location id="rack_slot_4" name="slot 4 of the lower rack" kind="slot" parent="lower_rack" x="0.675" y="0.585" z="0.02" size_x="0.12" size_y="0.08" size_z="0.2"/>
  <location id="upper_rack" name="upper rack" kind="layer" parent="component_rack" x="0.675" y="0.45" z="0.25" size_x="0.15" size_y="0.35" size_z="0.18"/>
  <object id="circuit_board" name="circuit board" color="green" shape="cuboid" category="part" x="0.3" y="-0.15" z="0.01" size_x="0.09" size_y="0.1" size_z="0.01" on="mat_position_1"/>
  <object id="red_screwdriver" name="screwdriver" color="red" shape="cylinder" category="tool" x="0.3" y="0" z="0.015" size_x="0.09" size_y="0.02" size_z="0.02" on="mat_position_2"/>
  <object id="pick" name="pick" color="orange" shape="cuboid" category="tool" x="0.4" y="-0.15" z="0.007" size_x="0.03" size_y="0.03" size_z="0.004" on="mat_position_4"/>
  <object id="magnifier" name="magnifying glass" color="black" shape="cylinder" category="tool" x="0.4" y="0" z="0.02" size_x="0.08" size_y="0.08" size_z="0.03" on="mat_position_5"/>
  <object id="switch" name="switch" color="black" shape="cuboid" category="part" x="0.3" y="0.4" z="0.03" size_x="0.03" size_y="0.02" size_z="0.02" on="tray_slot_1"/>
  <object id="fuse" name="fuse" color="white" shape="cylinder" category="part" x="0.3" y="0.47" z="0.025" size_x="0.03" size_y="0.01" size_z="0.01" on="tray_slot_2"/>
  <object id="capacitor" name="capacitor" color="blue" shape="cylinder" category="part" x="0.3" y="0.54" z="0.0325" size_x="0.015" size_y="0.015" size_z="0.025" on="tray_slot_3"/>
  <object id="resistor" name="resistor" color="brown" shape="cylinder" category="part" x="0.4" y="0.4" z="0.023" size_x="0.03" size_y="0.006" size_z="0.006" on="tray_slot_5"/>
  <object id="plug" name="plug" color="white" shape="cuboid" category="part" x="0.4" y="0.47" z="0.035" size_x="0.04" size_y="0.03" size_z="0.03" on="tray_slot_6"/>
  <object id="soldering_iron" name="soldering iron" color="black" shape="cylinder" category="tool" x="0.35" y="-0.56" z="0.055" size_x="0.17" size_y="0.03" size_z="0.03" on="iron_stand"/>
  <object id="sponge" name="sponge" color="yellow" shape="cuboid" category="supply" x="0.35" y="-0.44" z="0.05" size_x="0.06" size_y="0.06" size_z="0.02" on="sponge_holder"/>
  <object id="red_probe" name="test probe" color="red" shape="cylinder" category="tool" x="0.675" y="-0.44" z="0.166" size_x="0.11" size_y="0.012" size_z="0.012" on="drawer_compartment_1"/>
  <object id="black_probe" name="test probe" color="black" shape="cylinder" category="tool" x="0.675" y="-0.35" z="0.166" size_x="0.11" size_y="0.012" size_z="0.012" on="drawer_compartment_2"/>
  <object id="battery" name="battery" color="white" shape="cuboid" category="part" x="0.675" y="-0.3" z="0.0285" size_x="0.026" size_y="0.048" size_z="0.017" on="bottom_drawer"/>
  <object id="flux_pen" name="flux pen" color="orange" shape="cylinder" category="supply" x="0.675" y="-0.41" z="0.026" size_x="0.012" size_y="0.12" size_z="0.012" on="bottom_drawer"/>
  <object id="screw_box" name="box of screws" color="silver" shape="cuboid" category="part" x="0.675" y="-0.08" z="0.02" size_x="0.06" size_y="0.04" size_z="0.03" on="parts_bin"/>
  <object id="yellow_screwdriver" name="screwdriver" color="yellow" shape="cylinder" category="tool" x="0.675" y="0.315" z="0.03" size_x="0.1" size_y="0.02" size_z="0.02" on="rack_slot_1"/>
  <object id="file" name="file" color="grey" shape="cuboid" category="tool" x="0.675" y="0.405" z="0.0225" size_x="0.1" size_y="0.02" size_z="0.005" on="rack_slot_2"/>
  <object id="desoldering_pump" name="desoldering pump" color="blue" shape="cylinder" category="tool" x="0.675" y="0.495" z="0.035" size_x="0.1" size_y="0.03" size_z="0.03" on="rack_slot_3"/>
  <object id="red_wire_spool" name="wire spool" color="red" shape="cylinder" category="supply" x="0.675" y="0.31" z="0.275" size_x="0.06" size_y="0.06" size_z="0.05" on="upper_rack"/>
  <object id="black_wire_spool" name="wire spool" color="black" shape="cylinder" category="supply" x="0.675" y="0.385" z="0.275" size_x="0.06" size_y="0.06" size_z="0.05" on="upper_rack"/>
  <object id="tape" name="tape" color="yellow" shape="cylinder" category="supply" x="0.675" y="0.455" z="0.2625" size_x="0.05" size_y="0.05" size_z="0.025" on="upper_rack"/>
  <object id="solder_roll" name="roll of solder" color="grey" shape="cylinder" category="supply" x="0.675" y="0.525" z="0.27" size_x="0.05" size_y="0.05" size_z="0.04" on="upper_rack"/>
  <object id="brush" name="brush" color="blue" shape="cuboid" category="tool" x="0.675" y="0.595" z="0.26" size_x="0.1" size_y="0.02" size_z="0.02" on="upper_rack"/>
</semantic_map>
