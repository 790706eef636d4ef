<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="pet_shop" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0" y="0" z="0" at="sales_floor"/>
  <location id="sales_floor" name="sales floor" kind="room" x="0" y="0" z="0" size_x="6" size_y="5" size_z="2.8"/>
  <location id="checkout_area" name="checkout area" kind="room" x="5" y="0" z="0" size_x="4" size_y="4" size_z="2.8"/>
  <location id="stockroom" name="stockroom" kind="room" x="0" y="5.5" z="0" size_x="6" size_y="4" size_z="2.8"/>
  <location id="aquarium_shelf" name="aquarium shelf" kind="furniture" parent="sales_floor" x="-2.5" y="0" z="0" size_x="0.4" size_y="1.2" size_z="1.6"/>
  <location id="aquarium_upper" name="upper aquarium shelf" kind="layer" parent="aquarium_shelf" x="-2.5" y="0" z="1.0" size_x="0.4" size_y="1.2" size_z="0.5"/>
  <location id="aquarium_slot_1" name="slot 1 of the upper aquarium shelf" kind="slot" parent="aquarium_upper" x="-2.5" y="-0.45" z="1.0" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="aquarium_slot_2" name="slot 2 of the upper aquarium shelf" kind="slot" parent="aquarium_upper" x="-2.5" y="-0.15" z="1.0" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="aquarium_slot_3" name="slot 3 of the upper aquarium shelf" kind="slot" parent="aquarium_upper" x="-2.5" y="0.15" z="1.0" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="aquarium_slot_4" name="slot 4 of the upper aquarium shelf" kind="slot" parent="aquarium_upper" x="-2.5" y="0.45" z="1.0" size_x="0.2" size_y="0.2" size_z="0.3"/>
  <location id="aquarium_lower" name="lower aquarium shelf" kind="layer" parent="aquarium_shelf" x="-2.5" y="0" z="0.4" size_x="0.4" size_y="1.2" size_z="0.5"/>
  <location id="fish_tank" name="fish tank" kind="container" parent="aquarium_lower" x="-2.5" y="0.3" z="0.4" size_x="0.3" size_y="0.5" size_z="0.35"/>
  <location id="food_bins" name="pet food bins" kind="furniture" parent="sales_floor" x="-0.5" y="-2.0" z="0" size_x="1.5" size_y="0.5" size_z="0.7"/>
  <location id="bin_1" name="bin 1" kind="container" parent="food_bins" x="-1.0" y="-2.0" z="0" size_x="0.45" size_y="0.45" size_z="0.7"/>
  <location id="bin_2" name="bin 2" kind="container" parent="food_bins" x="-0.5" y="-2.0" z="0" size_x="0.45" size_y="0.45" size_z="0.7"/>
  <location id="bin_3" name="bin 3" kind="container" parent="food_bins" x="0.0" y="-2.0" z="0" size_x="0.45" size_y="0.45" size_z="0.7"/>
  <location id="display_table" name="display table" kind="furniture" parent="sales_floor" x="0.5" y="1.2" z="0" size_x="1.2" size_y="0.7" size_z="0.75"/>
  <location id="display_top" name="top of the display table" kind="surface" parent="display_table" x="0.5" y="1.2" z="0.75" size_x="1.2" size_y="0.7" size_z="0.4"/>
  <location id="cat_tree" name="cat tree" kind="furniture" parent="sales_floor" x="2.0" y="1.8" z="0" size_x="0.5" size_y="0.5" size_z="1.2"/>
  <location id="cat_tree_top" name="top of the cat tree" kind="surface" parent="cat_tree" x="2.0" y="1.8" z="1.2" size_x="0.5" size_y="0.5" size_z="0.4"/>
  <location id="sale_basket" name="sale basket" kind="container" parent="sales_floor" x="1.8" y="-1.5" z="0" size_x="0.5" size_y="0.4" size_z="0.4"/>
  <location id="checkout_counter" name="checkout counter" kind="furniture" parent="checkout_area" x="5.0" y="1.2" z="0" size_x="1.6" size_y="0.6" size_z="0.9"/>
  <location id="counter_position_1" name="position 1 of the checkout counter" kind="slot" parent="checkout_counter" x="4.4" y="1.2" z="0.9" size_x="0.25" size_y="0.25" size_z="0.35"/>
  <location id="counter_position_2" name="position 2 of the checkout counter" kind="slot" parent="checkout_counter" x="4.8" y="1.2" z="0.9" size_x="0.25" size_y="0.25" size_z="0.35"/>
  <location id="counter_position_3" name="position 3 of the checkout counter" kind="slot" parent="checkout_counter" x="5.2" y="1.2" z="0.9" size_x="0.25" size_y="0.25" size_z="0.35"/>
  <location id="counter_position_4" name="position 4 of the checkout counter" kind="slot" parent="checkout_counter" x="5.6" y="1.2" z="0.9" size_x="0.25" size_y="0.25" size_z="0.35"/>
  <location id="treat_jar" name="treat jar" kind="container" parent="checkout_area" x="6.4" y="1.2" z="0" size_x="0.35" size_y="0.35" size_z="0.9" open="false"/>
  <location id="live_food_fridge" name="live food fridge" kind="container" parent="stockroom" x="2.0" y="6.5" z="0" size_x="0.7" size_y="0.7" size_z="1.8" open="false"/>
  <location id="fridge_upper_rack" name="upper rack of the fridge" kind="slot" parent="live_food_fridge" x="2.0" y="6.5" z="1.2" size_x="0.5" size_y="0.5" size_z="0.35"/>
  <location id="fridge_lower_rack" name="lower rack of the fridge" kind="slot" parent="live_food_fridge" x="2.0" y="6.5" z="0.7" size_x="0.5" size_y="0.5" size_z="0.35"/>
  <location id="supply_cabinet" name="supply cabinet" kind="container" parent="stockroom" x="-2.0" y="6.6" z="0" size_x="0.8" size_y="0.5" size_z="1.6" open="false"/>
  <location id="packing_table" name="packing table" kind="furniture" parent="stockroom" x="0" y="5.0" z="0" size_x="1.2" size_y="0.7" size_z="0.8"/>
  <location id="packing_top" name="top of the packing table" kind="surface" parent="packing_table" x="0" y="5.0" z="0.8" size_x="1.2" size_y="0.7" size_z="0.5"/>
  <object id="red_ball" name="ball" color="red" shape="sphere" category="toy" x="0.2" y="1.0" z="0.785" size_x="0.07" size_y="0.07" size_z="0.07" on="display_top"/>
  <object id="blue_ball" name="ball" color="blue" shape="sphere" category="toy" x="4.8" y="1.2" z="0.935" size_x="0.07" size_y="0.07" size_z="0.07" on="counter_position_2"/>
  <object id="red_leash" name="leash" color="red" shape="cuboid" category="accessory" x="0.5" y="1.0" z="0.77" size_x="0.2" size_y="0.1" size_z="0.04" on="display_top"/>
  <object id="green_leash" name="leash" color="green" shape="cuboid" category="accessory" x="0.8" y="1.0" z="0.77" size_x="0.2" size_y="0.1" size_z="0.04" on="display_top"/>
  <object id="brush" name="brush" color="black" shape="cuboid" category="grooming" x="0.5" y="1.4" z="0.77" size_x="0.18" size_y="0.06" size_z="0.04" on="display_top"/>
  <object id="fish_flakes" name="fish flakes" color="yellow" shape="cylinder" category="fish_food" x="-2.5" y="-0.45" z="1.05" size_x="0.06" size_y="0.06" size_z="0.1" on="aquarium_slot_1"/>
  <object id="tank_heater" name="tank heater" color="black" shape="cylinder" category="aquarium" x="-2.5" y="-0.15" z="1.1" size_x="0.04" size_y="0.04" size_z="0.2" on="aquarium_slot_2"/>
  <object id="water_conditioner" name="water conditioner" color="blue" shape="cylinder" category="aquarium" x="-2.5" y="0.15" z="1.08" size_x="0.07" size_y="0.07" size_z="0.16" on="aquarium_slot_3"/>
  <object id="fish_net" name="fish net" color="green" shape="cuboid" category="aquarium" x="-2.5" y="-0.3" z="0.415" size_x="0.12" size_y="0.25" size_z="0.03" on="aquarium_lower"/>
  <object id="plastic_plant" name="plastic plant" color="green" shape="cylinder" category="aquarium" x="-2.5" y="0.3" z="0.475" size_x="0.06" size_y="0.06" size_z="0.15" on="fish_tank"/>
  <object id="cat_kibble" name="bag of cat kibble" color="purple" shape="cuboid" category="pet_food" x="-1.0" y="-2.0" z="0.2" size_x="0.3" size_y="0.15" size_z="0.4" on="bin_1"/>
  <object id="dog_kibble" name="bag of dog kibble" color="brown" shape="cuboid" category="pet_food" x="-0.5" y="-2.0" z="0.2" size_x="0.3" size_y="0.15" size_z="0.4" on="bin_2"/>
  <object id="bird_seed" name="bird seed" color="yellow" shape="cuboid" category="pet_food" x="0.0" y="-2.0" z="0.15" size_x="0.25" size_y="0.12" size_z="0.3" on="bin_3"/>
  <object id="scoop" name="scoop" color="white" shape="cuboid" category="tool" x="0.0" y="5.2" z="0.83" size_x="0.2" size_y="0.08" size_z="0.06" on="packing_top"/>
  <object id="cat_litter" name="cat litter" color="grey" shape="cuboid" category="supply" x="-0.3" y="4.9" z="0.95" size_x="0.3" size_y="0.2" size_z="0.3" on="packing_top"/>
  <object id="tape" name="tape" color="brown" shape="cylinder" category="supply" x="0.3" y="4.9" z="0.825" size_x="0.1" size_y="0.1" size_z="0.05" on="packing_top"/>
  <object id="chew_bone" name="chew bone" color="white" shape="cuboid" category="toy" x="1.8" y="-1.5" z="0.025" size_x="0.15" size_y="0.05" size_z="0.05" on="sale_basket"/>
  <object id="catnip_mouse" name="catnip mouse" color="grey" shape="cuboid" category="toy" x="2.0" y="1.8" z="1.22" size_x="0.08" size_y="0.04" size_z="0.04" on="cat_tree_top"/>
  <object id="crickets" name="box of crickets" color="brown" shape="cuboid" category="live_food" x="2.0" y="6.5" z="1.24" size_x="0.12" size_y="0.08" size_z="0.08" on="fridge_upper_rack"/>
  <object id="mealworms" name="cup of mealworms" color="white" shape="cylinder" category="live_food" x="2.0" y="6.5" z="0.735" size_x="0.08" size_y="0.08" size_z="0.07" on="fridge_lower_rack"/>
  <object id="open_sign" name="open sign" color="red" shape="cuboid" category="sign" x="4.4" y="1.2" z="0.975" size_x="0.2" size_y="0.02" size_z="0.15" on="counter_position_1"/>
  <object id="receipt_roll" name="receipt roll" color="white" shape="cylinder" category="supply" x="5.2" y="1.2" z="0.93" size_x="0.08" size_y="0.08" size_z="0.06" on="counter_position_3"/>
  <object id="dog_treats" name="dog treats" color="orange" shape="cuboid" category="pet_food" x="6.4" y="1.2" z="0.075" size_x="0.12" size_y="0.08" size_z="0.15" on="treat_jar"/>
  <object id="hamster_wheel" name="hamster wheel" color="blue" shape="cylinder" category="toy" x="-2.2" y="6.6" z="0.09" size_x="0.18" size_y="0.08" size_z="0.18" on="supply_cabinet"/>
  <object id="heat_lamp" name="heat lamp" color="red" shape="cylinder" category="reptile" x="-1.8" y="6.6" z="0.075" size_x="0.1" size_y="0.1" size_z="0.15" on="supply_cabinet"/>
</semantic_map>
