<?xml version="1.0" encoding="UTF-8"?>
<!-- Biology lab with a sample fridge (a small side bench next to it), a reagent shelf, a lab
     bench and a cart; deliveries are left on the corridor floor. -->
<semantic_map version="1" scene="bio_lab" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0" y="0" z="0" at="lab"/>
  <location id="lab" name="lab" kind="room" x="0" y="0" z="0"/>
  <location id="corridor" name="corridor" kind="room" x="0" y="4.5" z="0"/>
  <location id="lab_bench" name="lab bench" kind="furniture" parent="lab" x="1.2" y="1.2" z="0"/>
  <location id="reagent_shelf" name="reagent shelf" kind="furniture" parent="lab" x="-1.5" y="1.2" z="0"/>
  <location id="lower_shelf" name="lower reagent shelf" kind="layer" parent="reagent_shelf" x="-1.5" y="1.2" z="0.5"/>
  <location id="upper_shelf" name="upper reagent shelf" kind="layer" parent="reagent_shelf" x="-1.5" y="1.2" z="1.0"/>
  <location id="sample_fridge" name="sample fridge" kind="container" parent="lab" x="-1.5" y="-1.3" z="0" open="false"/>
  <location id="side_bench" name="side bench" kind="furniture" parent="lab" x="-0.6" y="-1.4" z="0"/>
  <location id="lab_cart" name="lab cart" kind="furniture" parent="lab" x="1.2" y="-1.2" z="0"/>
  <object id="tube_rack" name="rack of sample tubes" color="white" shape="cuboid" category="sample"
          x="-1.6" y="-1.3" z="0.44" size_x="0.16" size_y="0.06" size_z="0.08" on="sample_fridge"/>
  <object id="enzyme_box" name="box of enzymes" color="blue" shape="cuboid" category="reagent"
          x="-1.35" y="-1.2" z="0.43" size_x="0.10" size_y="0.08" size_z="0.06" on="sample_fridge"/>
  <object id="beaker" name="glass beaker" color="clear" shape="cylinder" category="glassware"
          x="1.0" y="1.3" z="0.945" size_x="0.07" size_y="0.07" size_z="0.09" on="lab_bench"/>
  <object id="lab_timer" name="lab timer" color="white" shape="cuboid"
          x="1.3" y="1.3" z="0.915" size_x="0.07" size_y="0.07" size_z="0.03" on="lab_bench"/>
  <object id="buffer_bottle" name="bottle of buffer" color="clear" shape="cylinder" category="reagent"
          x="-1.75" y="1.2" z="0.59" size_x="0.08" size_y="0.08" size_z="0.18" on="lower_shelf"/>
  <object id="tip_box" name="box of pipette tips" color="orange" shape="cuboid"
          x="-1.75" y="1.2" z="1.03" size_x="0.12" size_y="0.08" size_z="0.06" on="upper_shelf"/>
  <object id="marker_pen" name="marker pen" color="black" shape="cylinder"
          x="1.45" y="-1.3" z="0.83" on="lab_cart"/>
  <object id="delivery_box" name="delivery box" color="brown" shape="cuboid"
          x="0.3" y="4.5" z="0.05" size_x="0.16" size_y="0.12" size_z="0.10" on="corridor"/>
</semantic_map>
