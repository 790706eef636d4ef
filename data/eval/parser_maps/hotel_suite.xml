<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="hotel_suite" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0" y="-0.5" z="0" at="bedroom"/>

  <!-- rooms -->
  <location id="bedroom" name="bedroom" kind="room" x="0" y="0" z="0" size_x="5" size_y="5" size_z="2.6"/>
  <location id="bathroom" name="bathroom" kind="room" x="4.5" y="0" z="0" size_x="4" size_y="5" size_z="2.6"/>
  <location id="kitchenette" name="kitchenette" kind="room" x="0" y="4.5" z="0" size_x="5" size_y="4" size_z="2.6"/>

  <!-- bedroom -->
  <location id="bed" name="bed" kind="furniture" parent="bedroom" x="-1.2" y="-1.0" z="0" size_x="2.0" size_y="1.6" size_z="0.55"/>
  <location id="nightstand" name="nightstand" kind="furniture" parent="bedroom" x="0.4" y="-2.0" z="0" size_x="0.45" size_y="0.4" size_z="0.55"/>
  <location id="desk" name="desk" kind="furniture" parent="bedroom" x="1.8" y="1.6" z="0" size_x="1.2" size_y="0.6" size_z="0.75"/>
  <location id="desk_top" name="top of the desk" kind="surface" parent="desk" x="1.8" y="1.6" z="0.75" size_x="1.2" size_y="0.6" size_z="0.5"/>
  <location id="coffee_table" name="coffee table" kind="furniture" parent="bedroom" x="0.3" y="1.0" z="0" size_x="0.8" size_y="0.5" size_z="0.45"/>
  <location id="bookshelf" name="bookshelf" kind="furniture" parent="bedroom" x="-2.2" y="1.2" z="0" size_x="0.35" size_y="1.0" size_z="1.4"/>
  <location id="upper_shelf" name="upper shelf" kind="layer" parent="bookshelf" x="-2.2" y="1.2" z="1.0" size_x="0.35" size_y="1.0" size_z="0.35"/>
  <location id="upper_shelf_1" name="position 1 of the upper shelf" kind="slot" parent="upper_shelf" x="-2.2" y="0.9" z="1.0" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="upper_shelf_2" name="position 2 of the upper shelf" kind="slot" parent="upper_shelf" x="-2.2" y="1.2" z="1.0" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="upper_shelf_3" name="position 3 of the upper shelf" kind="slot" parent="upper_shelf" x="-2.2" y="1.5" z="1.0" size_x="0.25" size_y="0.25" size_z="0.3"/>
  <location id="lower_shelf" name="lower shelf" kind="layer" parent="bookshelf" x="-2.2" y="1.2" z="0.4" size_x="0.35" size_y="1.0" size_z="0.5"/>
  <location id="lower_shelf_1" name="position 1 of the lower shelf" kind="slot" parent="lower_shelf" x="-2.2" y="0.9" z="0.4" size_x="0.25" size_y="0.25" size_z="0.45"/>
  <location id="lower_shelf_2" name="position 2 of the lower shelf" kind="slot" parent="lower_shelf" x="-2.2" y="1.2" z="0.4" size_x="0.25" size_y="0.25" size_z="0.45"/>
  <location id="lower_shelf_3" name="position 3 of the lower shelf" kind="slot" parent="lower_shelf" x="-2.2" y="1.5" z="0.4" size_x="0.25" size_y="0.25" size_z="0.45"/>
  <location id="wardrobe" name="wardrobe" kind="container" parent="bedroom" x="2.0" y="-1.8" z="0" size_x="0.6" size_y="0.6" size_z="2.0" open="false"/>
  <location id="wardrobe_position_1" name="position 1 of the wardrobe" kind="slot" parent="wardrobe" x="2.0" y="-1.8" z="0.2" size_x="0.5" size_y="0.5" size_z="0.4"/>
  <location id="wardrobe_position_2" name="position 2 of the wardrobe" kind="slot" parent="wardrobe" x="2.0" y="-1.8" z="0.9" size_x="0.5" size_y="0.5" size_z="0.4"/>
  <location id="wardrobe_position_3" name="position 3 of the wardrobe" kind="slot" parent="wardrobe" x="2.0" y="-1.8" z="1.5" size_x="0.5" size_y="0.5" size_z="0.4"/>

  <!-- bathroom -->
  <location id="vanity" name="vanity" kind="furniture" parent="bathroom" x="4.0" y="2.0" z="0" size_x="1.0" size_y="0.5" size_z="0.85"/>
  <location id="vanity_top" name="top of the vanity" kind="surface" parent="vanity" x="4.0" y="2.0" z="0.85" size_x="1.0" size_y="0.5" size_z="0.4"/>
  <location id="towel_rack" name="towel rack" kind="furniture" parent="bathroom" x="5.9" y="-1.0" z="0" size_x="0.5" size_y="0.8" size_z="1.1"/>
  <location id="mirror_cabinet" name="mirror cabinet" kind="container" parent="bathroom" x="5.8" y="2.2" z="1.2" size_x="0.6" size_y="0.25" size_z="0.6" open="false"/>

  <!-- kitchenette -->
  <location id="counter" name="counter" kind="furniture" parent="kitchenette" x="-1.0" y="6.0" z="0" size_x="1.6" size_y="0.6" size_z="0.9"/>
  <location id="counter_position_1" name="position 1 of the counter" kind="slot" parent="counter" x="-1.6" y="6.0" z="0.9" size_x="0.3" size_y="0.4" size_z="0.35"/>
  <location id="counter_position_2" name="position 2 of the counter" kind="slot" parent="counter" x="-1.2" y="6.0" z="0.9" size_x="0.3" size_y="0.4" size_z="0.35"/>
  <location id="counter_position_3" name="position 3 of the counter" kind="slot" parent="counter" x="-0.8" y="6.0" z="0.9" size_x="0.3" size_y="0.4" size_z="0.35"/>
  <location id="counter_position_4" name="position 4 of the counter" kind="slot" parent="counter" x="-0.4" y="6.0" z="0.9" size_x="0.3" size_y="0.4" size_z="0.35"/>
  <location id="minibar" name="minibar" kind="container" parent="kitchenette" x="1.2" y="6.0" z="0" size_x="0.5" size_y="0.5" size_z="0.85" open="false"/>
  <location id="minibar_position_1" name="position 1 of the minibar" kind="slot" parent="minibar" x="1.1" y="6.0" z="0.1" size_x="0.2" size_y="0.4" size_z="0.3"/>
  <location id="minibar_position_2" name="position 2 of the minibar" kind="slot" parent="minibar" x="1.3" y="6.0" z="0.1" size_x="0.2" size_y="0.4" size_z="0.3"/>
  <location id="minibar_position_3" name="position 3 of the minibar" kind="slot" parent="minibar" x="1.2" y="6.0" z="0.5" size_x="0.2" size_y="0.4" size_z="0.3"/>
  <location id="side_table" name="side table" kind="furniture" parent="kitchenette" x="2.0" y="5.0" z="0" size_x="0.5" size_y="0.5" size_z="0.7"/>

  <!-- objects: bedroom -->
  <object id="pillow_white" name="pillow" color="white" shape="cuboid" category="bedding" x="-2.0" y="-1.4" z="0.61" size_x="0.35" size_y="0.6" size_z="0.12" on="bed"/>
  <object id="pillow_grey" name="pillow" color="grey" shape="cuboid" category="bedding" x="-2.0" y="-0.6" z="0.61" size_x="0.35" size_y="0.6" size_z="0.12" on="bed"/>
  <object id="watch" name="watch" color="silver" shape="cuboid" category="valuable" x="0.3" y="-2.0" z="0.56" size_x="0.05" size_y="0.05" size_z="0.02" on="nightstand"/>
  <object id="remote_control" name="remote control" color="black" shape="cuboid" x="0.5" y="-2.0" z="0.565" size_x="0.05" size_y="0.18" size_z="0.03" on="nightstand"/>
  <object id="desk_lamp" name="desk lamp" color="black" shape="cylinder" x="1.35" y="1.75" z="0.95" size_x="0.15" size_y="0.15" size_z="0.4" on="desk_top"/>
  <object id="key_card" name="room key card" color="white" shape="cuboid" category="valuable" x="1.8" y="1.5" z="0.752" size_x="0.085" size_y="0.054" size_z="0.004" on="desk_top"/>
  <object id="fan" name="fan" color="white" shape="cuboid" category="appliance" x="2.2" y="1.7" z="0.9" size_x="0.2" size_y="0.15" size_z="0.3" on="desk_top"/>
  <object id="phone_charger" name="phone charger" color="white" shape="cuboid" x="-2.2" y="0.9" z="1.02" size_x="0.06" size_y="0.06" size_z="0.04" on="upper_shelf_1"/>
  <object id="guest_book" name="guest book" color="green" shape="cuboid" category="book" x="-2.2" y="1.2" z="0.415" size_x="0.22" size_y="0.16" size_z="0.03" on="lower_shelf_2"/>
  <object id="iron" name="iron" color="blue" shape="cuboid" category="appliance" x="2.0" y="-1.8" z="0.27" size_x="0.25" size_y="0.12" size_z="0.14" on="wardrobe_position_1"/>
  <object id="blanket" name="spare blanket" color="beige" shape="cuboid" category="bedding" x="2.0" y="-1.8" z="0.975" size_x="0.4" size_y="0.3" size_z="0.15" on="wardrobe_position_2"/>
  <object id="vase" name="vase" color="blue" shape="cylinder" category="decor" x="0.1" y="1.0" z="0.575" size_x="0.1" size_y="0.1" size_z="0.25" on="coffee_table"/>
  <object id="menu" name="room service menu" color="red" shape="cuboid" x="0.5" y="1.0" z="0.455" size_x="0.2" size_y="0.3" size_z="0.01" on="coffee_table"/>

  <!-- objects: bathroom -->
  <object id="soap" name="soap" color="white" shape="cuboid" category="toiletry" x="3.8" y="2.0" z="0.875" size_x="0.09" size_y="0.06" size_z="0.05" on="vanity_top"/>
  <object id="glass" name="glass" color="clear" shape="cylinder" category="dish" x="4.2" y="2.0" z="0.9" size_x="0.07" size_y="0.07" size_z="0.1" on="vanity_top"/>
  <object id="towel_white" name="towel" color="white" shape="cuboid" category="linen" x="5.9" y="-1.2" z="1.13" size_x="0.3" size_y="0.3" size_z="0.06" on="towel_rack"/>
  <object id="towel_blue" name="towel" color="blue" shape="cuboid" category="linen" x="5.9" y="-0.8" z="1.13" size_x="0.3" size_y="0.3" size_z="0.06" on="towel_rack"/>
  <object id="hair_dryer" name="hair dryer" color="black" shape="cuboid" category="appliance" x="5.8" y="2.2" z="1.3" size_x="0.2" size_y="0.1" size_z="0.2" on="mirror_cabinet"/>

  <!-- objects: kitchenette -->
  <object id="coffee" name="coffee" color="brown" shape="cuboid" category="food" x="-1.6" y="6.0" z="0.975" size_x="0.12" size_y="0.08" size_z="0.15" on="counter_position_1"/>
  <object id="mug_white" name="mug" color="white" shape="cylinder" category="dish" x="-1.2" y="6.0" z="0.95" size_x="0.09" size_y="0.09" size_z="0.1" on="counter_position_2"/>
  <object id="mug_red" name="mug" color="red" shape="cylinder" category="dish" x="-0.8" y="6.0" z="0.95" size_x="0.09" size_y="0.09" size_z="0.1" on="counter_position_3"/>
  <object id="water_bottle" name="bottle of water" color="blue" shape="cylinder" category="drink" x="1.1" y="6.0" z="0.225" size_x="0.07" size_y="0.07" size_z="0.25" on="minibar_position_1"/>
  <object id="soda" name="can of soda" color="red" shape="cylinder" category="drink" x="1.3" y="6.0" z="0.16" size_x="0.066" size_y="0.066" size_z="0.12" on="minibar_position_2"/>
  <object id="kettle" name="kettle" color="silver" shape="cylinder" category="appliance" x="2.0" y="5.0" z="0.8" size_x="0.2" size_y="0.15" size_z="0.2" on="side_table"/>
</semantic_map>
