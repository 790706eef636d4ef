<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="flower_shop" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0.8" y="-0.6" z="0" at="shop_floor"/>

  <!-- rooms -->
  <location id="shop_floor" name="shop floor" kind="room" x="0" y="0" z="0" size_x="6" size_y="5" size_z="3"/>
  <location id="workroom" name="workroom" kind="room" x="5.5" y="0" z="0" size_x="5" size_y="5" size_z="3"/>
  <location id="storeroom" name="storeroom" kind="room" x="0" y="5" z="0" size_x="6" size_y="5" size_z="3"/>

  <!-- shop floor: cooler with glass doors, sales counter, display table, window ledge -->
  <location id="cooler" name="cooler" kind="container" parent="shop_floor" x="-2.2" y="1.6" z="0" size_x="0.8" size_y="0.6" size_z="2.0" open="false"/>
  <location id="cooler_position_1" name="position 1 of the cooler" kind="slot" parent="cooler" x="-2.2" y="1.6" z="0.3" size_x="0.6" size_y="0.5" size_z="0.35"/>
  <location id="cooler_position_2" name="position 2 of the cooler" kind="slot" parent="cooler" x="-2.2" y="1.6" z="0.7" size_x="0.6" size_y="0.5" size_z="0.35"/>
  <location id="cooler_position_3" name="position 3 of the cooler" kind="slot" parent="cooler" x="-2.2" y="1.6" z="1.1" size_x="0.6" size_y="0.5" size_z="0.35"/>
  <location id="cooler_position_4" name="position 4 of the cooler" kind="slot" parent="cooler" x="-2.2" y="1.6" z="1.5" size_x="0.6" size_y="0.5" size_z="0.35"/>
  <location id="sales_counter" name="sales counter" kind="furniture" parent="shop_floor" x="1.5" y="-1.8" z="0" size_x="1.6" size_y="0.6" size_z="0.95"/>
  <location id="counter_top" name="top of the sales counter" kind="surface" parent="sales_counter" x="1.5" y="-1.8" z="0.95" size_x="1.6" size_y="0.6" size_z="0.5"/>
  <location id="display_table" name="display table" kind="furniture" parent="shop_floor" x="0" y="0.5" z="0" size_x="1.2" size_y="0.8" size_z="0.75"/>
  <location id="display_position_1" name="position 1 of the display table" kind="slot" parent="display_table" x="-0.45" y="0.5" z="0.75" size_x="0.25" size_y="0.25" size_z="0.5"/>
  <location id="display_position_2" name="position 2 of the display table" kind="slot" parent="display_table" x="-0.15" y="0.5" z="0.75" size_x="0.25" size_y="0.25" size_z="0.5"/>
  <location id="display_position_3" name="position 3 of the display table" kind="slot" parent="display_table" x="0.15" y="0.5" z="0.75" size_x="0.25" size_y="0.25" size_z="0.5"/>
  <location id="display_position_4" name="position 4 of the display table" kind="slot" parent="display_table" x="0.45" y="0.5" z="0.75" size_x="0.25" size_y="0.25" size_z="0.5"/>
  <location id="window_ledge" name="window ledge" kind="furniture" parent="shop_floor" x="-1.2" y="-2.3" z="0" size_x="2.0" size_y="0.3" size_z="0.9"/>

  <!-- workroom: work bench with six positions, wrapping station with a drawer, three buckets -->
  <location id="work_bench" name="work bench" kind="furniture" parent="workroom" x="5" y="1.8" z="0" size_x="1.8" size_y="0.7" size_z="0.9"/>
  <location id="bench_position_1" name="position 1 of the work bench" kind="slot" parent="work_bench" x="4.25" y="1.8" z="0.9" size_x="0.25" size_y="0.3" size_z="0.5"/>
  <location id="bench_position_2" name="position 2 of the work bench" kind="slot" parent="work_bench" x="4.55" y="1.8" z="0.9" size_x="0.25" size_y="0.3" size_z="0.5"/>
  <location id="bench_position_3" name="position 3 of the work bench" kind="slot" parent="work_bench" x="4.85" y="1.8" z="0.9" size_x="0.25" size_y="0.3" size_z="0.5"/>
  <location id="bench_position_4" name="position 4 of the work bench" kind="slot" parent="work_bench" x="5.15" y="1.8" z="0.9" size_x="0.25" size_y="0.3" size_z="0.5"/>
  <location id="bench_position_5" name="position 5 of the work bench" kind="slot" parent="work_bench" x="5.45" y="1.8" z="0.9" size_x="0.25" size_y="0.3" size_z="0.5"/>
  <location id="bench_position_6" name="position 6 of the work bench" kind="slot" parent="work_bench" x="5.75" y="1.8" z="0.9" size_x="0.25" size_y="0.3" size_z="0.5"/>
  <location id="wrapping_station" name="wrapping station" kind="furniture" parent="workroom" x="7" y="-1.5" z="0" size_x="1.2" size_y="0.7" size_z="0.9"/>
  <location id="wrapping_top" name="top of the wrapping station" kind="surface" parent="wrapping_station" x="7" y="-1.5" z="0.9" size_x="1.2" size_y="0.7" size_z="0.5"/>
  <location id="wrapping_drawer" name="drawer of the wrapping station" kind="container" parent="wrapping_station" x="7" y="-1.5" z="0.6" size_x="0.5" size_y="0.5" size_z="0.2" open="false"/>
  <location id="bucket_1" name="bucket 1" kind="container" parent="workroom" x="4.2" y="-1.8" z="0" size_x="0.35" size_y="0.35" size_z="0.45"/>
  <location id="bucket_2" name="bucket 2" kind="container" parent="workroom" x="4.7" y="-1.8" z="0" size_x="0.35" size_y="0.35" size_z="0.45"/>
  <location id="bucket_3" name="bucket 3" kind="container" parent="workroom" x="5.2" y="-1.8" z="0" size_x="0.35" size_y="0.35" size_z="0.45"/>

  <!-- storeroom: delivery shelf with four slots, closed supply cabinet -->
  <location id="delivery_shelf" name="delivery shelf" kind="furniture" parent="storeroom" x="-1.5" y="6.8" z="0" size_x="1.4" size_y="0.4" size_z="0.8"/>
  <location id="delivery_slot_1" name="slot 1 of the delivery shelf" kind="slot" parent="delivery_shelf" x="-2.0" y="6.8" z="0.8" size_x="0.32" size_y="0.35" size_z="0.4"/>
  <location id="delivery_slot_2" name="slot 2 of the delivery shelf" kind="slot" parent="delivery_shelf" x="-1.67" y="6.8" z="0.8" size_x="0.32" size_y="0.35" size_z="0.4"/>
  <location id="delivery_slot_3" name="slot 3 of the delivery shelf" kind="slot" parent="delivery_shelf" x="-1.33" y="6.8" z="0.8" size_x="0.32" size_y="0.35" size_z="0.4"/>
  <location id="delivery_slot_4" name="slot 4 of the delivery shelf" kind="slot" parent="delivery_shelf" x="-1.0" y="6.8" z="0.8" size_x="0.32" size_y="0.35" size_z="0.4"/>
  <location id="supply_cabinet" name="supply cabinet" kind="container" parent="storeroom" x="1.5" y="6.8" z="0" size_x="0.8" size_y="0.5" size_z="1.8" open="false"/>

  <!-- flowers -->
  <object id="red_rose" name="rose" color="red" shape="cylinder" category="flower" x="4.2" y="-1.8" z="0.3" size_x="0.08" size_y="0.08" size_z="0.6" on="bucket_1"/>
  <object id="white_rose" name="rose" color="white" shape="cylinder" category="flower" x="4.7" y="-1.8" z="0.3" size_x="0.08" size_y="0.08" size_z="0.6" on="bucket_2"/>
  <object id="tulips" name="bunch of tulips" color="yellow" shape="cylinder" category="flower" x="5.12" y="-1.8" z="0.225" size_x="0.15" size_y="0.15" size_z="0.45" on="bucket_3"/>
  <object id="sunflower" name="sunflower" color="yellow" shape="cylinder" category="flower" x="5.28" y="-1.8" z="0.3" size_x="0.1" size_y="0.1" size_z="0.6" on="bucket_3"/>
  <object id="orchid" name="orchid" color="purple" shape="cylinder" category="flower" x="-2.2" y="1.6" z="0.45" size_x="0.15" size_y="0.15" size_z="0.3" on="cooler_position_1"/>
  <object id="lily" name="lily" color="pink" shape="cylinder" category="flower" x="-2.2" y="1.6" z="0.85" size_x="0.1" size_y="0.1" size_z="0.3" on="cooler_position_2"/>
  <object id="bouquet" name="bridal bouquet" color="white" shape="sphere" category="flower" x="-2.2" y="1.6" z="1.25" size_x="0.25" size_y="0.25" size_z="0.3" on="cooler_position_3"/>
  <object id="cactus" name="cactus" color="green" shape="cylinder" category="plant" x="-0.45" y="0.5" z="0.85" size_x="0.12" size_y="0.12" size_z="0.2" on="display_position_1"/>
  <object id="wreath" name="wreath" color="green" shape="torus" category="decoration" x="-1.2" y="-2.3" z="0.94" size_x="0.28" size_y="0.28" size_z="0.08" on="window_ledge"/>

  <!-- vases and tools -->
  <object id="blue_vase" name="vase" color="blue" shape="cylinder" category="vase" x="4.25" y="1.8" z="1.05" size_x="0.12" size_y="0.12" size_z="0.3" on="bench_position_1"/>
  <object id="white_vase" name="vase" color="white" shape="cylinder" category="vase" x="0.15" y="0.5" z="0.9" size_x="0.12" size_y="0.12" size_z="0.3" on="display_position_3"/>
  <object id="scissors" name="pair of scissors" color="black" shape="cuboid" category="tool" x="4.55" y="1.8" z="0.91" size_x="0.2" size_y="0.08" size_z="0.02" on="bench_position_2"/>
  <object id="spray" name="spray" color="green" shape="cylinder" category="tool" x="4.85" y="1.8" z="1.025" size_x="0.08" size_y="0.08" size_z="0.25" on="bench_position_3"/>
  <object id="brush" name="brush" color="black" shape="cuboid" category="tool" x="5.15" y="1.8" z="0.92" size_x="0.2" size_y="0.06" size_z="0.04" on="bench_position_4"/>
  <object id="watering_can" name="watering can" color="green" shape="cuboid" category="tool" x="-0.6" y="-2.3" z="1.025" size_x="0.3" size_y="0.12" size_z="0.25" on="window_ledge"/>
  <object id="pot" name="pot" color="orange" shape="cylinder" category="supply" x="1.3" y="6.8" z="0.07" size_x="0.15" size_y="0.15" size_z="0.14" on="supply_cabinet"/>

  <!-- wrapping supplies -->
  <object id="red_ribbon" name="ribbon" color="red" shape="cylinder" category="wrapping" x="6.6" y="-1.65" z="0.925" size_x="0.1" size_y="0.1" size_z="0.05" on="wrapping_top"/>
  <object id="tape" name="tape" color="transparent" shape="cylinder" category="wrapping" x="6.8" y="-1.65" z="0.925" size_x="0.1" size_y="0.1" size_z="0.05" on="wrapping_top"/>
  <object id="paper_roll" name="roll of wrapping paper" color="brown" shape="cylinder" category="wrapping" x="7.2" y="-1.3" z="0.95" size_x="0.7" size_y="0.1" size_z="0.1" on="wrapping_top"/>
  <object id="gold_ribbon" name="ribbon" color="gold" shape="cylinder" category="wrapping" x="6.9" y="-1.5" z="0.625" size_x="0.1" size_y="0.1" size_z="0.05" on="wrapping_drawer"/>
  <object id="bow" name="bow" color="pink" shape="cuboid" category="wrapping" x="7.1" y="-1.5" z="0.63" size_x="0.12" size_y="0.12" size_z="0.06" on="wrapping_drawer"/>

  <!-- sales and delivery -->
  <object id="card" name="card" color="white" shape="cuboid" category="stationery" x="1.1" y="-1.8" z="0.96" size_x="0.12" size_y="0.08" size_z="0.02" on="counter_top"/>
  <object id="cooler_bag" name="cooler bag" color="blue" shape="cuboid" category="delivery" x="1.9" y="-1.8" z="1.075" size_x="0.3" size_y="0.2" size_z="0.25" on="counter_top"/>
  <object id="delivery_box" name="delivery box" color="brown" shape="cuboid" category="delivery" x="-1.67" y="6.8" z="0.9" size_x="0.3" size_y="0.25" size_z="0.2" on="delivery_slot_2"/>
</semantic_map>
