<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="library_branch" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0.5" y="-0.5" z="0" at="front_hall"/>

  <!-- rooms -->
  <location id="front_hall" name="front hall" kind="room" x="0" y="0" z="0" size_x="5" size_y="4" size_z="2.8"/>
  <location id="reading_room" name="reading room" kind="room" x="5.5" y="0" z="0" size_x="6" size_y="5" size_z="2.8"/>
  <location id="back_office" name="back office" kind="room" x="0" y="5" z="0" size_x="5" size_y="4" size_z="2.8"/>

  <!-- front hall -->
  <location id="front_desk" name="front desk" kind="furniture" parent="front_hall" x="-1.2" y="1.2" z="0" size_x="1.6" size_y="0.7" size_z="0.95"/>
  <location id="front_desk_top" name="top of the front desk" kind="surface" parent="front_desk" x="-1.2" y="1.2" z="0.95" size_x="1.6" size_y="0.7" size_z="0.5"/>
  <location id="return_bin" name="book return bin" kind="container" parent="front_hall" x="1.6" y="1.4" z="0" size_x="0.6" size_y="0.6" size_z="1.0" open="false"/>
  <location id="magazine_rack" name="magazine rack" kind="furniture" parent="front_hall" x="1.6" y="-1.4" z="0" size_x="0.8" size_y="0.4" size_z="1.1"/>

  <!-- reading room -->
  <location id="reading_table" name="reading table" kind="furniture" parent="reading_room" x="5.0" y="0.8" z="0" size_x="1.6" size_y="0.9" size_z="0.75"/>
  <location id="reading_table_position_1" name="position 1 of the reading table" kind="slot" parent="reading_table" x="4.4" y="0.8" z="0.75" size_x="0.3" size_y="0.3" size_z="0.4"/>
  <location id="reading_table_position_2" name="position 2 of the reading table" kind="slot" parent="reading_table" x="4.8" y="0.8" z="0.75" size_x="0.3" size_y="0.3" size_z="0.4"/>
  <location id="reading_table_position_3" name="position 3 of the reading table" kind="slot" parent="reading_table" x="5.2" y="0.8" z="0.75" size_x="0.3" size_y="0.3" size_z="0.4"/>
  <location id="reading_table_position_4" name="position 4 of the reading table" kind="slot" parent="reading_table" x="5.6" y="0.8" z="0.75" size_x="0.3" size_y="0.3" size_z="0.4"/>
  <location id="side_table" name="side table" kind="furniture" parent="reading_room" x="4.0" y="-1.6" z="0" size_x="0.5" size_y="0.5" size_z="0.6"/>
  <location id="windowsill" name="windowsill" kind="surface" parent="reading_room" x="7.6" y="2.2" z="0.9" size_x="1.2" size_y="0.3" size_z="0.6"/>
  <location id="bookcase" name="bookcase" kind="furniture" parent="reading_room" x="8.0" y="-1.0" z="0" size_x="0.4" size_y="1.2" size_z="1.8"/>
  <location id="top_shelf" name="top shelf" kind="layer" parent="bookcase" x="8.0" y="-1.0" z="1.4" size_x="0.4" size_y="1.2" size_z="0.4"/>
  <location id="top_shelf_slot_1" name="slot 1 of the top shelf" kind="slot" parent="top_shelf" x="8.0" y="-1.4" z="1.4" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="top_shelf_slot_2" name="slot 2 of the top shelf" kind="slot" parent="top_shelf" x="8.0" y="-1.0" z="1.4" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="top_shelf_slot_3" name="slot 3 of the top shelf" kind="slot" parent="top_shelf" x="8.0" y="-0.6" z="1.4" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="middle_shelf" name="middle shelf" kind="layer" parent="bookcase" x="8.0" y="-1.0" z="0.9" size_x="0.4" size_y="1.2" size_z="0.45"/>
  <location id="middle_shelf_slot_1" name="slot 1 of the middle shelf" kind="slot" parent="middle_shelf" x="8.0" y="-1.4" z="0.9" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="middle_shelf_slot_2" name="slot 2 of the middle shelf" kind="slot" parent="middle_shelf" x="8.0" y="-1.0" z="0.9" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="middle_shelf_slot_3" name="slot 3 of the middle shelf" kind="slot" parent="middle_shelf" x="8.0" y="-0.6" z="0.9" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="bottom_shelf" name="bottom shelf" kind="layer" parent="bookcase" x="8.0" y="-1.0" z="0.4" size_x="0.4" size_y="1.2" size_z="0.45"/>

  <!-- back office -->
  <location id="office_desk" name="office desk" kind="furniture" parent="back_office" x="-1.0" y="6.0" z="0" size_x="1.4" size_y="0.7" size_z="0.75"/>
  <location id="office_desk_top" name="top of the office desk" kind="surface" parent="office_desk" x="-1.0" y="6.0" z="0.75" size_x="1.4" size_y="0.7" size_z="0.5"/>
  <location id="supply_cabinet" name="supply cabinet" kind="container" parent="back_office" x="1.5" y="6.3" z="0" size_x="0.8" size_y="0.5" size_z="1.2" open="false"/>
  <location id="staff_locker" name="staff locker" kind="container" parent="back_office" x="-2.0" y="3.6" z="0" size_x="0.5" size_y="0.5" size_z="1.8" open="false"/>

  <!-- objects: front hall -->
  <object id="red_notebook" name="notebook" color="red" shape="cuboid" category="stationery" x="-1.7" y="1.2" z="0.96" size_x="0.21" size_y="0.15" size_z="0.02" on="front_desk_top"/>
  <object id="index_cards" name="box of index cards" color="white" shape="cuboid" category="stationery" x="-1.2" y="1.2" z="1.0" size_x="0.15" size_y="0.1" size_z="0.1" on="front_desk_top"/>
  <object id="date_stamp" name="date stamp" color="black" shape="cuboid" category="tool" x="-0.7" y="1.2" z="0.99" size_x="0.06" size_y="0.06" size_z="0.08" on="front_desk_top"/>
  <object id="returned_book" name="book" color="green" shape="cuboid" category="book" x="1.6" y="1.4" z="0.12" size_x="0.16" size_y="0.04" size_z="0.24" on="return_bin"/>
  <object id="magazine" name="magazine" color="yellow" shape="cuboid" category="book" x="1.6" y="-1.4" z="1.105" size_x="0.21" size_y="0.28" size_z="0.01" on="magazine_rack"/>

  <!-- objects: reading room -->
  <object id="reading_glasses" name="reading glasses" color="black" shape="cuboid" category="personal" x="4.4" y="0.8" z="0.77" size_x="0.14" size_y="0.05" size_z="0.04" on="reading_table_position_1"/>
  <object id="black_mug" name="mug" color="black" shape="cylinder" category="dish" x="4.8" y="0.8" z="0.8" size_x="0.08" size_y="0.08" size_z="0.1" on="reading_table_position_2"/>
  <object id="headphones" name="headphones" color="grey" shape="cuboid" category="device" x="5.2" y="0.8" z="0.79" size_x="0.18" size_y="0.16" size_z="0.08" on="reading_table_position_3"/>
  <object id="reading_lamp" name="reading lamp" color="silver" shape="cylinder" category="device" x="4.0" y="-1.6" z="0.825" size_x="0.2" size_y="0.2" size_z="0.45" on="side_table"/>
  <object id="plant" name="plant" color="green" shape="cylinder" category="decor" x="7.6" y="2.2" z="1.05" size_x="0.2" size_y="0.2" size_z="0.3" on="windowsill"/>
  <object id="dictionary" name="dictionary" color="red" shape="cuboid" category="book" x="8.0" y="-1.4" z="1.525" size_x="0.18" size_y="0.08" size_z="0.25" on="top_shelf_slot_1"/>
  <object id="novel" name="novel" color="blue" shape="cuboid" category="book" x="8.0" y="-1.0" z="1.5" size_x="0.13" size_y="0.03" size_z="0.2" on="top_shelf_slot_2"/>
  <object id="cookbook" name="cookbook" color="orange" shape="cuboid" category="book" x="8.0" y="-1.4" z="1.03" size_x="0.2" size_y="0.03" size_z="0.26" on="middle_shelf_slot_1"/>
  <object id="poetry_book" name="book of poems" color="purple" shape="cuboid" category="book" x="8.0" y="-0.6" z="1.0" size_x="0.13" size_y="0.02" size_z="0.2" on="middle_shelf_slot_3"/>
  <object id="atlas" name="atlas" color="brown" shape="cuboid" category="book" x="8.0" y="-1.3" z="0.55" size_x="0.3" size_y="0.04" size_z="0.3" on="bottom_shelf"/>

  <!-- objects: back office -->
  <object id="blue_notebook" name="notebook" color="blue" shape="cuboid" category="stationery" x="-1.5" y="6.0" z="0.76" size_x="0.21" size_y="0.15" size_z="0.02" on="office_desk_top"/>
  <object id="white_mug" name="mug" color="white" shape="cylinder" category="dish" x="-1.0" y="6.0" z="0.8" size_x="0.08" size_y="0.08" size_z="0.1" on="office_desk_top"/>
  <object id="library_card" name="library card" color="blue" shape="cuboid" category="personal" x="-0.6" y="6.0" z="0.751" size_x="0.085" size_y="0.054" size_z="0.002" on="office_desk_top"/>
  <object id="tape" name="roll of tape" color="transparent" shape="cylinder" category="stationery" x="1.3" y="6.3" z="0.025" size_x="0.1" size_y="0.1" size_z="0.05" on="supply_cabinet"/>
  <object id="scissors" name="scissors" color="orange" shape="cuboid" category="tool" x="1.7" y="6.3" z="0.01" size_x="0.2" size_y="0.08" size_z="0.02" on="supply_cabinet"/>
  <object id="keys" name="keys" color="silver" shape="cuboid" category="personal" x="-2.0" y="3.6" z="0.02" size_x="0.08" size_y="0.04" size_z="0.04" on="staff_locker"/>
</semantic_map>
