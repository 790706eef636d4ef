<?xml version="1.0" encoding="UTF-8"?>
<!-- A flat for a mobile manipulator, written by hand: positions only, no slots, no sizes. -->
<semantic_map version="1" scene="my_flat" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0" y="0" z="0" at="living_room"/>
  <location id="living_room" name="living room" kind="room" x="0" y="0" z="0"/>
  <location id="kitchen" name="kitchen" kind="room" x="4.5" y="0" z="0"/>
  <location id="desk" name="desk" kind="furniture" parent="living_room" x="-1.5" y="1.2" z="0"/>
  <location id="coffee_table" name="coffee table" kind="furniture" parent="living_room" x="0.8" y="-1.0" z="0"/>
  <location id="sofa" name="sofa" kind="furniture" parent="living_room" x="0.8" y="-1.8" z="0"/>
  <location id="bookcase" name="bookcase" kind="furniture" parent="living_room" x="-1.8" y="-1.2" z="0"/>
  <location id="top_shelf" name="top shelf" kind="layer" parent="bookcase" x="-1.8" y="-1.2" z="1.2"/>
  <location id="bottom_shelf" name="bottom shelf" kind="layer" parent="bookcase" x="-1.8" y="-1.2" z="0.4"/>
  <location id="counter" name="kitchen counter" kind="furniture" parent="kitchen" x="4.0" y="1.5" z="0"/>
  <location id="fridge" name="fridge" kind="container" parent="kitchen" x="5.2" y="1.5" z="0" open="false"/>
  <object id="mug" name="mug" color="white" shape="cylinder" category="dish"
          x="0.8" y="-1.0" z="0.8" size_x="0.08" size_y="0.08" size_z="0.1" on="coffee_table"/>
  <object id="remote" name="remote control" color="black" shape="cuboid"
          x="0.6" y="-1.1" z="0.765" size_x="0.05" size_y="0.15" size_z="0.03" on="coffee_table"/>
  <object id="novel" name="book" color="red" shape="cuboid" category="book"
          x="-1.8" y="-1.3" z="0.5" size_x="0.15" size_y="0.04" size_z="0.2" on="bottom_shelf"/>
  <object id="juice" name="orange juice" color="orange" shape="cuboid" category="drink"
          x="5.2" y="1.5" z="0.6" size_x="0.07" size_y="0.07" size_z="0.25" on="fridge"/>
  <object id="apple" name="apple" color="green" shape="sphere" category="fruit"
          x="4.0" y="1.5" z="0.94" size_x="0.08" size_y="0.08" size_z="0.08" on="counter"/>
</semantic_map>
