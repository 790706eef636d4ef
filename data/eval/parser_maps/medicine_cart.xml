<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="medicine_cart" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="cart" name="medicine cart" kind="furniture" x="0.5" y="0" z="0" size_x="0.6" size_y="1.0" size_z="0.9"/>
  <location id="cart_top" name="top of the cart" kind="surface" parent="cart" x="0.5" y="-0.25" z="0.9" size_x="0.5" size_y="0.45" size_z="0.4"/>
  <location id="tray" name="tray" kind="surface" parent="cart" x="0.5" y="0.25" z="0.9" size_x="0.5" size_y="0.45" size_z="0.2"/>
  <location id="cup_1" name="cup 1" kind="slot" parent="tray" x="0.4" y="0.07" z="0.9" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="cup_2" name="cup 2" kind="slot" parent="tray" x="0.4" y="0.16" z="0.9" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="cup_3" name="cup 3" kind="slot" parent="tray" x="0.4" y="0.25" z="0.9" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="cup_4" name="cup 4" kind="slot" parent="tray" x="0.4" y="0.34" z="0.9" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="cup_5" name="cup 5" kind="slot" parent="tray" x="0.4" y="0.43" z="0.9" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="cup_6" name="cup 6" kind="slot" parent="tray" x="0.6" y="0.07" z="0.9" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="cup_7" name="cup 7" kind="slot" parent="tray" x="0.6" y="0.16" z="0.9" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="cup_8" name="cup 8" kind="slot" parent="tray" x="0.6" y="0.25" z="0.9" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="cup_9" name="cup 9" kind="slot" parent="tray" x="0.6" y="0.34" z="0.9" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="cup_10" name="cup 10" kind="slot" parent="tray" x="0.6" y="0.43" z="0.9" size_x="0.08" size_y="0.08" size_z="0.1"/>
  <location id="top_drawer" name="top drawer" kind="container" parent="cart" x="0.5" y="0" z="0.6" size_x="0.5" size_y="0.9" size_z="0.2" open="false"/>
  <location id="top_drawer_slot_1" name="slot 1 of the top drawer" kind="slot" parent="top_drawer" x="0.5" y="-0.3" z="0.6" size_x="0.15" size_y="0.15" size_z="0.15"/>
  <location id="top_drawer_slot_2" name="slot 2 of the top drawer" kind="slot" parent="top_drawer" x="0.5" y="-0.1" z="0.6" size_x="0.15" size_y="0.15" size_z="0.15"/>
  <location id="top_drawer_slot_3" name="slot 3 of the top drawer" kind="slot" parent="top_drawer" x="0.5" y="0.1" z="0.6" size_x="0.15" size_y="0.15" size_z="0.15"/>
  <location id="top_drawer_slot_4" name="slot 4 of the top drawer" kind="slot" parent="top_drawer" x="0.5" y="0.3" z="0.6" size_x="0.15" size_y="0.15" size_z="0.15"/>
  <location id="bottom_drawer" name="bottom drawer" kind="container" parent="cart" x="0.5" y="0" z="0.3" size_x="0.5" size_y="0.9" size_z="0.25" open="false"/>
  <location id="sharps_bin" name="sharps bin" kind="container" x="0.5" y="-0.75" z="0" size_x="0.2" size_y="0.2" size_z="0.6" open="false"/>
  <location id="waste_bin" name="waste bin" kind="container" x="0.1" y="-0.75" z="0" size_x="0.3" size_y="0.3" size_z="0.5"/>
  <location id="side_shelf" name="side shelf" kind="furniture" x="-0.5" y="0" z="0" size_x="0.2" size_y="0.6" size_z="1.2"/>
  <location id="upper_shelf" name="upper shelf" kind="layer" parent="side_shelf" x="-0.5" y="0" z="0.8" size_x="0.2" size_y="0.6" size_z="0.3"/>
  <location id="lower_shelf" name="lower shelf" kind="layer" parent="side_shelf" x="-0.5" y="0" z="0.4" size_x="0.2" size_y="0.6" size_z="0.3"/>
  <location id="position_11" name="position 1 of the upper shelf" kind="slot" parent="upper_shelf" x="-0.5" y="-0.2" z="0.8" size_x="0.1" size_y="0.1" size_z="0.25"/>
  <location id="position_12" name="position 2 of the upper shelf" kind="slot" parent="upper_shelf" x="-0.5" y="-0.1" z="0.8" size_x="0.1" size_y="0.1" size_z="0.25"/>
  <location id="position_13" name="position 3 of the upper shelf" kind="slot" parent="upper_shelf" x="-0.5" y="0" z="0.8" size_x="0.1" size_y="0.1" size_z="0.25"/>
  <location id="position_14" name="position 4 of the upper shelf" kind="slot" parent="upper_shelf" x="-0.5" y="0.1" z="0.8" size_x="0.1" size_y="0.1" size_z="0.25"/>
  <location id="position_15" name="position 5 of the upper shelf" kind="slot" parent="upper_shelf" x="-0.5" y="0.2" z="0.8" size_x="0.1" size_y="0.1" size_z="0.25"/>
  <location id="position_21" name="position 1 of the lower shelf" kind="slot" parent="lower_shelf" x="-0.5" y="-0.2" z="0.4" size_x="0.1" size_y="0.1" size_z="0.3"/>
  <location id="position_22" name="position 2 of the lower shelf" kind="slot" parent="lower_shelf" x="-0.5" y="-0.1" z="0.4" size_x="0.1" size_y="0.1" size_z="0.3"/>
  <location id="position_23" name="position 3 of the lower shelf" kind="slot" parent="lower_shelf" x="-0.5" y="0" z="0.4" size_x="0.1" size_y="0.1" size_z="0.3"/>
  <location id="position_24" name="position 4 of the lower shelf" kind="slot" parent="lower_shelf" x="-0.5" y="0.1" z="0.4" size_x="0.1" size_y="0.1" size_z="0.3"/>
  <location id="position_25" name="position 5 of the lower shelf" kind="slot" parent="lower_shelf" x="-0.5" y="0.2" z="0.4" size_x="0.1" size_y="0.1" size_z="0.3"/>
  <location id="bedside_table" name="bedside table" kind="furniture" x="0.1" y="0.75" z="0" size_x="0.5" size_y="0.4" size_z="0.7"/>
  <location id="bedside_top" name="top of the bedside table" kind="surface" parent="bedside_table" x="0.1" y="0.75" z="0.7" size_x="0.5" size_y="0.4" size_z="0.4"/>
  <object id="blister_green" name="blister pack" color="green" shape="cuboid" category="medicine" x="0.4" y="0.07" z="0.91" size_x="0.06" size_y="0.06" size_z="0.02" on="cup_1"/>
  <object id="blister_yellow" name="blister pack" color="yellow" shape="cuboid" category="medicine" x="0.4" y="0.16" z="0.91" size_x="0.06" size_y="0.06" size_z="0.02" on="cup_2"/>
  <object id="patch" name="patch" color="beige" shape="cuboid" category="medicine" x="0.4" y="0.34" z="0.905" size_x="0.06" size_y="0.06" size_z="0.01" on="cup_4"/>
  <object id="tablet" name="tablet" color="white" shape="cylinder" category="medicine" x="0.6" y="0.16" z="0.905" size_x="0.02" size_y="0.02" size_z="0.01" on="cup_7"/>
  <object id="pill_bottle_red" name="pill bottle" color="red" shape="cylinder" category="medicine" x="0.5" y="-0.3" z="0.65" size_x="0.05" size_y="0.05" size_z="0.1" on="top_drawer_slot_1"/>
  <object id="pill_bottle_white" name="pill bottle" color="white" shape="cylinder" category="medicine" x="0.5" y="-0.1" z="0.65" size_x="0.05" size_y="0.05" size_z="0.1" on="top_drawer_slot_2"/>
  <object id="insulin_pen" name="insulin pen" color="blue" shape="cylinder" category="medicine" x="0.5" y="0.1" z="0.61" size_x="0.02" size_y="0.14" size_z="0.02" on="top_drawer_slot_3"/>
  <object id="bandage" name="bandage" color="white" shape="cylinder" category="dressing" x="0.5" y="-0.25" z="0.34" size_x="0.08" size_y="0.08" size_z="0.08" on="bottom_drawer"/>
  <object id="gauze_pad" name="gauze pad" color="white" shape="cuboid" category="dressing" x="0.5" y="0.0" z="0.31" size_x="0.1" size_y="0.1" size_z="0.02" on="bottom_drawer"/>
  <object id="tape" name="tape" color="white" shape="cylinder" category="dressing" x="0.5" y="0.25" z="0.325" size_x="0.05" size_y="0.05" size_z="0.05" on="bottom_drawer"/>
  <object id="syringe" name="syringe" color="white" shape="cylinder" category="instrument" x="0.45" y="-0.4" z="0.91" size_x="0.02" size_y="0.12" size_z="0.02" on="cart_top"/>
  <object id="used_needle" name="used needle" color="grey" shape="cylinder" category="sharps" x="0.6" y="-0.4" z="0.905" size_x="0.01" size_y="0.08" size_z="0.01" on="cart_top"/>
  <object id="glove_box" name="box of gloves" color="blue" shape="cuboid" category="supply" x="0.45" y="-0.15" z="0.95" size_x="0.12" size_y="0.24" size_z="0.1" on="cart_top"/>
  <object id="thermometer" name="thermometer" color="white" shape="cuboid" category="instrument" x="0.65" y="-0.2" z="0.91" size_x="0.03" size_y="0.15" size_z="0.02" on="cart_top"/>
  <object id="scissors" name="scissors" color="silver" shape="cuboid" category="instrument" x="0.65" y="-0.05" z="0.905" size_x="0.06" size_y="0.14" size_z="0.01" on="cart_top"/>
  <object id="drawer_key" name="drawer key" color="silver" shape="cuboid" category="tool" x="0.0" y="0.7" z="0.705" size_x="0.02" size_y="0.05" size_z="0.01" on="bedside_top"/>
  <object id="eye_drops" name="eye drops" color="blue" shape="cylinder" category="medicine" x="-0.5" y="-0.2" z="0.84" size_x="0.03" size_y="0.03" size_z="0.08" on="position_11"/>
  <object id="spray" name="spray" color="green" shape="cylinder" category="medicine" x="-0.5" y="-0.1" z="0.86" size_x="0.04" size_y="0.04" size_z="0.12" on="position_12"/>
  <object id="inhaler" name="inhaler" color="blue" shape="cuboid" category="medicine" x="-0.5" y="0.0" z="0.85" size_x="0.04" size_y="0.06" size_z="0.1" on="position_13"/>
  <object id="saline_bag" name="saline bag" color="clear" shape="cuboid" category="fluid" x="-0.5" y="-0.2" z="0.5" size_x="0.08" size_y="0.04" size_z="0.2" on="position_21"/>
  <object id="ointment" name="ointment tube" color="yellow" shape="cylinder" category="medicine" x="-0.5" y="-0.1" z="0.415" size_x="0.03" size_y="0.1" size_z="0.03" on="position_22"/>
  <object id="lancet" name="lancet" color="blue" shape="cylinder" category="instrument" x="-0.5" y="0.0" z="0.405" size_x="0.01" size_y="0.04" size_z="0.01" on="position_23"/>
  <object id="glucose_meter" name="glucose meter" color="black" shape="cuboid" category="instrument" x="-0.5" y="0.1" z="0.42" size_x="0.06" size_y="0.09" size_z="0.04" on="position_24"/>
</semantic_map>
