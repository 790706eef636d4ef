<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="open_office" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0" y="-1.0" z="0" at="work_area"/>
  <!-- rooms -->
  <location id="work_area" name="work area" kind="room" x="0" y="0" z="0" size_x="9" size_y="6" size_z="3"/>
  <location id="printer_station" name="printer station" kind="room" x="6.5" y="0" z="0" size_x="4" size_y="6" size_z="3"/>
  <location id="kitchenette" name="kitchenette" kind="room" x="0" y="5.5" z="0" size_x="9" size_y="5" size_z="3"/>
  <!-- desk 1: free top, two drawers -->
  <location id="desk_1" name="desk 1" kind="furniture" parent="work_area" x="-3" y="1.8" z="0" size_x="1.4" size_y="0.7" size_z="0.75"/>
  <location id="desk_1_top" name="top of desk 1" kind="surface" parent="desk_1" x="-3" y="1.8" z="0.75" size_x="1.4" size_y="0.7" size_z="0.5"/>
  <location id="desk_1_drawer_1" name="drawer 1 of desk 1" kind="container" parent="desk_1" x="-3.4" y="1.6" z="0.5" size_x="0.4" size_y="0.5" size_z="0.15" open="false"/>
  <location id="desk_1_drawer_2" name="drawer 2 of desk 1" kind="container" parent="desk_1" x="-3.4" y="1.6" z="0.3" size_x="0.4" size_y="0.5" size_z="0.15" open="true"/>
  <!-- desk 2: four numbered positions, two drawers -->
  <location id="desk_2" name="desk 2" kind="furniture" parent="work_area" x="0" y="1.8" z="0" size_x="1.4" size_y="0.7" size_z="0.75"/>
  <location id="desk_2_position_1" name="position 1 of desk 2" kind="slot" parent="desk_2" x="-0.45" y="1.8" z="0.75" size_x="0.25" size_y="0.3" size_z="0.4"/>
  <location id="desk_2_position_2" name="position 2 of desk 2" kind="slot" parent="desk_2" x="-0.15" y="1.8" z="0.75" size_x="0.25" size_y="0.3" size_z="0.4"/>
  <location id="desk_2_position_3" name="position 3 of desk 2" kind="slot" parent="desk_2" x="0.15" y="1.8" z="0.75" size_x="0.25" size_y="0.3" size_z="0.4"/>
  <location id="desk_2_position_4" name="position 4 of desk 2" kind="slot" parent="desk_2" x="0.45" y="1.8" z="0.75" size_x="0.25" size_y="0.3" size_z="0.4"/>
  <location id="desk_2_drawer_1" name="drawer 1 of desk 2" kind="container" parent="desk_2" x="0.4" y="1.6" z="0.5" size_x="0.4" size_y="0.5" size_z="0.15" open="true"/>
  <location id="desk_2_drawer_2" name="drawer 2 of desk 2" kind="container" parent="desk_2" x="0.4" y="1.6" z="0.3" size_x="0.4" size_y="0.5" size_z="0.15" open="true"/>
  <!-- desk 3: free top, one drawer -->
  <location id="desk_3" name="desk 3" kind="furniture" parent="work_area" x="3" y="1.8" z="0" size_x="1.4" size_y="0.7" size_z="0.75"/>
  <location id="desk_3_top" name="top of desk 3" kind="surface" parent="desk_3" x="3" y="1.8" z="0.75" size_x="1.4" size_y="0.7" size_z="0.5"/>
  <location id="desk_3_drawer_1" name="drawer 1 of desk 3" kind="container" parent="desk_3" x="3.4" y="1.6" z="0.5" size_x="0.4" size_y="0.5" size_z="0.15" open="true"/>
  <!-- printer station -->
  <location id="printer_table" name="printer table" kind="furniture" parent="printer_station" x="6.5" y="1.5" z="0" size_x="1.0" size_y="0.6" size_z="0.9"/>
  <location id="output_tray" name="output tray" kind="surface" parent="printer_table" x="6.25" y="1.5" z="0.9" size_x="0.4" size_y="0.35" size_z="0.2"/>
  <location id="paper_tray" name="paper tray" kind="surface" parent="printer_table" x="6.75" y="1.5" z="0.9" size_x="0.4" size_y="0.35" size_z="0.2"/>
  <location id="supply_cabinet" name="supply cabinet" kind="container" parent="printer_station" x="7.8" y="-1.5" z="0" size_x="0.6" size_y="0.8" size_z="1.8" open="false"/>
  <location id="cabinet_slot_1" name="slot 1 of the supply cabinet" kind="slot" parent="supply_cabinet" x="7.8" y="-1.5" z="0.4" size_x="0.5" size_y="0.7" size_z="0.4"/>
  <location id="cabinet_slot_2" name="slot 2 of the supply cabinet" kind="slot" parent="supply_cabinet" x="7.8" y="-1.5" z="0.9" size_x="0.5" size_y="0.7" size_z="0.4"/>
  <location id="cabinet_slot_3" name="slot 3 of the supply cabinet" kind="slot" parent="supply_cabinet" x="7.8" y="-1.5" z="1.4" size_x="0.5" size_y="0.7" size_z="0.35"/>
  <location id="recycling_bin" name="recycling bin" kind="container" parent="printer_station" x="5.2" y="-2.2" z="0" size_x="0.4" size_y="0.4" size_z="0.6" open="true"/>
  <!-- kitchenette -->
  <location id="kitchen_counter" name="kitchen counter" kind="furniture" parent="kitchenette" x="-2" y="7.4" z="0" size_x="2.0" size_y="0.6" size_z="0.9"/>
  <location id="counter_top" name="top of the kitchen counter" kind="surface" parent="kitchen_counter" x="-2" y="7.4" z="0.9" size_x="2.0" size_y="0.6" size_z="0.5"/>
  <location id="fridge" name="fridge" kind="container" parent="kitchenette" x="0" y="7.5" z="0" size_x="0.7" size_y="0.7" size_z="1.8" open="false"/>
  <location id="fridge_top_shelf" name="top shelf of the fridge" kind="slot" parent="fridge" x="0" y="7.5" z="1.1" size_x="0.5" size_y="0.5" size_z="0.35"/>
  <location id="fridge_bottom_shelf" name="bottom shelf of the fridge" kind="slot" parent="fridge" x="0" y="7.5" z="0.5" size_x="0.5" size_y="0.5" size_z="0.35"/>
  <location id="round_table" name="round table" kind="furniture" parent="kitchenette" x="2" y="5.5" z="0" size_x="1.0" size_y="1.0" size_z="0.75"/>
  <location id="round_table_position_1" name="position 1 of the round table" kind="slot" parent="round_table" x="1.7" y="5.5" z="0.75" size_x="0.25" size_y="0.3" size_z="0.3"/>
  <location id="round_table_position_2" name="position 2 of the round table" kind="slot" parent="round_table" x="2.0" y="5.5" z="0.75" size_x="0.25" size_y="0.3" size_z="0.3"/>
  <location id="round_table_position_3" name="position 3 of the round table" kind="slot" parent="round_table" x="2.3" y="5.5" z="0.75" size_x="0.25" size_y="0.3" size_z="0.3"/>
  <!-- objects -->
  <object id="mug_red" name="mug" color="red" shape="cylinder" category="dish" x="-3.2" y="1.8" z="0.8" size_x="0.08" size_y="0.08" size_z="0.1" on="desk_1_top"/>
  <object id="mouse" name="mouse" color="black" shape="cuboid" category="device" x="-2.7" y="1.7" z="0.77" size_x="0.06" size_y="0.1" size_z="0.04" on="desk_1_top"/>
  <object id="usb_stick" name="usb stick" color="black" shape="cuboid" category="device" x="-3.4" y="1.6" z="0.52" size_x="0.02" size_y="0.06" size_z="0.01" on="desk_1_drawer_1"/>
  <object id="stamp" name="stamp" color="red" shape="cuboid" category="stationery" x="-3.4" y="1.6" z="0.33" size_x="0.05" size_y="0.03" size_z="0.06" on="desk_1_drawer_2"/>
  <object id="folder_blue" name="folder" color="blue" shape="cuboid" category="stationery" x="-0.45" y="1.8" z="0.765" size_x="0.22" size_y="0.28" size_z="0.03" on="desk_2_position_1"/>
  <object id="stapler" name="stapler" color="black" shape="cuboid" category="stationery" x="-0.15" y="1.8" z="0.78" size_x="0.15" size_y="0.04" size_z="0.06" on="desk_2_position_2"/>
  <object id="plant" name="plant" color="green" shape="cylinder" category="decor" x="0.45" y="1.8" z="0.85" size_x="0.12" size_y="0.12" size_z="0.2" on="desk_2_position_4"/>
  <object id="folder_green" name="folder" color="green" shape="cuboid" category="stationery" x="0.4" y="1.6" z="0.52" size_x="0.22" size_y="0.28" size_z="0.03" on="desk_2_drawer_1"/>
  <object id="keys" name="keys" color="silver" shape="irregular" category="personal" x="0.4" y="1.6" z="0.32" size_x="0.08" size_y="0.05" size_z="0.03" on="desk_2_drawer_2"/>
  <object id="tape" name="tape" color="transparent" shape="cylinder" category="stationery" x="2.8" y="1.8" z="0.775" size_x="0.1" size_y="0.1" size_z="0.05" on="desk_3_top"/>
  <object id="box_of_pens" name="box of pens" color="blue" shape="cuboid" category="stationery" x="3.3" y="1.8" z="0.78" size_x="0.15" size_y="0.08" size_z="0.06" on="desk_3_top"/>
  <object id="marker_black" name="marker" color="black" shape="cylinder" category="stationery" x="3.4" y="1.6" z="0.52" size_x="0.02" size_y="0.14" size_z="0.02" on="desk_3_drawer_1"/>
  <object id="printout" name="printout" color="white" shape="cuboid" category="paper" x="6.25" y="1.5" z="0.905" size_x="0.21" size_y="0.3" size_z="0.01" on="output_tray"/>
  <object id="printer_paper" name="printer paper" color="white" shape="cuboid" category="paper" x="6.75" y="1.5" z="0.925" size_x="0.21" size_y="0.3" size_z="0.05" on="paper_tray"/>
  <object id="toner" name="toner cartridge" color="black" shape="cuboid" category="supply" x="7.8" y="-1.5" z="0.45" size_x="0.35" size_y="0.12" size_z="0.1" on="cabinet_slot_1"/>
  <object id="sticky_notes" name="sticky notes" color="yellow" shape="cuboid" category="stationery" x="7.8" y="-1.5" z="0.92" size_x="0.08" size_y="0.08" size_z="0.04" on="cabinet_slot_2"/>
  <object id="mug_white" name="mug" color="white" shape="cylinder" category="dish" x="-2.5" y="7.4" z="0.95" size_x="0.08" size_y="0.08" size_z="0.1" on="counter_top"/>
  <object id="paper_cup" name="paper cup" color="white" shape="cylinder" category="dish" x="-2.2" y="7.4" z="0.945" size_x="0.07" size_y="0.07" size_z="0.09" on="counter_top"/>
  <object id="coffee_bag" name="bag of coffee" color="brown" shape="cuboid" category="food" x="-1.6" y="7.4" z="1.0" size_x="0.12" size_y="0.08" size_z="0.2" on="counter_top"/>
  <object id="lunch_box" name="lunch box" color="orange" shape="cuboid" category="food" x="0" y="7.5" z="1.15" size_x="0.2" size_y="0.15" size_z="0.1" on="fridge_top_shelf"/>
  <object id="water_bottle" name="water bottle" color="blue" shape="cylinder" category="drink" x="0" y="7.5" z="0.625" size_x="0.07" size_y="0.07" size_z="0.25" on="fridge_bottom_shelf"/>
  <object id="place_mat" name="place mat" color="grey" shape="cuboid" category="kitchen" x="1.7" y="5.5" z="0.755" size_x="0.22" size_y="0.28" size_z="0.01" on="round_table_position_1"/>
  <object id="marker_red" name="marker" color="red" shape="cylinder" category="stationery" x="2.0" y="5.5" z="0.76" size_x="0.02" size_y="0.14" size_z="0.02" on="round_table_position_2"/>
</semantic_map>
