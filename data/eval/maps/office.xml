<?xml version="1.0" encoding="UTF-8"?>
<!-- Small office: open-plan area with two desks, printer table and a stationery cupboard;
     a meeting room and a kitchenette. -->
<semantic_map version="1" scene="office" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0" y="0" z="0" at="open_office"/>
  <location id="open_office" name="open office" kind="room" x="0" y="0" z="0"/>
  <location id="meeting_room" name="meeting room" kind="room" x="0" y="4.5" z="0"/>
  <location id="kitchenette" name="kitchenette" kind="room" x="4.5" y="0" z="0"/>
  <location id="desk_window" name="desk by the window" kind="furniture" parent="open_office" x="-1.2" y="1.0" z="0"/>
  <location id="desk_door" name="desk by the door" kind="furniture" parent="open_office" x="1.2" y="1.0" z="0"/>
  <location id="printer_table" name="printer table" kind="furniture" parent="open_office" x="1.4" y="-1.4" z="0"/>
  <location id="stationery_cupboard" name="stationery cupboard" kind="container" parent="open_office"
            x="-1.5" y="-1.4" z="0" open="false"/>
  <location id="meeting_table" name="meeting table" kind="furniture" parent="meeting_room" x="0" y="4.5" z="0"/>
  <location id="kitchenette_counter" name="kitchenette counter" kind="furniture" parent="kitchenette" x="4.5" y="1.5" z="0"/>
  <object id="stapler" name="stapler" color="black" shape="cuboid"
          x="-1.45" y="1.1" z="0.77" size_x="0.04" size_y="0.15" size_z="0.06" on="desk_window"/>
  <object id="notebook" name="notebook" color="red" shape="cuboid"
          x="-1.2" y="1.1" z="0.75" size_x="0.15" size_y="0.20" size_z="0.02" on="desk_window"/>
  <object id="coffee_mug" name="coffee mug" color="blue" shape="cylinder" category="dish"
          x="1.0" y="1.1" z="0.79" size_x="0.08" size_y="0.08" size_z="0.10" on="desk_door"/>
  <object id="headphones" name="headphones" color="grey" shape="cuboid"
          x="1.35" y="1.1" z="0.78" size_x="0.18" size_y="0.16" size_z="0.08" on="desk_door"/>
  <object id="sticky_notes" name="pad of sticky notes" color="yellow" shape="cuboid"
          x="-1.6" y="-1.3" z="0.515" size_x="0.08" size_y="0.08" size_z="0.03" on="stationery_cupboard"/>
  <object id="box_of_pens" name="box of pens" color="blue" shape="cuboid"
          x="-1.4" y="-1.5" z="0.515" size_x="0.16" size_y="0.06" size_z="0.03" on="stationery_cupboard"/>
  <object id="envelope" name="envelope" color="white" shape="cuboid"
          x="1.4" y="-1.4" z="0.755" size_x="0.20" size_y="0.11" size_z="0.01" on="printer_table"/>
  <object id="water_bottle" name="water bottle" color="green" shape="cylinder" category="drink"
          x="0.25" y="4.6" z="0.85" size_x="0.07" size_y="0.07" size_z="0.20" on="meeting_table"/>
  <object id="coffee_tin" name="tin of coffee" color="brown" shape="cylinder" category="food"
          x="4.5" y="1.5" z="0.97" size_x="0.10" size_y="0.10" size_z="0.14" on="kitchenette_counter"/>
</semantic_map>
