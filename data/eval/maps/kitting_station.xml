<?xml version="1.0" encoding="UTF-8"?>
<!-- Fixed arm kitting motor assemblies: parts on the supply table go into a fixture with three
     marked slots (the first already holds a controller board). -->
<semantic_map version="1" scene="kitting_station" frame="world" unit="m">
  <robot id="arm" kind="fixed_manipulator" x="0" y="0" z="0.8"/>
  <location id="kit_fixture" name="kitting fixture" kind="furniture" x="0.49" y="0.3" z="0"/>
  <location id="kit_slot_1" name="first kit slot" kind="slot" parent="kit_fixture" x="0.33" y="0.3" z="0.80"/>
  <location id="kit_slot_2" name="second kit slot" kind="slot" parent="kit_fixture" x="0.49" y="0.3" z="0.80"/>
  <location id="kit_slot_3" name="third kit slot" kind="slot" parent="kit_fixture" x="0.65" y="0.3" z="0.80"/>
  <location id="supply_table" name="supply table" kind="furniture" x="0.45" y="-0.4" z="0"/>
  <object id="controller_board" name="controller board" color="green" shape="cuboid" category="part"
          x="0.33" y="0.3" z="0.81" size_x="0.09" size_y="0.07" size_z="0.02" on="kit_slot_1"/>
  <object id="motor" name="small motor" color="silver" shape="cylinder" category="part"
          x="0.3" y="-0.3" z="0.79" size_x="0.06" size_y="0.06" size_z="0.08" on="supply_table"/>
  <object id="gearbox" name="gearbox" color="black" shape="cuboid" category="part"
          x="0.45" y="-0.3" z="0.78" size_x="0.08" size_y="0.08" size_z="0.06" on="supply_table"/>
  <object id="bracket" name="mounting bracket" color="grey" shape="cuboid" category="part"
          x="0.6" y="-0.3" z="0.76" size_x="0.10" size_y="0.05" size_z="0.02" on="supply_table"/>
  <object id="cable_harness" name="cable harness" color="red" shape="cuboid" category="part"
          x="0.35" y="-0.5" z="0.765" size_x="0.10" size_y="0.10" size_z="0.03" on="supply_table"/>
  <object id="screw_bag" name="bag of screws" color="white" shape="cuboid" category="part"
          x="0.55" y="-0.5" z="0.78" on="supply_table"/>
</semantic_map>
