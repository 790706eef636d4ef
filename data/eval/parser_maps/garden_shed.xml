<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="garden_shed" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0" y="0" z="0" at="shed"/>

  <!-- rooms -->
  <location id="shed" name="shed" kind="room" x="0" y="0" z="0" size_x="5" size_y="4" size_z="2.5"/>
  <location id="greenhouse" name="greenhouse" kind="room" x="5.5" y="0" z="0" size_x="5" size_y="4" size_z="2.8"/>
  <location id="patio" name="patio" kind="room" x="0" y="4" z="0" size_x="5" size_y="3" size_z="3"/>

  <!-- shed: potting bench with six numbered slots -->
  <location id="potting_bench" name="potting bench" kind="furniture" parent="shed" x="1.5" y="1.4" z="0" size_x="1.8" size_y="0.6" size_z="0.9"/>
  <location id="bench_slot_1" name="slot 1 of the potting bench" kind="slot" parent="potting_bench" x="0.75" y="1.4" z="0.9" size_x="0.28" size_y="0.28" size_z="0.4"/>
  <location id="bench_slot_2" name="slot 2 of the potting bench" kind="slot" parent="potting_bench" x="1.05" y="1.4" z="0.9" size_x="0.28" size_y="0.28" size_z="0.4"/>
  <location id="bench_slot_3" name="slot 3 of the potting bench" kind="slot" parent="potting_bench" x="1.35" y="1.4" z="0.9" size_x="0.28" size_y="0.28" size_z="0.4"/>
  <location id="bench_slot_4" name="slot 4 of the potting bench" kind="slot" parent="potting_bench" x="1.65" y="1.4" z="0.9" size_x="0.28" size_y="0.28" size_z="0.4"/>
  <location id="bench_slot_5" name="slot 5 of the potting bench" kind="slot" parent="potting_bench" x="1.95" y="1.4" z="0.9" size_x="0.28" size_y="0.28" size_z="0.4"/>
  <location id="bench_slot_6" name="slot 6 of the potting bench" kind="slot" parent="potting_bench" x="2.25" y="1.4" z="0.9" size_x="0.28" size_y="0.28" size_z="0.4"/>

  <!-- shed: tool wall with six hooks -->
  <location id="tool_wall" name="tool wall" kind="furniture" parent="shed" x="-1.5" y="1.8" z="0" size_x="1.5" size_y="0.2" size_z="1.4"/>
  <location id="hook_1" name="hook 1" kind="slot" parent="tool_wall" x="-2.1" y="1.8" z="1.4" size_x="0.22" size_y="0.2" size_z="0.7"/>
  <location id="hook_2" name="hook 2" kind="slot" parent="tool_wall" x="-1.86" y="1.8" z="1.4" size_x="0.22" size_y="0.2" size_z="0.7"/>
  <location id="hook_3" name="hook 3" kind="slot" parent="tool_wall" x="-1.62" y="1.8" z="1.4" size_x="0.22" size_y="0.2" size_z="0.7"/>
  <location id="hook_4" name="hook 4" kind="slot" parent="tool_wall" x="-1.38" y="1.8" z="1.4" size_x="0.22" size_y="0.2" size_z="0.7"/>
  <location id="hook_5" name="hook 5" kind="slot" parent="tool_wall" x="-1.14" y="1.8" z="1.4" size_x="0.22" size_y="0.2" size_z="0.7"/>
  <location id="hook_6" name="hook 6" kind="slot" parent="tool_wall" x="-0.9" y="1.8" z="1.4" size_x="0.22" size_y="0.2" size_z="0.7"/>

  <!-- shed: a shelf with two boards -->
  <location id="shed_shelf" name="shed shelf" kind="furniture" parent="shed" x="-2.2" y="-0.8" z="0" size_x="0.4" size_y="1.2" size_z="1.6"/>
  <location id="lower_shelf" name="lower shelf" kind="layer" parent="shed_shelf" x="-2.2" y="-0.8" z="0.5" size_x="0.4" size_y="1.2" size_z="0.6"/>
  <location id="upper_shelf" name="upper shelf" kind="layer" parent="shed_shelf" x="-2.2" y="-0.8" z="1.2" size_x="0.4" size_y="1.2" size_z="0.4"/>

  <!-- shed: closed containers -->
  <location id="cabinet" name="locked cabinet" kind="container" parent="shed" x="-0.5" y="-1.7" z="0" size_x="0.8" size_y="0.5" size_z="1.8" open="false"/>
  <location id="cabinet_slot_1" name="slot 1 of the cabinet" kind="slot" parent="cabinet" x="-0.5" y="-1.7" z="0.6" size_x="0.6" size_y="0.4" size_z="0.4"/>
  <location id="cabinet_slot_2" name="slot 2 of the cabinet" kind="slot" parent="cabinet" x="-0.5" y="-1.7" z="1.2" size_x="0.6" size_y="0.4" size_z="0.4"/>
  <location id="tool_chest" name="tool chest" kind="container" parent="shed" x="1.0" y="-1.6" z="0" size_x="0.8" size_y="0.5" size_z="0.6" open="false"/>
  <location id="seed_bin" name="seed bin" kind="container" parent="shed" x="2.0" y="-1.6" z="0" size_x="0.5" size_y="0.4" size_z="0.5" open="false"/>

  <!-- greenhouse -->
  <location id="seedling_rack" name="seedling rack" kind="furniture" parent="greenhouse" x="4.0" y="1.6" z="0" size_x="1.2" size_y="0.4" size_z="1.5"/>
  <location id="rack_bottom" name="bottom layer of the rack" kind="layer" parent="seedling_rack" x="4.0" y="1.6" z="0.5" size_x="1.2" size_y="0.4" size_z="0.5"/>
  <location id="rack_top" name="top layer of the rack" kind="layer" parent="seedling_rack" x="4.0" y="1.6" z="1.1" size_x="1.2" size_y="0.4" size_z="0.4"/>
  <location id="greenhouse_table" name="greenhouse table" kind="furniture" parent="greenhouse" x="6.0" y="0" z="0" size_x="1.5" size_y="0.8" size_z="0.85"/>

  <!-- patio -->
  <location id="garden_bench" name="garden bench" kind="furniture" parent="patio" x="-1.5" y="4.8" z="0" size_x="1.4" size_y="0.5" size_z="0.45"/>
  <location id="wheelbarrow" name="wheelbarrow" kind="container" parent="patio" x="1.0" y="3.5" z="0" size_x="0.7" size_y="1.2" size_z="0.6" open="true"/>
  <location id="planter_box" name="planter box" kind="furniture" parent="patio" x="1.5" y="5.0" z="0" size_x="1.6" size_y="0.5" size_z="0.5"/>
  <location id="planter_position_1" name="position 1 of the planter box" kind="slot" parent="planter_box" x="0.9" y="5.0" z="0.5" size_x="0.3" size_y="0.3" size_z="0.5"/>
  <location id="planter_position_2" name="position 2 of the planter box" kind="slot" parent="planter_box" x="1.3" y="5.0" z="0.5" size_x="0.3" size_y="0.3" size_z="0.5"/>
  <location id="planter_position_3" name="position 3 of the planter box" kind="slot" parent="planter_box" x="1.7" y="5.0" z="0.5" size_x="0.3" size_y="0.3" size_z="0.5"/>
  <location id="planter_position_4" name="position 4 of the planter box" kind="slot" parent="planter_box" x="2.1" y="5.0" z="0.5" size_x="0.3" size_y="0.3" size_z="0.5"/>

  <!-- objects: potting bench -->
  <object id="seed_tray_green" name="seed tray" color="green" shape="cuboid" category="container" x="0.75" y="1.4" z="0.93" size_x="0.24" size_y="0.2" size_z="0.06" on="bench_slot_1"/>
  <object id="seed_tray_black" name="seed tray" color="black" shape="cuboid" category="container" x="1.05" y="1.4" z="0.93" size_x="0.24" size_y="0.2" size_z="0.06" on="bench_slot_2"/>
  <object id="pot_orange" name="flower pot" color="orange" shape="cylinder" category="pot" x="1.35" y="1.4" z="0.97" size_x="0.15" size_y="0.15" size_z="0.14" on="bench_slot_3"/>
  <object id="soil_bag" name="bag of potting soil" color="brown" shape="cuboid" category="supply" x="1.95" y="1.4" z="1.05" size_x="0.22" size_y="0.12" size_z="0.3" on="bench_slot_5"/>

  <!-- objects: tool wall -->
  <object id="saw" name="saw" color="grey" shape="cuboid" category="tool" x="-2.1" y="1.8" z="1.65" size_x="0.2" size_y="0.02" size_z="0.5" on="hook_1"/>
  <object id="rake" name="rake" color="green" shape="cuboid" category="tool" x="-1.86" y="1.8" z="1.7" size_x="0.2" size_y="0.05" size_z="0.6" on="hook_2"/>
  <object id="shears" name="pruning shears" color="red" shape="cuboid" category="tool" x="-1.38" y="1.8" z="1.44" size_x="0.2" size_y="0.05" size_z="0.08" on="hook_4"/>
  <object id="gloves" name="pair of gloves" color="yellow" shape="cuboid" category="clothing" x="-0.9" y="1.8" z="1.525" size_x="0.15" size_y="0.05" size_z="0.25" on="hook_6"/>

  <!-- objects: shed shelf -->
  <object id="twine" name="ball of twine" color="brown" shape="sphere" category="supply" x="-2.2" y="-1.1" z="1.25" size_x="0.1" size_y="0.1" size_z="0.1" on="upper_shelf"/>
  <object id="cabinet_key" name="cabinet key" color="silver" shape="cuboid" category="key" x="-2.2" y="-0.6" z="1.205" size_x="0.06" size_y="0.02" size_z="0.01" on="upper_shelf"/>
  <object id="pot_black" name="flower pot" color="black" shape="cylinder" category="pot" x="-2.2" y="-1.1" z="0.57" size_x="0.15" size_y="0.15" size_z="0.14" on="lower_shelf"/>
  <object id="can_green" name="watering can" color="green" shape="cuboid" category="tool" x="-2.2" y="-0.5" z="0.65" size_x="0.35" size_y="0.15" size_z="0.3" on="lower_shelf"/>

  <!-- objects: inside the closed containers -->
  <object id="weed_killer" name="bottle of weed killer" color="blue" shape="cylinder" category="chemical" x="-0.5" y="-1.7" z="0.725" size_x="0.08" size_y="0.08" size_z="0.25" on="cabinet_slot_1"/>
  <object id="file" name="file" color="grey" shape="cuboid" category="tool" x="0.85" y="-1.6" z="0.01" size_x="0.25" size_y="0.03" size_z="0.02" on="tool_chest"/>
  <object id="level" name="level" color="yellow" shape="cuboid" category="tool" x="1.15" y="-1.6" z="0.025" size_x="0.4" size_y="0.05" size_z="0.05" on="tool_chest"/>
  <object id="seeds_green" name="seed packet" color="green" shape="cuboid" category="seeds" x="1.9" y="-1.6" z="0.075" size_x="0.1" size_y="0.01" size_z="0.15" on="seed_bin"/>
  <object id="seeds_red" name="seed packet" color="red" shape="cuboid" category="seeds" x="2.1" y="-1.6" z="0.075" size_x="0.1" size_y="0.01" size_z="0.15" on="seed_bin"/>

  <!-- objects: greenhouse -->
  <object id="plant" name="plant" color="green" shape="cylinder" category="plant" x="3.8" y="1.6" z="1.25" size_x="0.2" size_y="0.2" size_z="0.3" on="rack_top"/>
  <object id="can_blue" name="watering can" color="blue" shape="cuboid" category="tool" x="4.2" y="1.6" z="0.65" size_x="0.35" size_y="0.15" size_z="0.3" on="rack_bottom"/>
  <object id="trowel" name="hand trowel" color="silver" shape="cuboid" category="tool" x="5.8" y="0" z="0.87" size_x="0.3" size_y="0.08" size_z="0.04" on="greenhouse_table"/>
  <object id="spray_bottle" name="spray bottle" color="white" shape="cylinder" category="supply" x="6.3" y="0.1" z="0.975" size_x="0.08" size_y="0.08" size_z="0.25" on="greenhouse_table"/>

  <!-- objects: patio -->
  <object id="kneeling_pad" name="kneeling pad" color="blue" shape="cuboid" category="supply" x="-1.5" y="4.8" z="0.47" size_x="0.4" size_y="0.3" size_z="0.04" on="garden_bench"/>
  <object id="mulch_bag" name="bag of mulch" color="black" shape="cuboid" category="supply" x="1.0" y="3.5" z="0.075" size_x="0.4" size_y="0.3" size_z="0.15" on="wheelbarrow"/>
  <object id="lavender" name="lavender" color="purple" shape="cylinder" category="plant" x="0.9" y="5.0" z="0.65" size_x="0.2" size_y="0.2" size_z="0.3" on="planter_position_1"/>
</semantic_map>
