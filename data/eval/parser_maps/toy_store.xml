<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="toy_store" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="1.0" y="1.0" z="0" at="sales_floor"/>
  <location id="sales_floor" name="sales floor" kind="room" x="0" y="0" z="0" size_x="8" size_y="6" size_z="3"/>
  <location id="stockroom" name="stockroom" kind="room" x="6.5" y="0" z="0" size_x="5" size_y="6" size_z="3"/>
  <location id="shelf_a" name="shelf A" kind="furniture" parent="sales_floor" x="-3.5" y="1.5" z="0" size_x="0.4" size_y="1.2" size_z="1.6"/>
  <location id="shelf_a_upper" name="upper layer of shelf A" kind="layer" parent="shelf_a" x="-3.5" y="1.5" z="1.1" size_x="0.4" size_y="1.2" size_z="0.4"/>
  <location id="shelf_a_slot_1" name="slot 1 of shelf A" kind="slot" parent="shelf_a_upper" x="-3.5" y="1.1" z="1.1" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="shelf_a_slot_2" name="slot 2 of shelf A" kind="slot" parent="shelf_a_upper" x="-3.5" y="1.5" z="1.1" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="shelf_a_slot_3" name="slot 3 of shelf A" kind="slot" parent="shelf_a_upper" x="-3.5" y="1.9" z="1.1" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="shelf_a_lower" name="lower layer of shelf A" kind="layer" parent="shelf_a" x="-3.5" y="1.5" z="0.5" size_x="0.4" size_y="1.2" size_z="0.4"/>
  <location id="shelf_a_slot_4" name="slot 4 of shelf A" kind="slot" parent="shelf_a_lower" x="-3.5" y="1.1" z="0.5" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="shelf_a_slot_5" name="slot 5 of shelf A" kind="slot" parent="shelf_a_lower" x="-3.5" y="1.5" z="0.5" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="shelf_a_slot_6" name="slot 6 of shelf A" kind="slot" parent="shelf_a_lower" x="-3.5" y="1.9" z="0.5" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="shelf_b" name="shelf B" kind="furniture" parent="sales_floor" x="-3.5" y="-1.5" z="0" size_x="0.4" size_y="1.2" size_z="1.6"/>
  <location id="shelf_b_upper" name="upper layer of shelf B" kind="layer" parent="shelf_b" x="-3.5" y="-1.5" z="1.1" size_x="0.4" size_y="1.2" size_z="0.4"/>
  <location id="shelf_b_slot_1" name="slot 1 of shelf B" kind="slot" parent="shelf_b_upper" x="-3.5" y="-1.9" z="1.1" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="shelf_b_slot_2" name="slot 2 of shelf B" kind="slot" parent="shelf_b_upper" x="-3.5" y="-1.5" z="1.1" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="shelf_b_slot_3" name="slot 3 of shelf B" kind="slot" parent="shelf_b_upper" x="-3.5" y="-1.1" z="1.1" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="shelf_b_lower" name="lower layer of shelf B" kind="layer" parent="shelf_b" x="-3.5" y="-1.5" z="0.5" size_x="0.4" size_y="1.2" size_z="0.4"/>
  <location id="shelf_b_slot_4" name="slot 4 of shelf B" kind="slot" parent="shelf_b_lower" x="-3.5" y="-1.9" z="0.5" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="shelf_b_slot_5" name="slot 5 of shelf B" kind="slot" parent="shelf_b_lower" x="-3.5" y="-1.5" z="0.5" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="shelf_b_slot_6" name="slot 6 of shelf B" kind="slot" parent="shelf_b_lower" x="-3.5" y="-1.1" z="0.5" size_x="0.3" size_y="0.3" size_z="0.35"/>
  <location id="bargain_bin" name="bargain bin" kind="container" parent="sales_floor" x="-1.5" y="2.5" z="0" size_x="0.6" size_y="0.6" size_z="0.7" open="true"/>
  <location id="ball_bin" name="ball bin" kind="container" parent="sales_floor" x="-0.5" y="2.5" z="0" size_x="0.6" size_y="0.6" size_z="0.7" open="true"/>
  <location id="glass_cabinet" name="glass display cabinet" kind="container" parent="sales_floor" x="2.0" y="2.6" z="0" size_x="1.0" size_y="0.5" size_z="1.8" open="false"/>
  <location id="cabinet_position_1" name="position 1 of the display cabinet" kind="slot" parent="glass_cabinet" x="2.0" y="2.6" z="0.5" size_x="0.8" size_y="0.4" size_z="0.3"/>
  <location id="cabinet_position_2" name="position 2 of the display cabinet" kind="slot" parent="glass_cabinet" x="2.0" y="2.6" z="0.9" size_x="0.8" size_y="0.4" size_z="0.3"/>
  <location id="cabinet_position_3" name="position 3 of the display cabinet" kind="slot" parent="glass_cabinet" x="2.0" y="2.6" z="1.3" size_x="0.8" size_y="0.4" size_z="0.3"/>
  <location id="checkout_counter" name="checkout counter" kind="furniture" parent="sales_floor" x="2.5" y="-2.0" z="0" size_x="1.6" size_y="0.6" size_z="0.95"/>
  <location id="checkout_top" name="top of the checkout counter" kind="surface" parent="checkout_counter" x="2.5" y="-2.0" z="0.95" size_x="1.6" size_y="0.6" size_z="0.5"/>
  <location id="train_table" name="train table" kind="furniture" parent="sales_floor" x="0" y="0" z="0" size_x="1.2" size_y="0.8" size_z="0.6"/>
  <location id="window_display" name="window display" kind="furniture" parent="sales_floor" x="0" y="-2.6" z="0" size_x="2.0" size_y="0.5" size_z="0.4"/>
  <location id="toy_chest" name="toy chest" kind="container" parent="sales_floor" x="-1.5" y="-2.5" z="0" size_x="0.8" size_y="0.5" size_z="0.5" open="false"/>
  <location id="storage_bin" name="storage bin" kind="container" parent="stockroom" x="7.5" y="2.0" z="0" size_x="0.6" size_y="0.4" size_z="0.4" open="false"/>
  <location id="stock_rack" name="stock rack" kind="furniture" parent="stockroom" x="8.5" y="-1.0" z="0" size_x="0.5" size_y="1.5" size_z="1.2"/>
  <location id="packing_table" name="packing table" kind="furniture" parent="stockroom" x="6.0" y="-2.0" z="0" size_x="1.2" size_y="0.7" size_z="0.8"/>
  <object id="teddy_bear_1" name="teddy bear" color="brown" shape="irregular" category="plush" x="-3.5" y="1.1" z="1.225" size_x="0.2" size_y="0.15" size_z="0.25" on="shelf_a_slot_1"/>
  <object id="teddy_bear_2" name="teddy bear" color="white" shape="irregular" category="plush" x="-3.5" y="1.5" z="1.225" size_x="0.2" size_y="0.15" size_z="0.25" on="shelf_a_slot_2"/>
  <object id="jigsaw_puzzle" name="jigsaw puzzle" color="green" shape="cuboid" category="game" x="-3.5" y="1.1" z="0.53" size_x="0.25" size_y="0.2" size_z="0.06" on="shelf_a_slot_4"/>
  <object id="rattle" name="rattle" color="pink" shape="cylinder" category="baby" x="-3.5" y="1.5" z="0.575" size_x="0.05" size_y="0.05" size_z="0.15" on="shelf_a_slot_5"/>
  <object id="toy_car_1" name="toy car" color="red" shape="cuboid" category="vehicle" x="-3.5" y="-1.9" z="1.125" size_x="0.12" size_y="0.06" size_z="0.05" on="shelf_b_slot_1"/>
  <object id="drum" name="drum" color="red" shape="cylinder" category="music" x="-3.5" y="-1.5" z="1.175" size_x="0.2" size_y="0.2" size_z="0.15" on="shelf_b_slot_2"/>
  <object id="toy_car_2" name="toy car" color="blue" shape="cuboid" category="vehicle" x="-3.5" y="-1.9" z="0.525" size_x="0.12" size_y="0.06" size_z="0.05" on="shelf_b_slot_4"/>
  <object id="jump_rope" name="jump rope" color="pink" shape="irregular" category="sport" x="-3.5" y="-1.5" z="0.525" size_x="0.15" size_y="0.15" size_z="0.05" on="shelf_b_slot_5"/>
  <object id="puzzle_cube" name="puzzle cube" color="multicolor" shape="cube" category="game" x="-3.5" y="-1.1" z="0.53" size_x="0.06" size_y="0.06" size_z="0.06" on="shelf_b_slot_6"/>
  <object id="glass_marbles" name="glass marbles" color="clear" shape="cuboid" category="game" x="2.0" y="2.6" z="0.54" size_x="0.1" size_y="0.1" size_z="0.08" on="cabinet_position_1"/>
  <object id="porcelain_doll" name="porcelain doll" color="white" shape="irregular" category="collectible" x="2.0" y="2.6" z="1.04" size_x="0.12" size_y="0.1" size_z="0.28" on="cabinet_position_2"/>
  <object id="rubber_duck" name="rubber duck" color="yellow" shape="irregular" category="bath" x="-1.5" y="2.5" z="0.05" size_x="0.1" size_y="0.08" size_z="0.1" on="bargain_bin"/>
  <object id="beach_ball" name="beach ball" color="blue" shape="sphere" category="sport" x="-0.6" y="2.5" z="0.15" size_x="0.3" size_y="0.3" size_z="0.3" on="ball_bin"/>
  <object id="bouncy_ball" name="bouncy ball" color="green" shape="sphere" category="sport" x="-0.3" y="2.4" z="0.035" size_x="0.07" size_y="0.07" size_z="0.07" on="ball_bin"/>
  <object id="whistle" name="whistle" color="silver" shape="irregular" category="music" x="2.1" y="-2.0" z="0.97" size_x="0.06" size_y="0.03" size_z="0.04" on="checkout_top"/>
  <object id="stamp" name="stamp" color="black" shape="cuboid" category="craft" x="2.8" y="-2.0" z="0.98" size_x="0.05" size_y="0.05" size_z="0.06" on="checkout_top"/>
  <object id="spinning_top" name="spinning top" color="orange" shape="irregular" category="classic" x="-0.5" y="-2.6" z="0.44" size_x="0.08" size_y="0.08" size_z="0.08" on="window_display"/>
  <object id="toy_robot" name="toy robot" color="silver" shape="irregular" category="electronic" x="0.5" y="-2.6" z="0.55" size_x="0.15" size_y="0.1" size_z="0.3" on="window_display"/>
  <object id="toy_train" name="toy train" color="red" shape="cuboid" category="vehicle" x="0" y="0" z="0.65" size_x="0.3" size_y="0.08" size_z="0.1" on="train_table"/>
  <object id="board_game" name="board game" color="brown" shape="cuboid" category="game" x="-1.7" y="-2.5" z="0.04" size_x="0.4" size_y="0.3" size_z="0.08" on="toy_chest"/>
  <object id="building_blocks" name="building blocks" color="multicolor" shape="cuboid" category="construction" x="-1.2" y="-2.5" z="0.1" size_x="0.2" size_y="0.2" size_z="0.2" on="toy_chest"/>
  <object id="play_dough" name="play dough" color="yellow" shape="cylinder" category="craft" x="7.5" y="2.0" z="0.05" size_x="0.08" size_y="0.08" size_z="0.1" on="storage_bin"/>
  <object id="kite" name="kite" color="purple" shape="irregular" category="outdoor" x="8.5" y="-1.0" z="1.225" size_x="0.4" size_y="0.4" size_z="0.05" on="stock_rack"/>
  <object id="tape" name="tape" color="brown" shape="cylinder" category="supply" x="6.0" y="-2.0" z="0.825" size_x="0.1" size_y="0.1" size_z="0.05" on="packing_table"/>
</semantic_map>
