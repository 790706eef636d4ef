<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="hardware_workshop" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0" y="0" z="0" at="workshop"/>
  <location id="workshop" name="workshop" kind="room" x="0" y="0" z="0" size_x="6" size_y="5" size_z="2.8"/>
  <location id="storeroom" name="storeroom" kind="room" x="5.5" y="0" z="0" size_x="4" size_y="4" size_z="2.8"/>

  <location id="workbench" name="workbench" kind="furniture" parent="workshop" x="1.2" y="1.8" z="0" size_x="1.6" size_y="0.7" size_z="0.9"/>
  <location id="bin_1" name="bin 1" kind="slot" parent="workbench" x="0.6" y="1.8" z="0.9" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="bin_2" name="bin 2" kind="slot" parent="workbench" x="1.0" y="1.8" z="0.9" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="bin_3" name="bin 3" kind="slot" parent="workbench" x="1.4" y="1.8" z="0.9" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="bin_4" name="bin 4" kind="slot" parent="workbench" x="1.8" y="1.8" z="0.9" size_x="0.3" size_y="0.3" size_z="0.3"/>

  <location id="trolley" name="trolley" kind="furniture" parent="workshop" x="-1.0" y="-1.5" z="0" size_x="0.8" size_y="0.5" size_z="0.8"/>
  <location id="trolley_top" name="top of the trolley" kind="surface" parent="trolley" x="-1.0" y="-1.5" z="0.8" size_x="0.8" size_y="0.5" size_z="0.4"/>

  <location id="tool_cabinet" name="tool cabinet" kind="container" parent="workshop" x="-2.4" y="1.9" z="0" size_x="0.8" size_y="0.5" size_z="1.8" open="false"/>

  <location id="rack" name="rack" kind="furniture" parent="storeroom" x="5.5" y="1.8" z="0" size_x="1.0" size_y="0.4" size_z="1.6"/>
  <location id="rack_shelf_1" name="shelf 1 of the rack" kind="layer" parent="rack" x="5.5" y="1.8" z="0.4" size_x="1.0" size_y="0.4" size_z="0.35"/>
  <location id="shelf_1_slot_1" name="slot 1 of shelf 1" kind="slot" parent="rack_shelf_1" x="5.2" y="1.8" z="0.4" size_x="0.25" size_y="0.3" size_z="0.3"/>
  <location id="shelf_1_slot_2" name="slot 2 of shelf 1" kind="slot" parent="rack_shelf_1" x="5.5" y="1.8" z="0.4" size_x="0.25" size_y="0.3" size_z="0.3"/>
  <location id="shelf_1_slot_3" name="slot 3 of shelf 1" kind="slot" parent="rack_shelf_1" x="5.8" y="1.8" z="0.4" size_x="0.25" size_y="0.3" size_z="0.3"/>
  <location id="rack_shelf_2" name="shelf 2 of the rack" kind="layer" parent="rack" x="5.5" y="1.8" z="0.8" size_x="1.0" size_y="0.4" size_z="0.35"/>
  <location id="shelf_2_slot_1" name="slot 1 of shelf 2" kind="slot" parent="rack_shelf_2" x="5.2" y="1.8" z="0.8" size_x="0.25" size_y="0.3" size_z="0.3"/>
  <location id="shelf_2_slot_2" name="slot 2 of shelf 2" kind="slot" parent="rack_shelf_2" x="5.5" y="1.8" z="0.8" size_x="0.25" size_y="0.3" size_z="0.3"/>
  <location id="shelf_2_slot_3" name="slot 3 of shelf 2" kind="slot" parent="rack_shelf_2" x="5.8" y="1.8" z="0.8" size_x="0.25" size_y="0.3" size_z="0.3"/>
  <location id="rack_shelf_3" name="shelf 3 of the rack" kind="layer" parent="rack" x="5.5" y="1.8" z="1.2" size_x="1.0" size_y="0.4" size_z="0.35"/>
  <location id="shelf_3_slot_1" name="slot 1 of shelf 3" kind="slot" parent="rack_shelf_3" x="5.2" y="1.8" z="1.2" size_x="0.25" size_y="0.3" size_z="0.3"/>
  <location id="shelf_3_slot_2" name="slot 2 of shelf 3" kind="slot" parent="rack_shelf_3" x="5.5" y="1.8" z="1.2" size_x="0.25" size_y="0.3" size_z="0.3"/>
  <location id="shelf_3_slot_3" name="slot 3 of shelf 3" kind="slot" parent="rack_shelf_3" x="5.8" y="1.8" z="1.2" size_x="0.25" size_y="0.3" size_z="0.3"/>

  <location id="storage_chest" name="storage chest" kind="container" parent="storeroom" x="6.5" y="-1.5" z="0" size_x="0.9" size_y="0.5" size_z="0.6" open="false"/>

  <object id="nails_box" name="box of nails" color="red" shape="cuboid" category="part" x="0.6" y="1.8" z="0.93" size_x="0.12" size_y="0.08" size_z="0.06" on="bin_1"/>
  <object id="screws_box" name="box of screws" color="blue" shape="cuboid" category="part" x="1.0" y="1.8" z="0.93" size_x="0.12" size_y="0.08" size_z="0.06" on="bin_2"/>
  <object id="tape_measure" name="tape measure" color="yellow" shape="cuboid" category="tool" x="1.4" y="1.8" z="0.92" size_x="0.07" size_y="0.07" size_z="0.04" on="bin_3"/>

  <object id="glue_gun" name="glue gun" color="black" shape="cuboid" category="tool" x="-1.3" y="-1.5" z="0.875" size_x="0.18" size_y="0.04" size_z="0.15" on="trolley_top"/>
  <object id="screwdriver_red" name="screwdriver" color="red" shape="cylinder" category="tool" x="-1.05" y="-1.38" z="0.815" size_x="0.2" size_y="0.03" size_z="0.03" on="trolley_top"/>
  <object id="cup_white" name="cup" color="white" shape="cylinder" category="dish" x="-0.8" y="-1.6" z="0.85" size_x="0.08" size_y="0.08" size_z="0.1" on="trolley_top"/>
  <object id="pen" name="pen" color="black" shape="cylinder" category="stationery" x="-0.7" y="-1.35" z="0.805" size_x="0.14" size_y="0.01" size_z="0.01" on="trolley_top"/>
  <object id="nail" name="nail" color="silver" shape="cylinder" category="part" x="-1.1" y="-1.65" z="0.8025" size_x="0.06" size_y="0.005" size_z="0.005" on="trolley_top"/>

  <object id="cordless_drill" name="cordless drill" color="blue" shape="cuboid" category="tool" x="-2.6" y="1.9" z="0.11" size_x="0.25" size_y="0.08" size_z="0.22" on="tool_cabinet"/>
  <object id="screwdriver_yellow" name="screwdriver" color="yellow" shape="cylinder" category="tool" x="-2.2" y="1.9" z="0.015" size_x="0.2" size_y="0.03" size_z="0.03" on="tool_cabinet"/>

  <object id="bag_blue" name="bag" color="blue" shape="cuboid" category="bag" x="5.2" y="1.8" z="0.525" size_x="0.2" size_y="0.15" size_z="0.25" on="shelf_1_slot_1"/>
  <object id="bag_grey" name="bag" color="grey" shape="cuboid" category="bag" x="5.5" y="1.8" z="0.525" size_x="0.2" size_y="0.15" size_z="0.25" on="shelf_1_slot_2"/>
  <object id="wood_glue" name="wood glue" color="white" shape="cylinder" category="part" x="5.2" y="1.8" z="0.875" size_x="0.06" size_y="0.06" size_z="0.15" on="shelf_2_slot_1"/>
  <object id="spirit_level" name="spirit level" color="green" shape="cuboid" category="tool" x="5.8" y="1.8" z="0.825" size_x="0.24" size_y="0.03" size_z="0.05" on="shelf_2_slot_3"/>
  <object id="cup_green" name="cup" color="green" shape="cylinder" category="dish" x="5.5" y="1.8" z="1.25" size_x="0.08" size_y="0.08" size_z="0.1" on="shelf_3_slot_2"/>
  <object id="safety_goggles" name="safety goggles" color="orange" shape="cuboid" category="tool" x="5.8" y="1.8" z="1.23" size_x="0.16" size_y="0.07" size_z="0.06" on="shelf_3_slot_3"/>

  <object id="extension_cord" name="extension cord" color="orange" shape="cylinder" category="tool" x="6.3" y="-1.5" z="0.05" size_x="0.2" size_y="0.2" size_z="0.1" on="storage_chest"/>
  <object id="hammer" name="hammer" color="black" shape="cuboid" category="tool" x="6.7" y="-1.5" z="0.02" size_x="0.3" size_y="0.1" size_z="0.04" on="storage_chest"/>

  <object id="box" name="box" color="brown" shape="cuboid" category="container" x="4.5" y="-1.5" z="0.15" size_x="0.4" size_y="0.3" size_z="0.3" on="storeroom"/>
</semantic_map>
