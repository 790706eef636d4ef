<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="pastry_counter" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="counter" name="counter" kind="furniture" x="0.5" y="0" z="0" size_x="0.6" size_y="1.4" size_z="0.9"/>
  <location id="tray_1" name="tray 1" kind="surface" parent="counter" x="0.4" y="0.35" z="0.92" size_x="0.3" size_y="0.45" size_z="0.3"/>
  <location id="tray_1_position_1" name="position 1 of tray 1" kind="slot" parent="tray_1" x="0.33" y="0.2" z="0.92" size_x="0.12" size_y="0.12" size_z="0.2"/>
  <location id="tray_1_position_2" name="position 2 of tray 1" kind="slot" parent="tray_1" x="0.47" y="0.2" z="0.92" size_x="0.12" size_y="0.12" size_z="0.2"/>
  <location id="tray_1_position_3" name="position 3 of tray 1" kind="slot" parent="tray_1" x="0.33" y="0.35" z="0.92" size_x="0.12" size_y="0.12" size_z="0.2"/>
  <location id="tray_1_position_4" name="position 4 of tray 1" kind="slot" parent="tray_1" x="0.47" y="0.35" z="0.92" size_x="0.12" size_y="0.12" size_z="0.2"/>
  <location id="tray_1_position_5" name="position 5 of tray 1" kind="slot" parent="tray_1" x="0.33" y="0.5" z="0.92" size_x="0.12" size_y="0.12" size_z="0.2"/>
  <location id="tray_1_position_6" name="position 6 of tray 1" kind="slot" parent="tray_1" x="0.47" y="0.5" z="0.92" size_x="0.12" size_y="0.12" size_z="0.2"/>
  <location id="tray_2" name="tray 2" kind="surface" parent="counter" x="0.4" y="-0.35" z="0.92" size_x="0.3" size_y="0.45" size_z="0.3"/>
  <location id="tray_2_position_1" name="position 1 of tray 2" kind="slot" parent="tray_2" x="0.33" y="-0.2" z="0.92" size_x="0.12" size_y="0.12" size_z="0.2"/>
  <location id="tray_2_position_2" name="position 2 of tray 2" kind="slot" parent="tray_2" x="0.47" y="-0.2" z="0.92" size_x="0.12" size_y="0.12" size_z="0.2"/>
  <location id="tray_2_position_3" name="position 3 of tray 2" kind="slot" parent="tray_2" x="0.33" y="-0.35" z="0.92" size_x="0.12" size_y="0.12" size_z="0.2"/>
  <location id="tray_2_position_4" name="position 4 of tray 2" kind="slot" parent="tray_2" x="0.47" y="-0.35" z="0.92" size_x="0.12" size_y="0.12" size_z="0.2"/>
  <location id="tray_2_position_5" name="position 5 of tray 2" kind="slot" parent="tray_2" x="0.33" y="-0.5" z="0.92" size_x="0.12" size_y="0.12" size_z="0.2"/>
  <location id="tray_2_position_6" name="position 6 of tray 2" kind="slot" parent="tray_2" x="0.47" y="-0.5" z="0.92" size_x="0.12" size_y="0.12" size_z="0.2"/>
  <location id="cake_stand" name="cake stand" kind="surface" parent="counter" x="0.7" y="0" z="1.0" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="scale" name="weighing scale" kind="surface" parent="counter" x="0.75" y="-0.4" z="0.95" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="bread_basket" name="bread basket" kind="container" parent="counter" x="0.7" y="0.5" z="0.9" size_x="0.25" size_y="0.25" size_z="0.12"/>
  <location id="glass_case" name="glass case" kind="container" x="0" y="0.7" z="0.6" size_x="0.5" size_y="0.3" size_z="0.5" open="false"/>
  <location id="case_position_1" name="position 1 of the glass case" kind="slot" parent="glass_case" x="-0.18" y="0.7" z="0.62" size_x="0.1" size_y="0.2" size_z="0.2"/>
  <location id="case_position_2" name="position 2 of the glass case" kind="slot" parent="glass_case" x="-0.06" y="0.7" z="0.62" size_x="0.1" size_y="0.2" size_z="0.2"/>
  <location id="case_position_3" name="position 3 of the glass case" kind="slot" parent="glass_case" x="0.06" y="0.7" z="0.62" size_x="0.1" size_y="0.2" size_z="0.2"/>
  <location id="case_position_4" name="position 4 of the glass case" kind="slot" parent="glass_case" x="0.18" y="0.7" z="0.62" size_x="0.1" size_y="0.2" size_z="0.2"/>
  <location id="warming_drawer" name="warming drawer" kind="container" x="0" y="-0.7" z="0.4" size_x="0.5" size_y="0.3" size_z="0.2" open="false"/>
  <location id="drawer_position_1" name="position 1 of the warming drawer" kind="slot" parent="warming_drawer" x="-0.15" y="-0.7" z="0.41" size_x="0.14" size_y="0.25" size_z="0.15"/>
  <location id="drawer_position_2" name="position 2 of the warming drawer" kind="slot" parent="warming_drawer" x="0" y="-0.7" z="0.41" size_x="0.14" size_y="0.25" size_z="0.15"/>
  <location id="drawer_position_3" name="position 3 of the warming drawer" kind="slot" parent="warming_drawer" x="0.15" y="-0.7" z="0.41" size_x="0.14" size_y="0.25" size_z="0.15"/>
  <location id="pastry_box" name="pastry box" kind="container" x="-0.5" y="0" z="0.8" size_x="0.3" size_y="0.3" size_z="0.15" open="false"/>
  <location id="serving_ledge" name="serving ledge" kind="furniture" x="-0.45" y="-0.45" z="0" size_x="0.3" size_y="0.6" size_z="0.85"/>
  <location id="ledge_position_1" name="position 1 of the serving ledge" kind="slot" parent="serving_ledge" x="-0.45" y="-0.67" z="0.85" size_x="0.12" size_y="0.12" size_z="0.2"/>
  <location id="ledge_position_2" name="position 2 of the serving ledge" kind="slot" parent="serving_ledge" x="-0.45" y="-0.52" z="0.85" size_x="0.12" size_y="0.12" size_z="0.2"/>
  <location id="ledge_position_3" name="position 3 of the serving ledge" kind="slot" parent="serving_ledge" x="-0.45" y="-0.37" z="0.85" size_x="0.12" size_y="0.12" size_z="0.2"/>
  <location id="ledge_position_4" name="position 4 of the serving ledge" kind="slot" parent="serving_ledge" x="-0.45" y="-0.22" z="0.85" size_x="0.12" size_y="0.12" size_z="0.2"/>
  <location id="cooling_rack" name="cooling rack" kind="furniture" x="0.5" y="-0.95" z="0" size_x="0.4" size_y="0.3" size_z="0.9"/>
  <object id="object_1" name="macaron" color="pink" shape="cylinder" category="pastry" x="0.33" y="0.2" z="0.935" size_x="0.05" size_y="0.05" size_z="0.03" on="tray_1_position_1"/>
  <object id="object_2" name="macaron" color="green" shape="cylinder" category="pastry" x="0.47" y="0.2" z="0.935" size_x="0.05" size_y="0.05" size_z="0.03" on="tray_1_position_2"/>
  <object id="object_3" name="cupcake" color="white" shape="cylinder" category="pastry" x="0.33" y="0.35" z="0.96" size_x="0.07" size_y="0.07" size_z="0.08" on="tray_1_position_3"/>
  <object id="object_4" name="cupcake" color="brown" shape="cylinder" category="pastry" x="0.47" y="0.35" z="0.96" size_x="0.07" size_y="0.07" size_z="0.08" on="tray_1_position_4"/>
  <object id="object_5" name="almond croissant" color="yellow" shape="cuboid" category="pastry" x="0.33" y="0.5" z="0.945" size_x="0.1" size_y="0.06" size_z="0.05" on="tray_1_position_5"/>
  <object id="object_6" name="cinnamon twist" color="brown" shape="cuboid" category="pastry" x="0.33" y="-0.2" z="0.94" size_x="0.1" size_y="0.04" size_z="0.04" on="tray_2_position_1"/>
  <object id="object_7" name="roll" color="tan" shape="sphere" category="bread" x="0.47" y="-0.2" z="0.95" size_x="0.08" size_y="0.08" size_z="0.06" on="tray_2_position_2"/>
  <object id="object_8" name="apple turnover" color="yellow" shape="cuboid" category="pastry" x="0.33" y="-0.35" z="0.94" size_x="0.1" size_y="0.07" size_z="0.04" on="tray_2_position_3"/>
  <object id="object_9" name="lemon tart" color="yellow" shape="cylinder" category="pastry" x="0.47" y="-0.35" z="0.935" size_x="0.08" size_y="0.08" size_z="0.03" on="tray_2_position_4"/>
  <object id="object_10" name="cake" color="brown" shape="cylinder" category="cake" x="0.7" y="0" z="1.05" size_x="0.2" size_y="0.2" size_z="0.1" on="cake_stand"/>
  <object id="object_11" name="chocolate eclair" color="brown" shape="cuboid" category="pastry" x="-0.18" y="0.7" z="0.64" size_x="0.04" size_y="0.12" size_z="0.04" on="case_position_1"/>
  <object id="object_12" name="cheesecake slice" color="white" shape="cuboid" category="cake" x="-0.06" y="0.7" z="0.65" size_x="0.06" size_y="0.1" size_z="0.06" on="case_position_2"/>
  <object id="object_13" name="fruit tart" color="red" shape="cylinder" category="pastry" x="0.06" y="0.7" z="0.635" size_x="0.08" size_y="0.08" size_z="0.03" on="case_position_3"/>
  <object id="object_14" name="quiche" color="yellow" shape="cylinder" category="savoury" x="-0.15" y="-0.7" z="0.43" size_x="0.1" size_y="0.1" size_z="0.04" on="drawer_position_1"/>
  <object id="object_15" name="pretzel" color="brown" shape="cuboid" category="bread" x="0" y="-0.7" z="0.425" size_x="0.1" size_y="0.08" size_z="0.03" on="drawer_position_2"/>
  <object id="object_16" name="truffle" color="brown" shape="sphere" category="sweet" x="-0.5" y="0" z="0.815" size_x="0.03" size_y="0.03" size_z="0.03" on="pastry_box"/>
  <object id="object_17" name="baguette" color="tan" shape="cylinder" category="bread" x="0.7" y="0.5" z="0.93" size_x="0.06" size_y="0.2" size_z="0.06" on="bread_basket"/>
  <object id="object_18" name="place card" color="white" shape="cuboid" category="sign" x="-0.45" y="-0.67" z="0.875" size_x="0.08" size_y="0.02" size_z="0.05" on="ledge_position_1"/>
  <object id="object_19" name="open sandwich" color="green" shape="cuboid" category="savoury" x="-0.45" y="-0.52" z="0.87" size_x="0.1" size_y="0.08" size_z="0.04" on="ledge_position_2"/>
  <object id="object_20" name="stamp" color="red" shape="cuboid" category="tool" x="-0.45" y="-0.37" z="0.88" size_x="0.04" size_y="0.04" size_z="0.06" on="ledge_position_3"/>
  <object id="object_21" name="sourdough bread" color="brown" shape="cuboid" category="bread" x="0.45" y="-0.95" z="0.94" size_x="0.12" size_y="0.08" size_z="0.08" on="cooling_rack"/>
  <object id="object_22" name="scone" color="white" shape="cylinder" category="pastry" x="0.6" y="-0.95" z="0.925" size_x="0.07" size_y="0.07" size_z="0.05" on="cooling_rack"/>
</semantic_map>
