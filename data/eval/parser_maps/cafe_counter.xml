<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="cafe_counter" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0.5" y="0.2" z="0" at="counter_area"/>

  <!-- rooms -->
  <location id="counter_area" name="counter area" kind="room" x="0" y="0" z="0" size_x="6" size_y="4" size_z="3"/>
  <location id="seating_area" name="seating area" kind="room" x="6" y="0" z="0" size_x="6" size_y="6" size_z="3"/>
  <location id="storage_room" name="storage room" kind="room" x="-4.5" y="0" z="0" size_x="3" size_y="4" size_z="3"/>

  <!-- counter area -->
  <location id="counter" name="counter" kind="furniture" parent="counter_area" x="0" y="1.5" z="0" size_x="2.0" size_y="0.6" size_z="0.95"/>
  <location id="espresso_machine" name="espresso machine" kind="furniture" parent="counter_area" x="-1.6" y="1.6" z="0" size_x="0.8" size_y="0.6" size_z="1.4"/>
  <location id="drip_tray" name="drip tray" kind="surface" parent="espresso_machine" x="-1.6" y="1.45" z="1.0" size_x="0.6" size_y="0.2" size_z="0.2"/>
  <location id="drip_1" name="position 1 of the drip tray" kind="slot" parent="drip_tray" x="-1.75" y="1.45" z="1.0" size_x="0.15" size_y="0.15" size_z="0.15"/>
  <location id="drip_2" name="position 2 of the drip tray" kind="slot" parent="drip_tray" x="-1.45" y="1.45" z="1.0" size_x="0.15" size_y="0.15" size_z="0.15"/>
  <location id="cup_warmer" name="cup warmer" kind="surface" parent="espresso_machine" x="-1.6" y="1.6" z="1.4" size_x="0.6" size_y="0.4" size_z="0.3"/>
  <location id="pickup_counter" name="pickup counter" kind="furniture" parent="counter_area" x="1.8" y="-1.2" z="0" size_x="1.0" size_y="0.5" size_z="1.0"/>
  <location id="pickup_1" name="position 1 of the pickup counter" kind="slot" parent="pickup_counter" x="1.45" y="-1.2" z="1.0" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="pickup_2" name="position 2 of the pickup counter" kind="slot" parent="pickup_counter" x="1.7" y="-1.2" z="1.0" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="pickup_3" name="position 3 of the pickup counter" kind="slot" parent="pickup_counter" x="1.95" y="-1.2" z="1.0" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="pickup_4" name="position 4 of the pickup counter" kind="slot" parent="pickup_counter" x="2.2" y="-1.2" z="1.0" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="display_case" name="display case" kind="container" parent="counter_area" x="-0.5" y="-1.4" z="0" size_x="1.0" size_y="0.6" size_z="1.2" open="false"/>
  <location id="case_slot_1" name="slot 1 of the display case" kind="slot" parent="display_case" x="-0.75" y="-1.4" z="0.4" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="case_slot_2" name="slot 2 of the display case" kind="slot" parent="display_case" x="-0.25" y="-1.4" z="0.4" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="case_slot_3" name="slot 3 of the display case" kind="slot" parent="display_case" x="-0.75" y="-1.4" z="0.8" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="case_slot_4" name="slot 4 of the display case" kind="slot" parent="display_case" x="-0.25" y="-1.4" z="0.8" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="milk_fridge" name="milk fridge" kind="container" parent="counter_area" x="-2.4" y="-1.4" z="0" size_x="0.6" size_y="0.6" size_z="0.9" open="false"/>

  <!-- seating area -->
  <location id="table_1" name="table 1" kind="furniture" parent="seating_area" x="5" y="1.5" z="0" size_x="0.8" size_y="0.8" size_z="0.75"/>
  <location id="t1_pos_1" name="position 1 of table 1" kind="slot" parent="table_1" x="4.8" y="1.5" z="0.75" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="t1_pos_2" name="position 2 of table 1" kind="slot" parent="table_1" x="5.2" y="1.5" z="0.75" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="table_2" name="table 2" kind="furniture" parent="seating_area" x="7" y="1.5" z="0" size_x="0.8" size_y="0.8" size_z="0.75"/>
  <location id="t2_pos_1" name="position 1 of table 2" kind="slot" parent="table_2" x="6.8" y="1.5" z="0.75" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="t2_pos_2" name="position 2 of table 2" kind="slot" parent="table_2" x="7.2" y="1.5" z="0.75" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="table_3" name="table 3" kind="furniture" parent="seating_area" x="6" y="-1.5" z="0" size_x="1.2" size_y="0.8" size_z="0.75"/>
  <location id="condiment_station" name="condiment station" kind="furniture" parent="seating_area" x="8.5" y="-1.5" z="0" size_x="0.6" size_y="0.5" size_z="0.9"/>
  <location id="dish_cart" name="dish cart" kind="furniture" parent="seating_area" x="4" y="-2.5" z="0" size_x="0.6" size_y="0.4" size_z="0.9"/>

  <!-- storage room -->
  <location id="storage_shelf" name="storage shelf" kind="furniture" parent="storage_room" x="-5.5" y="0" z="0" size_x="0.4" size_y="1.2" size_z="1.6"/>
  <location id="storage_layer_1" name="layer 1 of the storage shelf" kind="layer" parent="storage_shelf" x="-5.5" y="0" z="0.5" size_x="0.4" size_y="1.2" size_z="0.5"/>
  <location id="storage_layer_2" name="layer 2 of the storage shelf" kind="layer" parent="storage_shelf" x="-5.5" y="0" z="1.1" size_x="0.4" size_y="1.2" size_z="0.45"/>
  <location id="cupboard" name="cupboard" kind="container" parent="storage_room" x="-3.8" y="1.5" z="0" size_x="0.8" size_y="0.5" size_z="1.0" open="false"/>
  <location id="sink" name="sink" kind="furniture" parent="storage_room" x="-3.8" y="-1.5" z="0" size_x="0.6" size_y="0.5" size_z="0.9"/>

  <!-- objects: counter area -->
  <object id="object_1" name="cup" color="white" shape="cylinder" category="dish" x="-1.75" y="1.6" z="1.45" size_x="0.08" size_y="0.08" size_z="0.1" on="cup_warmer"/>
  <object id="object_2" name="cup" color="red" shape="cylinder" category="dish" x="-1.45" y="1.6" z="1.45" size_x="0.08" size_y="0.08" size_z="0.1" on="cup_warmer"/>
  <object id="object_3" name="espresso cup" color="black" shape="cylinder" category="dish" x="-1.75" y="1.45" z="1.03" size_x="0.06" size_y="0.06" size_z="0.06" on="drip_1"/>
  <object id="object_4" name="milk jug" color="silver" shape="cylinder" category="tool" x="-0.6" y="1.5" z="1.03" size_x="0.1" size_y="0.1" size_z="0.16" on="counter"/>
  <object id="object_5" name="press" color="black" shape="cylinder" category="tool" x="0" y="1.5" z="1.05" size_x="0.1" size_y="0.1" size_z="0.2" on="counter"/>
  <object id="object_6" name="open sign" color="red" shape="cuboid" category="sign" x="0.6" y="1.6" z="1.05" size_x="0.25" size_y="0.02" size_z="0.2" on="counter"/>
  <object id="object_7" name="counter bell" color="gold" shape="cylinder" category="tool" x="1.7" y="-1.2" z="1.03" size_x="0.08" size_y="0.08" size_z="0.06" on="pickup_2"/>
  <object id="object_8" name="tip jar" color="clear" shape="cylinder" category="container" x="1.45" y="-1.2" z="1.075" size_x="0.1" size_y="0.1" size_z="0.15" on="pickup_1"/>
  <object id="object_9" name="croissant" color="yellow" shape="cuboid" category="food" x="-0.75" y="-1.4" z="0.43" size_x="0.15" size_y="0.08" size_z="0.06" on="case_slot_1"/>
  <object id="object_10" name="muffin" color="blue" shape="cylinder" category="food" x="-0.25" y="-1.4" z="0.44" size_x="0.08" size_y="0.08" size_z="0.08" on="case_slot_2"/>
  <object id="object_11" name="muffin" color="brown" shape="cylinder" category="food" x="-0.75" y="-1.4" z="0.84" size_x="0.08" size_y="0.08" size_z="0.08" on="case_slot_3"/>
  <object id="object_12" name="milk" color="white" shape="cuboid" category="drink" x="-2.5" y="-1.4" z="0.1" size_x="0.07" size_y="0.07" size_z="0.2" on="milk_fridge"/>
  <object id="object_13" name="oat milk" color="beige" shape="cuboid" category="drink" x="-2.3" y="-1.4" z="0.1" size_x="0.07" size_y="0.07" size_z="0.2" on="milk_fridge"/>

  <!-- objects: seating area -->
  <object id="object_14" name="mug" color="blue" shape="cylinder" category="dish" x="4.8" y="1.5" z="0.8" size_x="0.09" size_y="0.09" size_z="0.1" on="t1_pos_1"/>
  <object id="object_15" name="mug" color="green" shape="cylinder" category="dish" x="5.8" y="-1.5" z="0.8" size_x="0.09" size_y="0.09" size_z="0.1" on="table_3"/>
  <object id="object_16" name="place mat" color="green" shape="cuboid" category="tableware" x="6.8" y="1.5" z="0.755" size_x="0.28" size_y="0.28" size_z="0.01" on="t2_pos_1"/>
  <object id="object_17" name="menu" color="white" shape="cuboid" category="paper" x="7.2" y="1.5" z="0.76" size_x="0.2" size_y="0.28" size_z="0.02" on="t2_pos_2"/>
  <object id="object_18" name="tray" color="black" shape="cuboid" category="tableware" x="6.3" y="-1.5" z="0.76" size_x="0.4" size_y="0.3" size_z="0.02" on="table_3"/>
  <object id="object_19" name="sugar jar" color="white" shape="cylinder" category="condiment" x="8.4" y="-1.5" z="0.96" size_x="0.08" size_y="0.08" size_z="0.12" on="condiment_station"/>
  <object id="object_20" name="stack of napkins" color="white" shape="cuboid" category="paper" x="8.65" y="-1.5" z="0.94" size_x="0.15" size_y="0.15" size_z="0.08" on="condiment_station"/>
  <object id="object_21" name="plate" color="white" shape="cylinder" category="dish" x="4" y="-2.5" z="0.91" size_x="0.25" size_y="0.25" size_z="0.02" on="dish_cart"/>

  <!-- objects: storage room -->
  <object id="object_22" name="scoop" color="silver" shape="cuboid" category="tool" x="-5.5" y="-0.3" z="0.52" size_x="0.15" size_y="0.05" size_z="0.04" on="storage_layer_1"/>
  <object id="object_23" name="bag of coffee beans" color="brown" shape="cuboid" category="supply" x="-5.5" y="0.2" z="1.22" size_x="0.15" size_y="0.1" size_z="0.24" on="storage_layer_2"/>
  <object id="object_24" name="box of straws" color="yellow" shape="cuboid" category="supply" x="-3.8" y="1.5" z="0.1" size_x="0.2" size_y="0.1" size_z="0.2" on="cupboard"/>
</semantic_map>
