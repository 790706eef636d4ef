<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="pantry" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0" y="0.4" z="0" at="kitchen"/>
  <location id="kitchen" name="kitchen" kind="room" x="0" y="0" z="0" size_x="5" size_y="4" size_z="2.6"/>
  <location id="pantry" name="pantry" kind="room" x="4" y="0" z="0" size_x="3" size_y="3" size_z="2.6"/>

  <location id="counter" name="kitchen counter" kind="furniture" parent="kitchen" x="-1.5" y="1.6" z="0" size_x="1.6" size_y="0.6" size_z="0.9"/>
  <location id="bread_bin" name="bread bin" kind="container" parent="counter" x="-2.1" y="1.6" z="0.9" size_x="0.35" size_y="0.25" size_z="0.2" open="false"/>
  <location id="cupboard" name="cupboard" kind="container" parent="kitchen" x="-0.3" y="1.7" z="0" size_x="0.6" size_y="0.5" size_z="0.8" open="false"/>
  <location id="dining_table" name="dining table" kind="furniture" parent="kitchen" x="0.5" y="-1.0" z="0" size_x="1.2" size_y="0.8" size_z="0.75"/>
  <location id="wall_shelf" name="wall shelf" kind="furniture" parent="kitchen" x="1.8" y="1.8" z="0" size_x="0.8" size_y="0.3" size_z="1.2"/>

  <location id="pantry_shelf" name="pantry shelf" kind="furniture" parent="pantry" x="5.0" y="0" z="0" size_x="0.4" size_y="1.2" size_z="1.6"/>
  <location id="shelf_1" name="shelf 1" kind="layer" parent="pantry_shelf" x="5.0" y="0" z="0.3" size_x="0.4" size_y="1.2" size_z="0.45"/>
  <location id="shelf_1_slot_1" name="slot 1 of shelf 1" kind="slot" parent="shelf_1" x="5.0" y="-0.45" z="0.3" size_x="0.2" size_y="0.25" size_z="0.4"/>
  <location id="shelf_1_slot_2" name="slot 2 of shelf 1" kind="slot" parent="shelf_1" x="5.0" y="-0.15" z="0.3" size_x="0.2" size_y="0.25" size_z="0.4"/>
  <location id="shelf_1_slot_3" name="slot 3 of shelf 1" kind="slot" parent="shelf_1" x="5.0" y="0.15" z="0.3" size_x="0.2" size_y="0.25" size_z="0.4"/>
  <location id="shelf_1_slot_4" name="slot 4 of shelf 1" kind="slot" parent="shelf_1" x="5.0" y="0.45" z="0.3" size_x="0.2" size_y="0.25" size_z="0.4"/>
  <location id="shelf_2" name="shelf 2" kind="layer" parent="pantry_shelf" x="5.0" y="0" z="0.8" size_x="0.4" size_y="1.2" size_z="0.45"/>
  <location id="shelf_2_slot_1" name="slot 1 of shelf 2" kind="slot" parent="shelf_2" x="5.0" y="-0.45" z="0.8" size_x="0.2" size_y="0.25" size_z="0.4"/>
  <location id="shelf_2_slot_2" name="slot 2 of shelf 2" kind="slot" parent="shelf_2" x="5.0" y="-0.15" z="0.8" size_x="0.2" size_y="0.25" size_z="0.4"/>
  <location id="shelf_2_slot_3" name="slot 3 of shelf 2" kind="slot" parent="shelf_2" x="5.0" y="0.15" z="0.8" size_x="0.2" size_y="0.25" size_z="0.4"/>
  <location id="shelf_2_slot_4" name="slot 4 of shelf 2" kind="slot" parent="shelf_2" x="5.0" y="0.45" z="0.8" size_x="0.2" size_y="0.25" size_z="0.4"/>
  <location id="shelf_3" name="shelf 3" kind="layer" parent="pantry_shelf" x="5.0" y="0" z="1.3" size_x="0.4" size_y="1.2" size_z="0.3"/>
  <location id="shelf_3_slot_1" name="slot 1 of shelf 3" kind="slot" parent="shelf_3" x="5.0" y="-0.45" z="1.3" size_x="0.2" size_y="0.25" size_z="0.3"/>
  <location id="shelf_3_slot_2" name="slot 2 of shelf 3" kind="slot" parent="shelf_3" x="5.0" y="-0.15" z="1.3" size_x="0.2" size_y="0.25" size_z="0.3"/>
  <location id="shelf_3_slot_3" name="slot 3 of shelf 3" kind="slot" parent="shelf_3" x="5.0" y="0.15" z="1.3" size_x="0.2" size_y="0.25" size_z="0.3"/>
  <location id="shelf_3_slot_4" name="slot 4 of shelf 3" kind="slot" parent="shelf_3" x="5.0" y="0.45" z="1.3" size_x="0.2" size_y="0.25" size_z="0.3"/>

  <object id="rice" name="rice" color="white" shape="cuboid" category="food" x="5.0" y="-0.45" z="0.41" size_x="0.15" size_y="0.08" size_z="0.22" on="shelf_1_slot_1"/>
  <object id="paper_towels" name="paper towels" color="white" shape="cylinder" category="household" x="5.0" y="-0.15" z="0.425" size_x="0.12" size_y="0.12" size_z="0.25" on="shelf_1_slot_2"/>
  <object id="soda_can_red" name="soda can" color="red" shape="cylinder" category="drink" x="5.0" y="-0.45" z="0.86" size_x="0.066" size_y="0.066" size_z="0.12" on="shelf_2_slot_1"/>
  <object id="soda_can_green" name="soda can" color="green" shape="cylinder" category="drink" x="5.0" y="-0.15" z="0.86" size_x="0.066" size_y="0.066" size_z="0.12" on="shelf_2_slot_2"/>
  <object id="peanut_butter" name="peanut butter" color="brown" shape="cylinder" category="food" x="5.0" y="0.45" z="0.86" size_x="0.09" size_y="0.09" size_z="0.12" on="shelf_2_slot_4"/>
  <object id="cereal" name="cereal" color="yellow" shape="cuboid" category="food" x="5.0" y="-0.45" z="1.44" size_x="0.2" size_y="0.07" size_z="0.28" on="shelf_3_slot_1"/>
  <object id="olive_oil" name="olive oil" color="green" shape="cylinder" category="food" x="5.0" y="0.15" z="1.44" size_x="0.07" size_y="0.07" size_z="0.28" on="shelf_3_slot_3"/>
  <object id="chips" name="chips" color="yellow" shape="cuboid" category="snack" x="5.0" y="0.45" z="1.425" size_x="0.18" size_y="0.08" size_z="0.25" on="shelf_3_slot_4"/>

  <object id="dish_soap" name="dish soap" color="green" shape="cylinder" category="household" x="-1.2" y="1.6" z="1.0" size_x="0.07" size_y="0.07" size_z="0.2" on="counter"/>
  <object id="hot_sauce" name="hot sauce" color="red" shape="cylinder" category="food" x="-0.9" y="1.55" z="0.975" size_x="0.05" size_y="0.05" size_z="0.15" on="counter"/>
  <object id="cup_white" name="cup" color="white" shape="cylinder" category="dish" x="-1.6" y="1.5" z="0.95" size_x="0.08" size_y="0.08" size_z="0.1" on="counter"/>
  <object id="bread" name="bread" color="brown" shape="cuboid" category="food" x="-2.1" y="1.6" z="0.95" size_x="0.25" size_y="0.12" size_z="0.1" on="bread_bin"/>

  <object id="cup_blue" name="cup" color="blue" shape="cylinder" category="dish" x="0.2" y="-1.0" z="0.8" size_x="0.08" size_y="0.08" size_z="0.1" on="dining_table"/>
  <object id="bowl" name="bowl" color="white" shape="cylinder" category="dish" x="0.75" y="-1.0" z="0.785" size_x="0.16" size_y="0.16" size_z="0.07" on="dining_table"/>
  <object id="jam" name="strawberry jam" color="red" shape="cylinder" category="food" x="0.5" y="-0.75" z="0.795" size_x="0.07" size_y="0.07" size_z="0.09" on="dining_table"/>

  <object id="tape" name="tape" color="grey" shape="cylinder" category="tool" x="1.6" y="1.8" z="1.225" size_x="0.1" size_y="0.1" size_z="0.05" on="wall_shelf"/>
  <object id="glue" name="glue" color="orange" shape="cylinder" category="tool" x="2.0" y="1.8" z="1.25" size_x="0.03" size_y="0.03" size_z="0.1" on="wall_shelf"/>

  <object id="sponge" name="sponge" color="yellow" shape="cuboid" category="household" x="-0.45" y="1.7" z="0.02" size_x="0.1" size_y="0.07" size_z="0.04" on="cupboard"/>
  <object id="can" name="can" color="silver" shape="cylinder" category="food" x="-0.15" y="1.7" z="0.055" size_x="0.08" size_y="0.08" size_z="0.11" on="cupboard"/>
</semantic_map>
