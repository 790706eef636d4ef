<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="art_classroom" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="1.5" y="-0.2" z="0" at="art_room"/>
  <!-- rooms -->
  <location id="art_room" name="art room" kind="room" x="0" y="0" z="0" size_x="8" size_y="6" size_z="3"/>
  <location id="storage_room" name="storage room" kind="room" x="6" y="0" z="0" size_x="4" size_y="4" size_z="3"/>
  <!-- easels along the back wall, each with a ledge -->
  <location id="easel_1" name="easel 1" kind="furniture" parent="art_room" x="-3" y="2.2" z="0" size_x="0.6" size_y="0.5" size_z="1.6"/>
  <location id="easel_1_ledge" name="ledge of easel 1" kind="surface" parent="easel_1" x="-3" y="2.0" z="0.9" size_x="0.6" size_y="0.15" size_z="0.6"/>
  <location id="easel_2" name="easel 2" kind="furniture" parent="art_room" x="-2" y="2.2" z="0" size_x="0.6" size_y="0.5" size_z="1.6"/>
  <location id="easel_2_ledge" name="ledge of easel 2" kind="surface" parent="easel_2" x="-2" y="2.0" z="0.9" size_x="0.6" size_y="0.15" size_z="0.6"/>
  <location id="easel_3" name="easel 3" kind="furniture" parent="art_room" x="-1" y="2.2" z="0" size_x="0.6" size_y="0.5" size_z="1.6"/>
  <location id="easel_3_ledge" name="ledge of easel 3" kind="surface" parent="easel_3" x="-1" y="2.0" z="0.9" size_x="0.6" size_y="0.15" size_z="0.6"/>
  <!-- sink counter with four numbered positions and the sink basin -->
  <location id="sink_counter" name="sink counter" kind="furniture" parent="art_room" x="3.2" y="2.5" z="0" size_x="1.6" size_y="0.6" size_z="0.9"/>
  <location id="sink_counter_position_1" name="position 1 of the sink counter" kind="slot" parent="sink_counter" x="2.55" y="2.5" z="0.9" size_x="0.2" size_y="0.2" size_z="0.35"/>
  <location id="sink_counter_position_2" name="position 2 of the sink counter" kind="slot" parent="sink_counter" x="2.8" y="2.5" z="0.9" size_x="0.2" size_y="0.2" size_z="0.35"/>
  <location id="sink_counter_position_3" name="position 3 of the sink counter" kind="slot" parent="sink_counter" x="3.05" y="2.5" z="0.9" size_x="0.2" size_y="0.2" size_z="0.35"/>
  <location id="sink_counter_position_4" name="position 4 of the sink counter" kind="slot" parent="sink_counter" x="3.3" y="2.5" z="0.9" size_x="0.2" size_y="0.2" size_z="0.35"/>
  <location id="sink" name="sink" kind="surface" parent="sink_counter" x="3.7" y="2.5" z="0.75" size_x="0.5" size_y="0.4" size_z="0.3"/>
  <location id="drying_rack" name="drying rack" kind="furniture" parent="art_room" x="1.8" y="2.6" z="0" size_x="0.8" size_y="0.4" size_z="1.0"/>
  <!-- the teacher's desk -->
  <location id="teacher_desk" name="teacher's desk" kind="furniture" parent="art_room" x="2.5" y="-2.2" z="0" size_x="1.4" size_y="0.7" size_z="0.75"/>
  <location id="teacher_desk_top" name="top of the teacher's desk" kind="surface" parent="teacher_desk" x="2.5" y="-2.2" z="0.75" size_x="1.4" size_y="0.7" size_z="0.5"/>
  <!-- pupils' desks in two rows: row 1 is desks 1-3, row 2 is desks 4-6 -->
  <location id="desk_1" name="desk 1" kind="furniture" parent="art_room" x="-2.5" y="0.5" z="0" size_x="1.0" size_y="0.6" size_z="0.72"/>
  <location id="desk_2" name="desk 2" kind="furniture" parent="art_room" x="-1.0" y="0.5" z="0" size_x="1.0" size_y="0.6" size_z="0.72"/>
  <location id="desk_3" name="desk 3" kind="furniture" parent="art_room" x="0.5" y="0.5" z="0" size_x="1.0" size_y="0.6" size_z="0.72"/>
  <location id="desk_4" name="desk 4" kind="furniture" parent="art_room" x="-2.5" y="-1.0" z="0" size_x="1.0" size_y="0.6" size_z="0.72"/>
  <location id="desk_5" name="desk 5" kind="furniture" parent="art_room" x="-1.0" y="-1.0" z="0" size_x="1.0" size_y="0.6" size_z="0.72"/>
  <location id="desk_6" name="desk 6" kind="furniture" parent="art_room" x="0.5" y="-1.0" z="0" size_x="1.0" size_y="0.6" size_z="0.72"/>
  <!-- supply shelf with two boards and numbered positions -->
  <location id="supply_shelf" name="supply shelf" kind="furniture" parent="art_room" x="-3.7" y="-1.5" z="0" size_x="0.4" size_y="1.2" size_z="1.6"/>
  <location id="bottom_shelf" name="bottom shelf" kind="layer" parent="supply_shelf" x="-3.7" y="-1.5" z="0.4" size_x="0.4" size_y="1.2" size_z="0.6"/>
  <location id="bottom_shelf_position_1" name="position 1 of the bottom shelf" kind="slot" parent="bottom_shelf" x="-3.7" y="-1.9" z="0.4" size_x="0.3" size_y="0.3" size_z="0.4"/>
  <location id="bottom_shelf_position_2" name="position 2 of the bottom shelf" kind="slot" parent="bottom_shelf" x="-3.7" y="-1.5" z="0.4" size_x="0.3" size_y="0.3" size_z="0.4"/>
  <location id="bottom_shelf_position_3" name="position 3 of the bottom shelf" kind="slot" parent="bottom_shelf" x="-3.7" y="-1.1" z="0.4" size_x="0.3" size_y="0.3" size_z="0.4"/>
  <location id="top_shelf" name="top shelf" kind="layer" parent="supply_shelf" x="-3.7" y="-1.5" z="1.2" size_x="0.4" size_y="1.2" size_z="0.35"/>
  <location id="top_shelf_position_1" name="position 1 of the top shelf" kind="slot" parent="top_shelf" x="-3.7" y="-2.0" z="1.2" size_x="0.25" size_y="0.25" size_z="0.35"/>
  <location id="top_shelf_position_2" name="position 2 of the top shelf" kind="slot" parent="top_shelf" x="-3.7" y="-1.67" z="1.2" size_x="0.25" size_y="0.25" size_z="0.35"/>
  <location id="top_shelf_position_3" name="position 3 of the top shelf" kind="slot" parent="top_shelf" x="-3.7" y="-1.34" z="1.2" size_x="0.25" size_y="0.25" size_z="0.35"/>
  <location id="top_shelf_position_4" name="position 4 of the top shelf" kind="slot" parent="top_shelf" x="-3.7" y="-1.01" z="1.2" size_x="0.25" size_y="0.25" size_z="0.35"/>
  <!-- closed containers -->
  <location id="paper_cupboard" name="paper cupboard" kind="container" parent="art_room" x="3.7" y="-0.5" z="0" size_x="0.6" size_y="0.5" size_z="1.8" open="false"/>
  <location id="paint_cupboard" name="paint cupboard" kind="container" parent="storage_room" x="7.5" y="1.2" z="0" size_x="0.8" size_y="0.5" size_z="1.8" open="false"/>
  <location id="paint_cupboard_position_1" name="position 1 of the paint cupboard" kind="slot" parent="paint_cupboard" x="7.5" y="1.2" z="0.5" size_x="0.6" size_y="0.4" size_z="0.45"/>
  <location id="paint_cupboard_position_2" name="position 2 of the paint cupboard" kind="slot" parent="paint_cupboard" x="7.5" y="1.2" z="1.1" size_x="0.6" size_y="0.4" size_z="0.45"/>
  <location id="clay_bin" name="clay bin" kind="container" parent="storage_room" x="7.4" y="-1.3" z="0" size_x="0.5" size_y="0.5" size_z="0.6" open="false"/>
  <!-- objects -->
  <object id="paint_bottle_red" name="paint bottle" color="red" shape="cylinder" category="paint" x="-3.7" y="-2.0" z="1.275" size_x="0.06" size_y="0.06" size_z="0.15" on="top_shelf_position_1"/>
  <object id="paint_bottle_blue" name="paint bottle" color="blue" shape="cylinder" category="paint" x="-3.7" y="-1.67" z="1.275" size_x="0.06" size_y="0.06" size_z="0.15" on="top_shelf_position_2"/>
  <object id="watercolor_set" name="watercolor set" color="black" shape="cuboid" category="paint" x="-3.7" y="-1.9" z="0.415" size_x="0.1" size_y="0.22" size_z="0.03" on="bottom_shelf_position_1"/>
  <object id="table_easel" name="table easel" color="brown" shape="cuboid" category="equipment" x="-3.7" y="-1.5" z="0.55" size_x="0.15" size_y="0.2" size_z="0.3" on="bottom_shelf_position_2"/>
  <object id="brush" name="brush" color="black" shape="cylinder" category="tool" x="2.55" y="2.5" z="0.91" size_x="0.02" size_y="0.18" size_z="0.02" on="sink_counter_position_1"/>
  <object id="sponge" name="sponge" color="yellow" shape="cuboid" category="cleaning" x="2.8" y="2.5" z="0.93" size_x="0.1" size_y="0.07" size_z="0.06" on="sink_counter_position_2"/>
  <object id="paper_towels" name="paper towel roll" color="white" shape="cylinder" category="cleaning" x="3.05" y="2.5" z="1.02" size_x="0.12" size_y="0.12" size_z="0.24" on="sink_counter_position_3"/>
  <object id="jar_1" name="water jar" color="blue" shape="cylinder" category="container" x="-3.15" y="2.0" z="0.96" size_x="0.08" size_y="0.08" size_z="0.12" on="easel_1_ledge"/>
  <object id="canvas" name="canvas" color="white" shape="cuboid" category="paper" x="-2.9" y="2.0" z="1.1" size_x="0.3" size_y="0.03" size_z="0.4" on="easel_1_ledge"/>
  <object id="palette" name="palette" color="white" shape="cuboid" category="tool" x="-2.0" y="2.0" z="0.91" size_x="0.3" size_y="0.1" size_z="0.02" on="easel_2_ledge"/>
  <object id="jar_2" name="water jar" color="green" shape="cylinder" category="container" x="-1.0" y="2.0" z="0.96" size_x="0.08" size_y="0.08" size_z="0.12" on="easel_3_ledge"/>
  <object id="glue_stick" name="glue stick" color="purple" shape="cylinder" category="supply" x="-2.5" y="0.5" z="0.77" size_x="0.03" size_y="0.03" size_z="0.1" on="desk_1"/>
  <object id="glue" name="glue" color="white" shape="cylinder" category="supply" x="-1.2" y="0.5" z="0.78" size_x="0.05" size_y="0.05" size_z="0.12" on="desk_2"/>
  <object id="sketchbook_2" name="sketchbook" color="orange" shape="cuboid" category="paper" x="-0.8" y="0.5" z="0.73" size_x="0.3" size_y="0.21" size_z="0.02" on="desk_2"/>
  <object id="crayon_box" name="box of crayons" color="yellow" shape="cuboid" category="supply" x="0.5" y="0.5" z="0.735" size_x="0.15" size_y="0.1" size_z="0.03" on="desk_3"/>
  <object id="stamp" name="stamp" color="red" shape="cuboid" category="tool" x="-2.5" y="-1.0" z="0.75" size_x="0.05" size_y="0.05" size_z="0.06" on="desk_4"/>
  <object id="sketchbook_1" name="sketchbook" color="green" shape="cuboid" category="paper" x="-1.0" y="-1.0" z="0.73" size_x="0.3" size_y="0.21" size_z="0.02" on="desk_5"/>
  <object id="charcoal" name="charcoal stick" color="black" shape="cylinder" category="supply" x="0.5" y="-1.0" z="0.73" size_x="0.1" size_y="0.02" size_z="0.02" on="desk_6"/>
  <object id="tape" name="tape" color="grey" shape="cylinder" category="supply" x="2.2" y="-2.2" z="0.775" size_x="0.1" size_y="0.1" size_z="0.05" on="teacher_desk_top"/>
  <object id="scissors" name="scissors" color="blue" shape="cuboid" category="tool" x="2.5" y="-2.2" z="0.76" size_x="0.08" size_y="0.18" size_z="0.02" on="teacher_desk_top"/>
  <object id="set_square" name="set square" color="transparent" shape="cuboid" category="tool" x="2.85" y="-2.2" z="0.755" size_x="0.2" size_y="0.15" size_z="0.01" on="teacher_desk_top"/>
  <object id="drawing_paper" name="stack of drawing paper" color="white" shape="cuboid" category="paper" x="3.7" y="-0.5" z="0.03" size_x="0.42" size_y="0.3" size_z="0.06" on="paper_cupboard"/>
  <object id="spray_bottle" name="spray bottle" color="green" shape="cylinder" category="cleaning" x="7.5" y="1.2" z="0.625" size_x="0.08" size_y="0.08" size_z="0.25" on="paint_cupboard_position_1"/>
  <object id="clay" name="lump of clay" color="grey" shape="sphere" category="supply" x="7.4" y="-1.3" z="0.075" size_x="0.15" size_y="0.15" size_z="0.15" on="clay_bin"/>
</semantic_map>
