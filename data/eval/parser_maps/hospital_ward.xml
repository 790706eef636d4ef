<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="hospital_ward" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="-0.5" y="4.2" z="0" at="nurse_station"/>
  <location id="supply_room" name="supply room" kind="room" x="0" y="0" z="0" size_x="4" size_y="4" size_z="2.6"/>
  <location id="ward" name="ward" kind="room" x="5" y="0" z="0" size_x="5" size_y="4" size_z="2.6"/>
  <location id="nurse_station" name="nurse station" kind="room" x="0" y="4.5" z="0" size_x="4" size_y="3" size_z="2.6"/>
  <location id="supply_shelf" name="supply shelf" kind="furniture" parent="supply_room" x="-1.6" y="0" z="0" size_x="0.4" size_y="1.2" size_z="1.6"/>
  <location id="top_layer" name="top layer" kind="layer" parent="supply_shelf" x="-1.6" y="0" z="1.2" size_x="0.4" size_y="1.2" size_z="0.35"/>
  <location id="top_position_1" name="position 1 of the top layer" kind="slot" parent="top_layer" x="-1.6" y="-0.4" z="1.2" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="top_position_2" name="position 2 of the top layer" kind="slot" parent="top_layer" x="-1.6" y="0" z="1.2" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="top_position_3" name="position 3 of the top layer" kind="slot" parent="top_layer" x="-1.6" y="0.4" z="1.2" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="bottom_layer" name="bottom layer" kind="layer" parent="supply_shelf" x="-1.6" y="0" z="0.5" size_x="0.4" size_y="1.2" size_z="0.35"/>
  <location id="medicine_cabinet" name="medicine cabinet" kind="container" parent="supply_room" x="-0.5" y="1.7" z="0" size_x="0.8" size_y="0.4" size_z="1.8" open="false"/>
  <location id="cabinet_position_1" name="position 1 of the medicine cabinet" kind="slot" parent="medicine_cabinet" x="-0.75" y="1.7" z="1.0" size_x="0.2" size_y="0.3" size_z="0.3"/>
  <location id="cabinet_position_2" name="position 2 of the medicine cabinet" kind="slot" parent="medicine_cabinet" x="-0.5" y="1.7" z="1.0" size_x="0.2" size_y="0.3" size_z="0.3"/>
  <location id="cabinet_position_3" name="position 3 of the medicine cabinet" kind="slot" parent="medicine_cabinet" x="-0.25" y="1.7" z="1.0" size_x="0.2" size_y="0.3" size_z="0.3"/>
  <location id="fridge" name="medicine fridge" kind="container" parent="supply_room" x="0.8" y="1.7" z="0" size_x="0.6" size_y="0.5" size_z="1.2" open="false"/>
  <location id="supply_cart" name="supply cart" kind="furniture" parent="supply_room" x="0.8" y="-1.2" z="0" size_x="0.5" size_y="0.8" size_z="0.9"/>
  <location id="cart_top" name="top of the supply cart" kind="surface" parent="supply_cart" x="0.8" y="-1.2" z="0.9" size_x="0.5" size_y="0.8" size_z="0.4"/>
  <location id="cart_tray" name="lower tray of the supply cart" kind="surface" parent="supply_cart" x="0.8" y="-1.2" z="0.3" size_x="0.5" size_y="0.8" size_z="0.3"/>
  <location id="bed_1" name="bed 1" kind="furniture" parent="ward" x="4" y="1" z="0" size_x="1.0" size_y="2.0" size_z="0.6"/>
  <location id="bed_2" name="bed 2" kind="furniture" parent="ward" x="6" y="1" z="0" size_x="1.0" size_y="2.0" size_z="0.6"/>
  <location id="bedside_table_1" name="bedside table 1" kind="furniture" parent="ward" x="3.2" y="1.5" z="0" size_x="0.4" size_y="0.4" size_z="0.7"/>
  <location id="bedside_table_2" name="bedside table 2" kind="furniture" parent="ward" x="6.8" y="1.5" z="0" size_x="0.4" size_y="0.4" size_z="0.7"/>
  <location id="patient_locker" name="patient locker" kind="container" parent="ward" x="5" y="-1.7" z="0" size_x="0.5" size_y="0.5" size_z="1.8" open="false"/>
  <location id="window_sill" name="window sill" kind="surface" parent="ward" x="7.3" y="-1" z="0.9" size_x="0.3" size_y="1.2" size_z="0.5"/>
  <location id="nurse_desk" name="nurse desk" kind="furniture" parent="nurse_station" x="0.5" y="5.5" z="0" size_x="1.4" size_y="0.7" size_z="0.75"/>
  <location id="desk_top" name="top of the nurse desk" kind="surface" parent="nurse_desk" x="0.5" y="5.5" z="0.75" size_x="1.4" size_y="0.7" size_z="0.5"/>
  <location id="desk_drawer" name="desk drawer" kind="container" parent="nurse_desk" x="0.9" y="5.5" z="0.55" size_x="0.4" size_y="0.5" size_z="0.15" open="false"/>
  <object id="bandage_box" name="box of bandages" color="white" shape="cuboid" category="supply" x="-1.6" y="-0.4" z="1.25" size_x="0.2" size_y="0.12" size_z="0.1" on="top_position_1"/>
  <object id="gloves_blue" name="box of gloves" color="blue" shape="cuboid" category="supply" x="-1.6" y="0" z="1.25" size_x="0.25" size_y="0.13" size_z="0.1" on="top_position_2"/>
  <object id="gloves_purple" name="box of gloves" color="purple" shape="cuboid" category="supply" x="-1.6" y="-0.3" z="0.55" size_x="0.25" size_y="0.13" size_z="0.1" on="bottom_layer"/>
  <object id="shelf_label" name="shelf label" color="yellow" shape="cuboid" category="sign" x="-1.6" y="0.4" z="0.525" size_x="0.1" size_y="0.02" size_z="0.05" on="bottom_layer"/>
  <object id="water_bottle" name="bottle of water" color="clear" shape="cylinder" category="drink" x="0.7" y="-1.4" z="1.0" size_x="0.07" size_y="0.07" size_z="0.2" on="cart_top"/>
  <object id="tape" name="tape" color="white" shape="cylinder" category="supply" x="0.9" y="-1.0" z="0.925" size_x="0.1" size_y="0.1" size_z="0.05" on="cart_top"/>
  <object id="tray" name="tray" color="grey" shape="cuboid" category="dish" x="0.8" y="-1.2" z="0.315" size_x="0.4" size_y="0.3" size_z="0.03" on="cart_tray"/>
  <object id="cup_red" name="cup" color="red" shape="cylinder" category="dish" x="3.2" y="1.5" z="0.75" size_x="0.08" size_y="0.08" size_z="0.1" on="bedside_table_1"/>
  <object id="cup_green" name="cup" color="green" shape="cylinder" category="dish" x="6.8" y="1.5" z="0.75" size_x="0.08" size_y="0.08" size_z="0.1" on="bedside_table_2"/>
  <object id="pen_black" name="pen" color="black" shape="cylinder" category="stationery" x="0.2" y="5.4" z="0.7575" size_x="0.14" size_y="0.015" size_z="0.015" on="desk_top"/>
  <object id="clipboard" name="clipboard" color="brown" shape="cuboid" category="stationery" x="0.6" y="5.55" z="0.76" size_x="0.23" size_y="0.32" size_z="0.02" on="desk_top"/>
  <object id="pen_blue" name="pen" color="blue" shape="cylinder" category="stationery" x="0.9" y="5.5" z="0.5575" size_x="0.14" size_y="0.015" size_z="0.015" on="desk_drawer"/>
  <object id="vial_blue" name="vial" color="blue" shape="cylinder" category="medicine" x="0.7" y="1.7" z="0.03" size_x="0.03" size_y="0.03" size_z="0.06" on="fridge"/>
  <object id="vial_orange" name="vial" color="orange" shape="cylinder" category="medicine" x="0.9" y="1.7" z="0.03" size_x="0.03" size_y="0.03" size_z="0.06" on="fridge"/>
  <object id="thermometer" name="thermometer" color="white" shape="cuboid" category="supply" x="-0.75" y="1.7" z="1.01" size_x="0.15" size_y="0.03" size_z="0.02" on="cabinet_position_1"/>
  <object id="pill_bottle" name="bottle of pills" color="orange" shape="cylinder" category="medicine" x="-0.5" y="1.7" z="1.05" size_x="0.05" size_y="0.05" size_z="0.1" on="cabinet_position_2"/>
  <object id="book" name="book" color="green" shape="cuboid" category="book" x="7.3" y="-1.3" z="0.915" size_x="0.15" size_y="0.22" size_z="0.03" on="window_sill"/>
  <object id="can" name="can" color="silver" shape="cylinder" category="drink" x="7.3" y="-0.7" z="0.96" size_x="0.066" size_y="0.066" size_z="0.12" on="window_sill"/>
  <object id="bag" name="bag" color="black" shape="cuboid" category="belonging" x="5" y="-1.7" z="0.2" size_x="0.35" size_y="0.2" size_z="0.4" on="patient_locker"/>
</semantic_map>
