<?xml version="1.0" encoding="UTF-8"?>
<!-- Our flat: living room and kitchen. The fridge stands right next to the kitchen counter. -->
<semantic_map version="1" scene="flat" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0" y="0" z="0" at="living_room"/>
  <location id="living_room" name="living room" kind="room" x="0" y="0" z="0"/>
  <location id="kitchen" name="kitchen" kind="room" x="4.5" y="0" z="0"/>
  <location id="sofa" name="sofa" kind="furniture" parent="living_room" x="0.5" y="-1.6" z="0"/>
  <location id="coffee_table" name="coffee table" kind="furniture" parent="living_room" x="0.5" y="-0.7" z="0"/>
  <location id="tv_stand" name="tv stand" kind="furniture" parent="living_room" x="0.5" y="1.7" z="0"/>
  <location id="bookcase" name="bookcase" kind="furniture" parent="living_room" x="-1.5" y="0.3" z="0"/>
  <location id="bottom_shelf" name="bottom shelf" kind="layer" parent="bookcase" x="-1.5" y="0.3" z="0.5"/>
  <location id="top_shelf" name="top shelf" kind="layer" parent="bookcase" x="-1.5" y="0.3" z="1.2"/>
  <location id="kitchen_counter" name="kitchen counter" kind="furniture" parent="kitchen" x="4.2" y="1.6" z="0"/>
  <location id="fridge" name="fridge" kind="container" parent="kitchen" x="5.1" y="1.6" z="0" open="false"/>
  <location id="dining_table" name="dining table" kind="furniture" parent="kitchen" x="4.5" y="-1.0" z="0"/>
  <object id="mug" name="mug" color="white" shape="cylinder" category="dish"
          x="0.4" y="-0.7" z="0.50" size_x="0.08" size_y="0.08" size_z="0.10" on="coffee_table"/>
  <object id="remote" name="tv remote" color="black" shape="cuboid"
          x="0.3" y="-1.6" z="0.465" size_x="0.05" size_y="0.15" size_z="0.03" on="sofa"/>
  <object id="game_controller" name="game controller" color="black" shape="cuboid"
          x="0.6" y="1.7" z="0.53" size_x="0.15" size_y="0.10" size_z="0.06" on="tv_stand"/>
  <object id="paperback" name="paperback book" color="blue" shape="cuboid" category="book"
          x="-1.75" y="0.3" z="0.60" size_x="0.04" size_y="0.15" size_z="0.20" on="bottom_shelf"/>
  <object id="photo_frame" name="photo frame" color="brown" shape="cuboid"
          x="-1.75" y="0.3" z="1.29" size_x="0.12" size_y="0.03" size_z="0.18" on="top_shelf"/>
  <object id="milk" name="carton of milk" color="white" shape="cuboid" category="drink"
          x="5.0" y="1.5" z="0.40" size_x="0.07" size_y="0.07" size_z="0.20" on="fridge"/>
  <object id="yogurt" name="cup of yogurt" color="pink" shape="cylinder" category="food"
          x="5.2" y="1.7" z="0.34" size_x="0.07" size_y="0.07" size_z="0.08" on="fridge"/>
  <object id="apple" name="apple" color="red" shape="sphere" category="fruit"
          x="3.92" y="1.75" z="0.94" size_x="0.08" size_y="0.08" size_z="0.08" on="kitchen_counter"/>
  <object id="tea_box" name="box of tea" color="green" shape="cuboid" category="food"
          x="4.18" y="1.75" z="0.95" size_x="0.15" size_y="0.08" size_z="0.10" on="kitchen_counter"/>
</semantic_map>
