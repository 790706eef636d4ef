<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="greenhouse" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="5.0" y="-0.5" z="0" at="potting_shed"/>

  <!-- areas -->
  <location id="greenhouse" name="greenhouse" kind="room" x="0" y="0" z="0" size_x="6" size_y="4" size_z="2.5"/>
  <location id="potting_shed" name="potting shed" kind="room" x="5.5" y="0" z="0" size_x="4" size_y="4" size_z="2.4"/>
  <location id="patio" name="patio" kind="room" x="0" y="-4.5" z="0" size_x="6" size_y="4" size_z="2.5"/>

  <!-- greenhouse: growing table with six numbered slots -->
  <location id="growing_table" name="growing table" kind="furniture" parent="greenhouse" x="-1.5" y="1.2" z="0" size_x="1.8" size_y="0.6" size_z="0.8"/>
  <location id="grow_slot_1" name="slot 1 of the growing table" kind="slot" parent="growing_table" x="-2.25" y="1.2" z="0.8" size_x="0.25" size_y="0.25" size_z="0.5"/>
  <location id="grow_slot_2" name="slot 2 of the growing table" kind="slot" parent="growing_table" x="-1.95" y="1.2" z="0.8" size_x="0.25" size_y="0.25" size_z="0.5"/>
  <location id="grow_slot_3" name="slot 3 of the growing table" kind="slot" parent="growing_table" x="-1.65" y="1.2" z="0.8" size_x="0.25" size_y="0.25" size_z="0.5"/>
  <location id="grow_slot_4" name="slot 4 of the growing table" kind="slot" parent="growing_table" x="-1.35" y="1.2" z="0.8" size_x="0.25" size_y="0.25" size_z="0.5"/>
  <location id="grow_slot_5" name="slot 5 of the growing table" kind="slot" parent="growing_table" x="-1.05" y="1.2" z="0.8" size_x="0.25" size_y="0.25" size_z="0.5"/>
  <location id="grow_slot_6" name="slot 6 of the growing table" kind="slot" parent="growing_table" x="-0.75" y="1.2" z="0.8" size_x="0.25" size_y="0.25" size_z="0.5"/>

  <!-- greenhouse: tray rack with two layers of three slots -->
  <location id="tray_rack" name="tray rack" kind="furniture" parent="greenhouse" x="1.5" y="1.5" z="0" size_x="1.2" size_y="0.5" size_z="1.4"/>
  <location id="rack_layer_1" name="layer 1 of the tray rack" kind="layer" parent="tray_rack" x="1.5" y="1.5" z="0.4" size_x="1.2" size_y="0.5" size_z="0.45"/>
  <location id="rack_slot_11" name="slot 1 of layer 1" kind="slot" parent="rack_layer_1" x="1.1" y="1.5" z="0.4" size_x="0.38" size_y="0.45" size_z="0.4"/>
  <location id="rack_slot_12" name="slot 2 of layer 1" kind="slot" parent="rack_layer_1" x="1.5" y="1.5" z="0.4" size_x="0.38" size_y="0.45" size_z="0.4"/>
  <location id="rack_slot_13" name="slot 3 of layer 1" kind="slot" parent="rack_layer_1" x="1.9" y="1.5" z="0.4" size_x="0.38" size_y="0.45" size_z="0.4"/>
  <location id="rack_layer_2" name="layer 2 of the tray rack" kind="layer" parent="tray_rack" x="1.5" y="1.5" z="0.9" size_x="1.2" size_y="0.5" size_z="0.45"/>
  <location id="rack_slot_21" name="slot 1 of layer 2" kind="slot" parent="rack_layer_2" x="1.1" y="1.5" z="0.9" size_x="0.38" size_y="0.45" size_z="0.4"/>
  <location id="rack_slot_22" name="slot 2 of layer 2" kind="slot" parent="rack_layer_2" x="1.5" y="1.5" z="0.9" size_x="0.38" size_y="0.45" size_z="0.4"/>
  <location id="rack_slot_23" name="slot 3 of layer 2" kind="slot" parent="rack_layer_2" x="1.9" y="1.5" z="0.9" size_x="0.38" size_y="0.45" size_z="0.4"/>

  <!-- greenhouse: heated propagator with a lid (closed) -->
  <location id="propagator" name="propagator" kind="container" parent="greenhouse" x="-1.0" y="-1.2" z="0" size_x="0.6" size_y="0.45" size_z="0.8" open="false"/>

  <!-- potting shed -->
  <location id="potting_bench" name="potting bench" kind="furniture" parent="potting_shed" x="5.5" y="1.4" z="0" size_x="1.6" size_y="0.6" size_z="0.9"/>
  <location id="bench_top" name="top of the potting bench" kind="surface" parent="potting_bench" x="5.5" y="1.4" z="0.9" size_x="1.6" size_y="0.6" size_z="0.5"/>
  <location id="tool_cabinet" name="tool cabinet" kind="container" parent="potting_shed" x="7.0" y="-1.0" z="0" size_x="0.8" size_y="0.5" size_z="1.8" open="false"/>

  <!-- patio -->
  <location id="garden_table" name="garden table" kind="furniture" parent="patio" x="-1.0" y="-4.0" z="0" size_x="1.0" size_y="1.0" size_z="0.72"/>
  <location id="garden_bench" name="garden bench" kind="furniture" parent="patio" x="1.5" y="-5.5" z="0" size_x="1.5" size_y="0.5" size_z="0.45"/>
  <location id="compost_bin" name="compost bin" kind="container" parent="patio" x="2.5" y="-3.2" z="0" size_x="0.6" size_y="0.6" size_z="0.9" open="true"/>

  <!-- objects: growing table -->
  <object id="red_pot" name="flower pot" color="red" shape="cylinder" category="pot" x="-2.25" y="1.2" z="0.865" size_x="0.14" size_y="0.14" size_z="0.13" on="grow_slot_1"/>
  <object id="blue_pot" name="flower pot" color="blue" shape="cylinder" category="pot" x="-1.95" y="1.2" z="0.865" size_x="0.14" size_y="0.14" size_z="0.13" on="grow_slot_2"/>
  <object id="tomato_seedling" name="tomato seedling" color="green" shape="cylinder" category="plant" x="-1.65" y="1.2" z="0.925" size_x="0.1" size_y="0.1" size_z="0.25" on="grow_slot_3"/>
  <object id="basil" name="basil plant" color="green" shape="cylinder" category="plant" x="-1.35" y="1.2" z="0.9" size_x="0.12" size_y="0.12" size_z="0.2" on="grow_slot_4"/>
  <object id="thermometer" name="thermometer" color="red" shape="cuboid" category="tool" x="-1.05" y="1.2" z="0.9" size_x="0.04" size_y="0.02" size_z="0.2" on="grow_slot_5"/>

  <!-- objects: tray rack -->
  <object id="black_tray" name="seed tray" color="black" shape="cuboid" category="tray" x="1.1" y="1.5" z="0.43" size_x="0.35" size_y="0.22" size_z="0.06" on="rack_slot_11"/>
  <object id="fertilizer" name="fertilizer" color="blue" shape="cylinder" category="supply" x="1.5" y="1.5" z="0.525" size_x="0.1" size_y="0.1" size_z="0.25" on="rack_slot_12"/>
  <object id="cover" name="cover" color="white" shape="cuboid" category="supply" x="1.1" y="1.5" z="0.975" size_x="0.3" size_y="0.2" size_z="0.15" on="rack_slot_21"/>
  <object id="spray_bottle" name="spray bottle" color="white" shape="cylinder" category="tool" x="1.5" y="1.5" z="1.025" size_x="0.08" size_y="0.08" size_z="0.25" on="rack_slot_22"/>
  <object id="seed_packet" name="packet of seeds" color="yellow" shape="cuboid" category="supply" x="1.9" y="1.5" z="0.975" size_x="0.1" size_y="0.02" size_z="0.15" on="rack_slot_23"/>

  <!-- objects: inside the closed propagator -->
  <object id="green_tray" name="seed tray" color="green" shape="cuboid" category="tray" x="-1.0" y="-1.2" z="0.03" size_x="0.35" size_y="0.22" size_z="0.06" on="propagator"/>

  <!-- objects: potting bench -->
  <object id="green_can" name="watering can" color="green" shape="cylinder" category="tool" x="4.95" y="1.4" z="1.025" size_x="0.3" size_y="0.15" size_z="0.25" on="bench_top"/>
  <object id="trowel" name="trowel" color="grey" shape="cuboid" category="tool" x="5.45" y="1.25" z="0.925" size_x="0.28" size_y="0.08" size_z="0.05" on="bench_top"/>
  <object id="soil_bag" name="bag of potting soil" color="brown" shape="cuboid" category="supply" x="6.0" y="1.4" z="1.05" size_x="0.35" size_y="0.2" size_z="0.3" on="bench_top"/>
  <object id="plant_labels" name="plant labels" color="white" shape="cuboid" category="supply" x="5.5" y="1.55" z="0.915" size_x="0.1" size_y="0.05" size_z="0.03" on="bench_top"/>

  <!-- objects: inside the closed tool cabinet -->
  <object id="shears" name="pruning shears" color="red" shape="cuboid" category="tool" x="6.85" y="-1.0" z="0.015" size_x="0.2" size_y="0.06" size_z="0.03" on="tool_cabinet"/>
  <object id="gloves" name="gardening gloves" color="yellow" shape="cuboid" category="tool" x="7.15" y="-1.0" z="0.025" size_x="0.25" size_y="0.12" size_z="0.05" on="tool_cabinet"/>

  <!-- objects: patio -->
  <object id="grey_can" name="watering can" color="grey" shape="cylinder" category="tool" x="-1.2" y="-4.0" z="0.845" size_x="0.3" size_y="0.15" size_z="0.25" on="garden_table"/>
  <object id="hose_nozzle" name="hose nozzle" color="orange" shape="cuboid" category="tool" x="-1.0" y="-4.3" z="0.745" size_x="0.15" size_y="0.05" size_z="0.05" on="garden_table"/>
  <object id="kneeling_pad" name="kneeling pad" color="blue" shape="cuboid" category="supply" x="-0.8" y="-3.7" z="0.74" size_x="0.4" size_y="0.25" size_z="0.04" on="garden_table"/>
  <object id="stand" name="stand" color="black" shape="cuboid" category="decor" x="1.5" y="-5.5" z="0.65" size_x="0.3" size_y="0.3" size_z="0.4" on="garden_bench"/>
</semantic_map>
