<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="mailroom" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="5.0" y="0" z="0" at="front_office"/>

  <!-- rooms -->
  <location id="sorting_room" name="sorting room" kind="room" x="0" y="0" z="0" size_x="6" size_y="5" size_z="2.8"/>
  <location id="front_office" name="front office" kind="room" x="6" y="0" z="0" size_x="5" size_y="5" size_z="2.8"/>
  <location id="loading_dock" name="loading dock" kind="room" x="0" y="-5.5" z="0" size_x="6" size_y="4" size_z="3"/>

  <!-- sorting room: sorting table with six numbered slots -->
  <location id="sorting_table" name="sorting table" kind="furniture" parent="sorting_room" x="0.5" y="1.0" z="0" size_x="1.2" size_y="0.6" size_z="0.8"/>
  <location id="sorting_table_slot_1" name="slot 1 of the sorting table" kind="slot" parent="sorting_table" x="0.15" y="0.85" z="0.8" size_x="0.3" size_y="0.28" size_z="0.3"/>
  <location id="sorting_table_slot_2" name="slot 2 of the sorting table" kind="slot" parent="sorting_table" x="0.5" y="0.85" z="0.8" size_x="0.3" size_y="0.28" size_z="0.3"/>
  <location id="sorting_table_slot_3" name="slot 3 of the sorting table" kind="slot" parent="sorting_table" x="0.85" y="0.85" z="0.8" size_x="0.3" size_y="0.28" size_z="0.3"/>
  <location id="sorting_table_slot_4" name="slot 4 of the sorting table" kind="slot" parent="sorting_table" x="0.15" y="1.15" z="0.8" size_x="0.3" size_y="0.28" size_z="0.3"/>
  <location id="sorting_table_slot_5" name="slot 5 of the sorting table" kind="slot" parent="sorting_table" x="0.5" y="1.15" z="0.8" size_x="0.3" size_y="0.28" size_z="0.3"/>
  <location id="sorting_table_slot_6" name="slot 6 of the sorting table" kind="slot" parent="sorting_table" x="0.85" y="1.15" z="0.8" size_x="0.3" size_y="0.28" size_z="0.3"/>

  <!-- sorting room: sorting shelf with three boards (free space) -->
  <location id="sorting_shelf" name="sorting shelf" kind="furniture" parent="sorting_room" x="-2.5" y="0" z="0" size_x="0.5" size_y="1.2" size_z="1.8"/>
  <location id="top_shelf" name="top shelf" kind="layer" parent="sorting_shelf" x="-2.5" y="0" z="1.5" size_x="0.5" size_y="1.2" size_z="0.3"/>
  <location id="middle_shelf" name="middle shelf" kind="layer" parent="sorting_shelf" x="-2.5" y="0" z="1.0" size_x="0.5" size_y="1.2" size_z="0.45"/>
  <location id="bottom_shelf" name="bottom shelf" kind="layer" parent="sorting_shelf" x="-2.5" y="0" z="0.4" size_x="0.5" size_y="1.2" size_z="0.55"/>

  <!-- sorting room: pigeonhole rack, two rows of four -->
  <location id="pigeonhole_rack" name="pigeonhole rack" kind="furniture" parent="sorting_room" x="2.5" y="-1.5" z="0" size_x="0.4" size_y="1.0" size_z="1.6"/>
  <location id="pigeonhole_1" name="pigeonhole 1" kind="slot" parent="pigeonhole_rack" x="2.5" y="-1.875" z="1.0" size_x="0.3" size_y="0.22" size_z="0.25"/>
  <location id="pigeonhole_2" name="pigeonhole 2" kind="slot" parent="pigeonhole_rack" x="2.5" y="-1.625" z="1.0" size_x="0.3" size_y="0.22" size_z="0.25"/>
  <location id="pigeonhole_3" name="pigeonhole 3" kind="slot" parent="pigeonhole_rack" x="2.5" y="-1.375" z="1.0" size_x="0.3" size_y="0.22" size_z="0.25"/>
  <location id="pigeonhole_4" name="pigeonhole 4" kind="slot" parent="pigeonhole_rack" x="2.5" y="-1.125" z="1.0" size_x="0.3" size_y="0.22" size_z="0.25"/>
  <location id="pigeonhole_5" name="pigeonhole 5" kind="slot" parent="pigeonhole_rack" x="2.5" y="-1.875" z="1.3" size_x="0.3" size_y="0.22" size_z="0.25"/>
  <location id="pigeonhole_6" name="pigeonhole 6" kind="slot" parent="pigeonhole_rack" x="2.5" y="-1.625" z="1.3" size_x="0.3" size_y="0.22" size_z="0.25"/>
  <location id="pigeonhole_7" name="pigeonhole 7" kind="slot" parent="pigeonhole_rack" x="2.5" y="-1.375" z="1.3" size_x="0.3" size_y="0.22" size_z="0.25"/>
  <location id="pigeonhole_8" name="pigeonhole 8" kind="slot" parent="pigeonhole_rack" x="2.5" y="-1.125" z="1.3" size_x="0.3" size_y="0.22" size_z="0.25"/>

  <!-- front office: front counter with three positions and a scale; two parcel lockers -->
  <location id="front_counter" name="front counter" kind="furniture" parent="front_office" x="6" y="2" z="0" size_x="2.0" size_y="0.6" size_z="1.0"/>
  <location id="counter_position_1" name="position 1 of the front counter" kind="slot" parent="front_counter" x="5.3" y="2" z="1.0" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="counter_position_2" name="position 2 of the front counter" kind="slot" parent="front_counter" x="5.7" y="2" z="1.0" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="counter_position_3" name="position 3 of the front counter" kind="slot" parent="front_counter" x="6.1" y="2" z="1.0" size_x="0.3" size_y="0.3" size_z="0.3"/>
  <location id="scale" name="scale" kind="surface" parent="front_counter" x="6.6" y="2" z="1.05" size_x="0.4" size_y="0.4" size_z="0.4"/>
  <location id="parcel_locker_1" name="parcel locker 1" kind="container" parent="front_office" x="7.8" y="-0.6" z="0" size_x="0.6" size_y="0.9" size_z="0.9" open="false"/>
  <location id="parcel_locker_2" name="parcel locker 2" kind="container" parent="front_office" x="7.8" y="-1.6" z="0" size_x="0.6" size_y="0.9" size_z="0.9" open="false"/>

  <!-- loading dock: supply cabinet with two positions, mail cart, pallet -->
  <location id="supply_cabinet" name="supply cabinet" kind="container" parent="loading_dock" x="-2.0" y="-6.8" z="0" size_x="0.8" size_y="0.5" size_z="1.8" open="false"/>
  <location id="cabinet_position_1" name="position 1 of the supply cabinet" kind="slot" parent="supply_cabinet" x="-2.0" y="-6.8" z="0.6" size_x="0.6" size_y="0.4" size_z="0.4"/>
  <location id="cabinet_position_2" name="position 2 of the supply cabinet" kind="slot" parent="supply_cabinet" x="-2.0" y="-6.8" z="1.2" size_x="0.6" size_y="0.4" size_z="0.4"/>
  <location id="mail_cart" name="mail cart" kind="furniture" parent="loading_dock" x="1.0" y="-5.0" z="0" size_x="1.0" size_y="0.6" size_z="0.9"/>
  <location id="pallet" name="pallet" kind="furniture" parent="loading_dock" x="-0.5" y="-6.5" z="0" size_x="1.2" size_y="1.0" size_z="0.15"/>

  <!-- objects: pigeonholes -->
  <object id="envelope_white" name="envelope" color="white" shape="cuboid" category="mail" x="2.5" y="-1.875" z="1.005" size_x="0.2" size_y="0.11" size_z="0.01" on="pigeonhole_1"/>
  <object id="postcards" name="stack of postcards" color="yellow" shape="cuboid" category="mail" x="2.5" y="-1.625" z="1.02" size_x="0.15" size_y="0.1" size_z="0.04" on="pigeonhole_2"/>
  <object id="envelope_yellow" name="envelope" color="yellow" shape="cuboid" category="mail" x="2.5" y="-1.125" z="1.005" size_x="0.2" size_y="0.11" size_z="0.01" on="pigeonhole_4"/>
  <object id="registered_letter" name="registered letter" color="red" shape="cuboid" category="mail" x="2.5" y="-1.625" z="1.305" size_x="0.2" size_y="0.1" size_z="0.01" on="pigeonhole_6"/>

  <!-- objects: sorting table -->
  <object id="mail_tray_blue" name="mail tray" color="blue" shape="cuboid" category="supply" x="0.15" y="0.85" z="0.84" size_x="0.25" size_y="0.2" size_z="0.08" on="sorting_table_slot_1"/>
  <object id="mail_tray_grey" name="mail tray" color="grey" shape="cuboid" category="supply" x="0.5" y="0.85" z="0.84" size_x="0.25" size_y="0.2" size_z="0.08" on="sorting_table_slot_2"/>
  <object id="small_parcel" name="small parcel" color="brown" shape="cuboid" category="parcel" x="0.15" y="1.15" z="0.86" size_x="0.2" size_y="0.15" size_z="0.12" on="sorting_table_slot_4"/>
  <object id="pen" name="pen" color="blue" shape="cylinder" category="supply" x="0.5" y="1.15" z="0.805" size_x="0.14" size_y="0.01" size_z="0.01" on="sorting_table_slot_5"/>
  <object id="file" name="file" color="green" shape="cuboid" category="supply" x="0.85" y="1.15" z="0.81" size_x="0.25" size_y="0.2" size_z="0.02" on="sorting_table_slot_6"/>

  <!-- objects: sorting shelf -->
  <object id="tape" name="tape" color="clear" shape="cylinder" category="supply" x="-2.5" y="0.3" z="1.525" size_x="0.1" size_y="0.1" size_z="0.05" on="top_shelf"/>
  <object id="customs_form" name="customs form" color="white" shape="cuboid" category="mail" x="-2.5" y="-0.3" z="1.001" size_x="0.2" size_y="0.15" size_z="0.002" on="middle_shelf"/>
  <object id="locker_key" name="locker key" color="silver" shape="cuboid" category="item" x="-2.5" y="0.2" z="1.005" size_x="0.06" size_y="0.03" size_z="0.01" on="middle_shelf"/>
  <object id="rubber_bands" name="box of rubber bands" color="red" shape="cuboid" category="supply" x="-2.5" y="0" z="0.425" size_x="0.1" size_y="0.08" size_z="0.05" on="bottom_shelf"/>

  <!-- objects: front counter -->
  <object id="stamp" name="stamp" color="black" shape="cylinder" category="supply" x="5.3" y="2" z="1.04" size_x="0.05" size_y="0.05" size_z="0.08" on="counter_position_1"/>
  <object id="counter_bell" name="counter bell" color="silver" shape="cylinder" category="item" x="5.7" y="2" z="1.03" size_x="0.08" size_y="0.08" size_z="0.06" on="counter_position_2"/>
  <object id="open_sign" name="open sign" color="green" shape="cuboid" category="item" x="6.1" y="2" z="1.075" size_x="0.25" size_y="0.05" size_z="0.15" on="counter_position_3"/>
  <object id="express_parcel" name="express parcel" color="orange" shape="cuboid" category="parcel" x="6.6" y="2" z="1.125" size_x="0.25" size_y="0.2" size_z="0.15" on="scale"/>

  <!-- objects: inside the closed containers -->
  <object id="gift_box" name="gift box" color="red" shape="cuboid" category="parcel" x="7.8" y="-0.85" z="0.1" size_x="0.3" size_y="0.3" size_z="0.2" on="parcel_locker_1"/>
  <object id="watch" name="watch" color="gold" shape="cuboid" category="item" x="7.8" y="-1.95" z="0.01" size_x="0.05" size_y="0.05" size_z="0.02" on="parcel_locker_2"/>
  <object id="label_roll" name="roll of labels" color="white" shape="cylinder" category="supply" x="-2.0" y="-6.8" z="0.65" size_x="0.1" size_y="0.1" size_z="0.1" on="cabinet_position_1"/>

  <!-- objects: loading dock -->
  <object id="bubble_wrap" name="bubble wrap" color="clear" shape="cylinder" category="supply" x="0.9" y="-5.0" z="1.05" size_x="0.25" size_y="0.25" size_z="0.3" on="mail_cart"/>
  <object id="mug" name="mug" color="white" shape="cylinder" category="dish" x="1.3" y="-5.1" z="0.95" size_x="0.08" size_y="0.08" size_z="0.1" on="mail_cart"/>
  <object id="large_parcel" name="large parcel" color="brown" shape="cuboid" category="parcel" x="-0.5" y="-6.5" z="0.3" size_x="0.35" size_y="0.3" size_z="0.3" on="pallet"/>
</semantic_map>
