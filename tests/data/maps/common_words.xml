<?xml version="1.0" encoding="UTF-8"?>
<!-- Objects named with common words (can, cup, glass, light, orange, box) and with words the
     offline step writer also reads as politeness (the robot, the toy robot, the thank you card): its tests
     (tests/reasoning_test.cpp) must find them by name. -->
<semantic_map version="1" scene="common_words" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0" y="-0.5" z="0" at="kitchen"/>
  <location id="kitchen" name="kitchen" kind="room" x="0" y="0" z="0" size_x="4" size_y="4" size_z="2.6"/>
  <location id="living_room" name="living room" kind="room" x="4.5" y="0" z="0" size_x="4" size_y="4" size_z="2.6"/>
  <location id="counter" name="counter" kind="furniture" parent="kitchen" x="-1" y="1.5" z="0" size_x="1" size_y="0.6" size_z="0.9"/>
  <location id="fridge" name="fridge" kind="container" parent="kitchen" x="1.3" y="1.5" z="0" size_x="0.7" size_y="0.7" size_z="1.8" open="false"/>
  <location id="table" name="table" kind="furniture" parent="living_room" x="4.5" y="1" z="0" size_x="1.2" size_y="0.8" size_z="0.75"/>
  <location id="desk" name="desk" kind="furniture" parent="living_room" x="4.5" y="-1.5" z="0" size_x="1.2" size_y="0.6" size_z="0.75"/>
  <location id="sideboard" name="sideboard" kind="furniture" parent="living_room" x="6" y="1.5" z="0" size_x="0.8" size_y="0.4" size_z="0.8"/>
  <location id="lamp_spot" name="lamp spot" kind="slot" parent="sideboard" x="6" y="1.5" z="0.8" size_x="0.2" size_y="0.2" size_z="0.4"/>
  <object id="can" name="can" color="red" shape="cylinder" category="drink" x="-1.35" y="1.5" z="0.96" size_x="0.066" size_y="0.066" size_z="0.12" on="counter"/>
  <object id="soda_can" name="soda can" color="silver" shape="cylinder" category="drink" x="-1.15" y="1.5" z="0.96" size_x="0.066" size_y="0.066" size_z="0.12" on="counter"/>
  <object id="cup" name="cup" color="white" shape="cylinder" category="dish" x="-0.95" y="1.5" z="0.95" size_x="0.08" size_y="0.08" size_z="0.1" on="counter"/>
  <object id="glass" name="glass" color="clear" shape="cylinder" category="dish" x="-0.75" y="1.5" z="0.96" size_x="0.07" size_y="0.07" size_z="0.12" on="counter"/>
  <object id="orange" name="orange" color="orange" shape="sphere" category="fruit" x="-0.6" y="1.5" z="0.94" size_x="0.08" size_y="0.08" size_z="0.08" on="counter"/>
  <object id="orange_juice" name="orange juice" color="orange" shape="cylinder" category="drink" x="1.3" y="1.5" z="1" size_x="0.08" size_y="0.08" size_z="0.25" on="fridge"/>
  <object id="light" name="light" color="white" shape="cylinder" category="lamp" x="4.1" y="1" z="0.85" size_x="0.12" size_y="0.12" size_z="0.2" on="table"/>
  <object id="box" name="box" color="brown" shape="cuboid" category="storage" x="4.4" y="1" z="0.8" size_x="0.2" size_y="0.15" size_z="0.1" on="table"/>
  <object id="toy_robot" name="toy robot" color="grey" shape="cuboid" category="toy" x="4.7" y="1" z="0.825" size_x="0.1" size_y="0.08" size_z="0.15" on="table"/>
  <object id="vacuum" name="robot" color="black" shape="cylinder" category="appliance" x="3.5" y="-0.5" z="0.04" size_x="0.2" size_y="0.2" size_z="0.08" on="living_room"/>
  <object id="card" name="thank you card" color="yellow" shape="cuboid" category="paper" x="4.9" y="1" z="0.76" size_x="0.15" size_y="0.1" size_z="0.02" on="table"/>
</semantic_map>
