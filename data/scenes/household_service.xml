<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="household_service" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="-0.8" y="0.6" z="0" at="living_room"/>
  <location id="living_room" name="living room" kind="room" x="0" y="0" z="0" size_x="5" size_y="4" size_z="2.6"/>
  <location id="kitchen" name="kitchen" kind="room" x="4.5" y="0" z="0" size_x="4" size_y="4" size_z="2.6"/>
  <location id="table" name="table" kind="furniture" parent="living_room" x="0.5" y="1.2" z="0" size_x="0.8" size_y="1.2" size_z="0.75"/>
  <location id="table_position_1" name="position 1 of the table" kind="slot" parent="table" x="0.5" y="0.7" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="table_position_2" name="position 2 of the table" kind="slot" parent="table" x="0.5" y="0.9" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="table_position_3" name="position 3 of the table" kind="slot" parent="table" x="0.5" y="1.1" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="table_position_4" name="position 4 of the table" kind="slot" parent="table" x="0.5" y="1.3" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="table_position_5" name="position 5 of the table" kind="slot" parent="table" x="0.5" y="1.5" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="table_position_6" name="position 6 of the table" kind="slot" parent="table" x="0.5" y="1.7" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="table_position_7" name="position 7 of the table" kind="slot" parent="table" x="0.8" y="0.7" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="table_position_8" name="position 8 of the table" kind="slot" parent="table" x="0.8" y="0.9" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="table_position_9" name="position 9 of the table" kind="slot" parent="table" x="0.8" y="1.1" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="table_position_10" name="position 10 of the table" kind="slot" parent="table" x="0.8" y="1.3" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="table_position_11" name="position 11 of the table" kind="slot" parent="table" x="0.8" y="1.5" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="table_position_12" name="position 12 of the table" kind="slot" parent="table" x="0.8" y="1.7" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="table_position_13" name="position 13 of the table" kind="slot" parent="table" x="0.2" y="0.7" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="table_position_14" name="position 14 of the table" kind="slot" parent="table" x="0.2" y="0.9" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="table_position_15" name="position 15 of the table" kind="slot" parent="table" x="0.2" y="1.1" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="table_position_16" name="position 16 of the table" kind="slot" parent="table" x="0.2" y="1.3" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="table_position_17" name="position 17 of the table" kind="slot" parent="table" x="0.2" y="1.5" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="table_position_18" name="position 18 of the table" kind="slot" parent="table" x="0.2" y="1.7" z="0.75" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="desk" name="desk" kind="furniture" parent="living_room" x="-1.8" y="1.4" z="0" size_x="1.2" size_y="0.6" size_z="0.75"/>
  <location id="desk_top" name="top of the desk" kind="surface" parent="desk" x="-1.8" y="1.4" z="0.75" size_x="1.2" size_y="0.6" size_z="0.5"/>
  <location id="shelf" name="shelf" kind="furniture" parent="living_room" x="-2.2" y="-1.2" z="0" size_x="0.4" size_y="1" size_z="1.5"/>
  <location id="layer_1" name="layer 1" kind="layer" parent="shelf" x="-2.2" y="-1.2" z="0.4"/>
  <location id="position_11" name="position 1 of layer 1" kind="slot" parent="layer_1" x="-2.2" y="-1.6" z="0.4" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="position_12" name="position 2 of layer 1" kind="slot" parent="layer_1" x="-2.2" y="-1.4" z="0.4" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="position_13" name="position 3 of layer 1" kind="slot" parent="layer_1" x="-2.2" y="-1.2" z="0.4" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="position_14" name="position 4 of layer 1" kind="slot" parent="layer_1" x="-2.2" y="-1" z="0.4" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="position_15" name="position 5 of layer 1" kind="slot" parent="layer_1" x="-2.2" y="-0.8" z="0.4" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="layer_2" name="layer 2" kind="layer" parent="shelf" x="-2.2" y="-1.2" z="0.8"/>
  <location id="position_21" name="position 1 of layer 2" kind="slot" parent="layer_2" x="-2.2" y="-1.6" z="0.8" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="position_22" name="position 2 of layer 2" kind="slot" parent="layer_2" x="-2.2" y="-1.4" z="0.8" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="position_23" name="position 3 of layer 2" kind="slot" parent="layer_2" x="-2.2" y="-1.2" z="0.8" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="position_24" name="position 4 of layer 2" kind="slot" parent="layer_2" x="-2.2" y="-1" z="0.8" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="position_25" name="position 5 of layer 2" kind="slot" parent="layer_2" x="-2.2" y="-0.8" z="0.8" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="layer_3" name="layer 3" kind="layer" parent="shelf" x="-2.2" y="-1.2" z="1.2"/>
  <location id="position_31" name="position 1 of layer 3" kind="slot" parent="layer_3" x="-2.2" y="-1.6" z="1.2" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="position_32" name="position 2 of layer 3" kind="slot" parent="layer_3" x="-2.2" y="-1.4" z="1.2" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="position_33" name="position 3 of layer 3" kind="slot" parent="layer_3" x="-2.2" y="-1.2" z="1.2" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="position_34" name="position 4 of layer 3" kind="slot" parent="layer_3" x="-2.2" y="-1" z="1.2" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="position_35" name="position 5 of layer 3" kind="slot" parent="layer_3" x="-2.2" y="-0.8" z="1.2" size_x="0.15" size_y="0.15" size_z="0.3"/>
  <location id="bar" name="bar" kind="furniture" parent="kitchen" x="3.5" y="-1" z="0" size_x="0.6" size_y="1.8" size_z="1.05"/>
  <location id="bar_position_1" name="position 1 of the bar" kind="slot" parent="bar" x="3.6" y="-1.6" z="1.05" size_x="0.15" size_y="0.25" size_z="0.35"/>
  <location id="bar_position_2" name="position 2 of the bar" kind="slot" parent="bar" x="3.6" y="-1.3" z="1.05" size_x="0.15" size_y="0.25" size_z="0.35"/>
  <location id="bar_position_3" name="position 3 of the bar" kind="slot" parent="bar" x="3.6" y="-1" z="1.05" size_x="0.15" size_y="0.25" size_z="0.35"/>
  <location id="bar_position_4" name="position 4 of the bar" kind="slot" parent="bar" x="3.6" y="-0.7" z="1.05" size_x="0.15" size_y="0.25" size_z="0.35"/>
  <location id="bar_position_5" name="position 5 of the bar" kind="slot" parent="bar" x="3.6" y="-0.4" z="1.05" size_x="0.15" size_y="0.25" size_z="0.35"/>
  <location id="bar_front_1" name="front of position 1 of the bar" kind="slot" parent="bar" x="3.4" y="-1.6" z="1.05" size_x="0.15" size_y="0.25" size_z="0.35"/>
  <location id="bar_front_2" name="front of position 2 of the bar" kind="slot" parent="bar" x="3.4" y="-1.3" z="1.05" size_x="0.15" size_y="0.25" size_z="0.35"/>
  <location id="bar_front_3" name="front of position 3 of the bar" kind="slot" parent="bar" x="3.4" y="-1" z="1.05" size_x="0.15" size_y="0.25" size_z="0.35"/>
  <location id="bar_front_4" name="front of position 4 of the bar" kind="slot" parent="bar" x="3.4" y="-0.7" z="1.05" size_x="0.15" size_y="0.25" size_z="0.35"/>
  <location id="bar_front_5" name="front of position 5 of the bar" kind="slot" parent="bar" x="3.4" y="-0.4" z="1.05" size_x="0.15" size_y="0.25" size_z="0.35"/>
  <location id="counter" name="counter" kind="furniture" parent="kitchen" x="4.95" y="1.6" z="0" size_x="0.7" size_y="0.6" size_z="0.9"/>
  <location id="counter_top" name="top of the counter" kind="surface" parent="counter" x="4.95" y="1.6" z="0.9" size_x="0.7" size_y="0.6" size_z="0.5"/>
  <location id="fridge" name="fridge" kind="container" parent="kitchen" x="5.9" y="1.5" z="0" size_x="0.7" size_y="0.7" size_z="1.8" open="false"/>
  <location id="fridge_position_1" name="position 1 of the fridge" kind="slot" parent="fridge" x="5.9" y="1.5" z="0.9" size_x="0.5" size_y="0.5" size_z="0.35"/>
  <location id="fridge_position_2" name="position 2 of the fridge" kind="slot" parent="fridge" x="5.9" y="1.5" z="1.3" size_x="0.5" size_y="0.5" size_z="0.35"/>
  <object id="chocolate" name="chocolate" color="brown" shape="cuboid" category="snack" x="0.5" y="0.7" z="0.76" size_x="0.15" size_y="0.06" size_z="0.02" on="table_position_1"/>
  <object id="bread" name="bread" color="yellow" shape="cuboid" category="food" x="0.5" y="0.9" z="0.8" size_x="0.18" size_y="0.1" size_z="0.1" on="table_position_2"/>
  <object id="cookie" name="cookie" color="orange" shape="cylinder" category="snack" x="0.5" y="1.1" z="0.77" size_x="0.08" size_y="0.08" size_z="0.04" on="table_position_3"/>
  <object id="nut" name="nut" color="brown" shape="cylinder" category="snack" x="0.5" y="1.3" z="0.8" size_x="0.08" size_y="0.08" size_z="0.1" on="table_position_4"/>
  <object id="candy" name="candy" color="red" shape="cuboid" category="snack" x="0.5" y="1.5" z="0.77" size_x="0.1" size_y="0.06" size_z="0.04" on="table_position_5"/>
  <object id="potato_chips" name="potato chips" color="yellow" shape="cuboid" category="snack" x="0.5" y="1.7" z="0.85" size_x="0.15" size_y="0.08" size_z="0.2" on="table_position_6"/>
  <object id="cookie_box" name="box of cookies" color="blue" shape="cuboid" category="snack" x="0.8" y="0.7" z="0.78" size_x="0.12" size_y="0.08" size_z="0.06" on="table_position_7"/>
  <object id="coke" name="coke" color="red" shape="cylinder" category="drink" x="3.6" y="-1.6" z="1.11" size_x="0.066" size_y="0.066" size_z="0.12" on="bar_position_1"/>
  <object id="water" name="water" color="blue" shape="cylinder" category="drink" x="3.6" y="-1.3" z="1.175" size_x="0.07" size_y="0.07" size_z="0.25" on="bar_position_2"/>
  <object id="tea" name="tea" color="green" shape="cylinder" category="drink" x="3.6" y="-1" z="1.16" size_x="0.07" size_y="0.07" size_z="0.22" on="bar_position_3"/>
  <object id="milk" name="milk" color="white" shape="cuboid" category="drink" x="3.6" y="-0.7" z="1.15" size_x="0.07" size_y="0.07" size_z="0.2" on="bar_position_4"/>
  <object id="juice" name="juice" color="orange" shape="cylinder" category="drink" x="5.9" y="1.5" z="1.025" size_x="0.08" size_y="0.08" size_z="0.25" on="fridge_position_1"/>
  <object id="box" name="box" color="brown" shape="cuboid" category="obstacle" x="3.6" y="-0.4" z="1.2" size_x="0.12" size_y="0.2" size_z="0.3" on="bar_position_5"/>
  <object id="object_1" name="block" color="red" shape="cube" category="cargo" x="-2.2" y="-1.6" z="0.425" size_x="0.05" size_y="0.05" size_z="0.05" on="position_11"/>
  <object id="object_2" name="block" color="green" shape="cube" category="cargo" x="-2.2" y="-1.4" z="0.425" size_x="0.05" size_y="0.05" size_z="0.05" on="position_12"/>
  <object id="object_3" name="block" color="blue" shape="cube" category="cargo" x="-2.2" y="-1.6" z="0.825" size_x="0.05" size_y="0.05" size_z="0.05" on="position_21"/>
  <object id="object_4" name="block" color="yellow" shape="cube" category="cargo" x="-2.2" y="-1.2" z="0.825" size_x="0.05" size_y="0.05" size_z="0.05" on="position_23"/>
  <object id="object_5" name="block" color="red" shape="cube" category="cargo" x="-2.2" y="-1.4" z="1.225" size_x="0.05" size_y="0.05" size_z="0.05" on="position_32"/>
  <object id="object_6" name="block" color="blue" shape="cube" category="cargo" x="-2.2" y="-0.8" z="1.225" size_x="0.05" size_y="0.05" size_z="0.05" on="position_35"/>
</semantic_map>
