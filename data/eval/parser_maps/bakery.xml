<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="bakery" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0.5" y="0" z="0" at="shop"/>

  <!-- shop: the sales room -->
  <location id="shop" name="shop" kind="room" x="0" y="0" z="0" size_x="6" size_y="5" size_z="2.8"/>
  <location id="sales_counter" name="sales counter" kind="furniture" parent="shop" x="1.0" y="1.5" z="0" size_x="1.6" size_y="0.6" size_z="0.95"/>
  <location id="counter_top" name="top of the sales counter" kind="surface" parent="sales_counter" x="0.7" y="1.5" z="0.95" size_x="1.0" size_y="0.6" size_z="0.5"/>
  <location id="return_tray" name="return tray" kind="surface" parent="sales_counter" x="1.55" y="1.5" z="0.95" size_x="0.4" size_y="0.4" size_z="0.4"/>
  <location id="display_case" name="display case" kind="container" parent="shop" x="-1.2" y="1.6" z="0" size_x="1.0" size_y="0.6" size_z="1.2" open="false"/>
  <location id="display_position_1" name="position 1 of the display case" kind="slot" parent="display_case" x="-1.5" y="1.6" z="0.5" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="display_position_2" name="position 2 of the display case" kind="slot" parent="display_case" x="-1.2" y="1.6" z="0.5" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="display_position_3" name="position 3 of the display case" kind="slot" parent="display_case" x="-0.9" y="1.6" z="0.5" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="bread_shelf" name="bread shelf" kind="furniture" parent="shop" x="-2.3" y="-1.0" z="0" size_x="0.4" size_y="1.2" size_z="1.6"/>
  <location id="top_layer" name="top layer" kind="layer" parent="bread_shelf" x="-2.3" y="-1.0" z="1.2" size_x="0.4" size_y="1.2" size_z="0.35"/>
  <location id="top_slot_1" name="slot 1 of the top layer" kind="slot" parent="top_layer" x="-2.3" y="-1.45" z="1.2" size_x="0.3" size_y="0.25" size_z="0.3"/>
  <location id="top_slot_2" name="slot 2 of the top layer" kind="slot" parent="top_layer" x="-2.3" y="-1.15" z="1.2" size_x="0.3" size_y="0.25" size_z="0.3"/>
  <location id="top_slot_3" name="slot 3 of the top layer" kind="slot" parent="top_layer" x="-2.3" y="-0.85" z="1.2" size_x="0.3" size_y="0.25" size_z="0.3"/>
  <location id="top_slot_4" name="slot 4 of the top layer" kind="slot" parent="top_layer" x="-2.3" y="-0.55" z="1.2" size_x="0.3" size_y="0.25" size_z="0.3"/>
  <location id="bottom_layer" name="bottom layer" kind="layer" parent="bread_shelf" x="-2.3" y="-1.0" z="0.6" size_x="0.4" size_y="1.2" size_z="0.35"/>
  <location id="bottom_slot_1" name="slot 1 of the bottom layer" kind="slot" parent="bottom_layer" x="-2.3" y="-1.45" z="0.6" size_x="0.3" size_y="0.25" size_z="0.3"/>
  <location id="bottom_slot_2" name="slot 2 of the bottom layer" kind="slot" parent="bottom_layer" x="-2.3" y="-1.15" z="0.6" size_x="0.3" size_y="0.25" size_z="0.3"/>
  <location id="bottom_slot_3" name="slot 3 of the bottom layer" kind="slot" parent="bottom_layer" x="-2.3" y="-0.85" z="0.6" size_x="0.3" size_y="0.25" size_z="0.3"/>
  <location id="bottom_slot_4" name="slot 4 of the bottom layer" kind="slot" parent="bottom_layer" x="-2.3" y="-0.55" z="0.6" size_x="0.3" size_y="0.25" size_z="0.3"/>
  <location id="window_sill" name="window sill" kind="surface" parent="shop" x="2.7" y="-1.5" z="1.0" size_x="0.3" size_y="1.2" size_z="0.5"/>

  <!-- kitchen: the bakehouse behind the shop -->
  <location id="kitchen" name="kitchen" kind="room" x="6.5" y="0" z="0" size_x="5" size_y="5" size_z="2.8"/>
  <location id="work_table" name="work table" kind="furniture" parent="kitchen" x="6.0" y="1.5" z="0" size_x="2.5" size_y="0.8" size_z="0.9"/>
  <location id="work_position_1" name="position 1 of the work table" kind="slot" parent="work_table" x="5.0" y="1.5" z="0.9" size_x="0.45" size_y="0.5" size_z="0.3"/>
  <location id="work_position_2" name="position 2 of the work table" kind="slot" parent="work_table" x="5.5" y="1.5" z="0.9" size_x="0.45" size_y="0.5" size_z="0.3"/>
  <location id="work_position_3" name="position 3 of the work table" kind="slot" parent="work_table" x="6.0" y="1.5" z="0.9" size_x="0.45" size_y="0.5" size_z="0.3"/>
  <location id="work_position_4" name="position 4 of the work table" kind="slot" parent="work_table" x="6.5" y="1.5" z="0.9" size_x="0.45" size_y="0.5" size_z="0.3"/>
  <location id="work_position_5" name="position 5 of the work table" kind="slot" parent="work_table" x="7.0" y="1.5" z="0.9" size_x="0.45" size_y="0.5" size_z="0.3"/>
  <location id="oven" name="oven" kind="container" parent="kitchen" x="8.3" y="1.5" z="0" size_x="0.9" size_y="0.8" size_z="1.5" open="false"/>
  <location id="oven_lower" name="lower rack of the oven" kind="slot" parent="oven" x="8.3" y="1.5" z="0.6" size_x="0.5" size_y="0.5" size_z="0.3"/>
  <location id="oven_upper" name="upper rack of the oven" kind="slot" parent="oven" x="8.3" y="1.5" z="1.0" size_x="0.5" size_y="0.5" size_z="0.3"/>
  <location id="cooling_rack" name="cooling rack" kind="furniture" parent="kitchen" x="5.0" y="-1.8" z="0" size_x="0.6" size_y="0.5" size_z="1.6"/>
  <location id="rack_shelf_1" name="shelf 1 of the cooling rack" kind="layer" parent="cooling_rack" x="5.0" y="-1.8" z="0.4" size_x="0.6" size_y="0.5" size_z="0.35"/>
  <location id="rack_shelf_2" name="shelf 2 of the cooling rack" kind="layer" parent="cooling_rack" x="5.0" y="-1.8" z="0.8" size_x="0.6" size_y="0.5" size_z="0.35"/>
  <location id="rack_shelf_3" name="shelf 3 of the cooling rack" kind="layer" parent="cooling_rack" x="5.0" y="-1.8" z="1.2" size_x="0.6" size_y="0.5" size_z="0.35"/>

  <!-- delivery bay: orders are packed here -->
  <location id="delivery_bay" name="delivery bay" kind="room" x="6.5" y="-5.0" z="0" size_x="5" size_y="4" size_z="2.8"/>
  <location id="packing_bench" name="packing bench" kind="furniture" parent="delivery_bay" x="6.0" y="-6.3" z="0" size_x="1.4" size_y="0.6" size_z="0.85"/>
  <location id="bench_top" name="top of the packing bench" kind="surface" parent="packing_bench" x="6.0" y="-6.3" z="0.85" size_x="1.4" size_y="0.6" size_z="0.5"/>
  <location id="delivery_crate" name="delivery crate" kind="container" parent="delivery_bay" x="8.0" y="-5.0" z="0" size_x="0.6" size_y="0.4" size_z="0.5" open="false"/>

  <!-- shop objects -->
  <object id="cake_stand" name="stand" color="white" shape="cylinder" category="tableware" x="0.4" y="1.5" z="1.01" size_x="0.3" size_y="0.3" size_z="0.12" on="counter_top"/>
  <object id="cake_cover" name="cover" color="transparent" shape="cylinder" category="tableware" x="0.8" y="1.6" z="1.075" size_x="0.28" size_y="0.28" size_z="0.25" on="counter_top"/>
  <object id="card_reader" name="card reader" color="black" shape="cuboid" category="device" x="1.05" y="1.35" z="0.97" size_x="0.08" size_y="0.15" size_z="0.04" on="counter_top"/>
  <object id="tip_jar" name="tip jar" color="transparent" shape="cylinder" category="container" x="1.05" y="1.7" z="1.025" size_x="0.1" size_y="0.1" size_z="0.15" on="counter_top"/>
  <object id="open_sign" name="open sign" color="red" shape="cuboid" category="sign" x="2.7" y="-1.5" z="1.1" size_x="0.02" size_y="0.3" size_z="0.2" on="window_sill"/>
  <object id="sourdough" name="sourdough loaf" color="brown" shape="cuboid" category="bread" x="-2.3" y="-1.45" z="1.25" size_x="0.25" size_y="0.12" size_z="0.1" on="top_slot_1"/>
  <object id="baguette" name="baguette" color="yellow" shape="cylinder" category="bread" x="-2.3" y="-1.15" z="1.235" size_x="0.24" size_y="0.07" size_z="0.07" on="top_slot_2"/>
  <object id="rye_loaf" name="rye loaf" color="brown" shape="cuboid" category="bread" x="-2.3" y="-1.45" z="0.65" size_x="0.2" size_y="0.12" size_z="0.1" on="bottom_slot_1"/>
  <object id="cheesecake" name="cheesecake" color="yellow" shape="cylinder" category="cake" x="-1.5" y="1.6" z="0.55" size_x="0.22" size_y="0.22" size_z="0.1" on="display_position_1"/>
  <object id="cupcake_box" name="box of cupcakes" color="pink" shape="cuboid" category="cake" x="-1.2" y="1.6" z="0.55" size_x="0.2" size_y="0.15" size_z="0.1" on="display_position_2"/>

  <!-- kitchen objects -->
  <object id="tray_black" name="baking tray" color="black" shape="cuboid" category="tool" x="5.0" y="1.5" z="0.915" size_x="0.4" size_y="0.3" size_z="0.03" on="work_position_1"/>
  <object id="tray_silver" name="baking tray" color="silver" shape="cuboid" category="tool" x="5.5" y="1.5" z="0.915" size_x="0.4" size_y="0.3" size_z="0.03" on="work_position_2"/>
  <object id="bowl_white" name="mixing bowl" color="white" shape="cylinder" category="tool" x="6.0" y="1.5" z="0.97" size_x="0.28" size_y="0.28" size_z="0.14" on="work_position_3"/>
  <object id="bread_knife" name="bread knife" color="silver" shape="cuboid" category="tool" x="6.5" y="1.5" z="0.91" size_x="0.3" size_y="0.04" size_z="0.02" on="work_position_4"/>
  <object id="bowl_blue" name="mixing bowl" color="blue" shape="cylinder" category="tool" x="5.0" y="-1.8" z="0.87" size_x="0.28" size_y="0.28" size_z="0.14" on="rack_shelf_2"/>
  <object id="rolling_pin" name="rolling pin" color="brown" shape="cylinder" category="tool" x="5.0" y="-1.8" z="1.23" size_x="0.45" size_y="0.06" size_z="0.06" on="rack_shelf_3"/>
  <object id="bread_rolls" name="bread rolls" color="brown" shape="cuboid" category="bread" x="8.3" y="1.5" z="0.64" size_x="0.3" size_y="0.2" size_z="0.08" on="oven_lower"/>

  <!-- delivery bay objects -->
  <object id="flour_bag" name="bag of flour" color="white" shape="cuboid" category="ingredient" x="5.6" y="-6.3" z="0.91" size_x="0.3" size_y="0.2" size_z="0.12" on="bench_top"/>
  <object id="charger" name="charger" color="white" shape="cuboid" category="device" x="6.0" y="-6.2" z="0.865" size_x="0.08" size_y="0.06" size_z="0.03" on="bench_top"/>
  <object id="label_printer" name="label printer" color="grey" shape="cuboid" category="device" x="6.4" y="-6.3" z="0.91" size_x="0.2" size_y="0.15" size_z="0.12" on="bench_top"/>
  <object id="birthday_cake" name="birthday cake" color="white" shape="cylinder" category="cake" x="8.0" y="-5.0" z="0.06" size_x="0.25" size_y="0.25" size_z="0.12" on="delivery_crate"/>
</semantic_map>
