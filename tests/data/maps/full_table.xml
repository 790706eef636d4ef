<?xml version="1.0" encoding="UTF-8"?>
<semantic_map version="1" scene="full_table" frame="world" unit="m">
  <!-- Found by the property soak (fixed arm, seed 3033), objects renamed: the cup is held when an obstacle appears on s5; the box for s2 stands behind the ball. tests/run_test.cpp -->
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="table" name="table" kind="furniture" x="0.4" y="0" z="-0.7" size_x="0.35" size_y="0.7" size_z="0.7"/>
  <location id="s1" name="slot 1 of the table" kind="slot" parent="table" x="0.32" y="-0.12" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="s2" name="slot 2 of the table" kind="slot" parent="table" x="0.32" y="-0.24" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="s3" name="slot 3 of the table" kind="slot" parent="table" x="0.32" y="0" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="s4" name="slot 4 of the table" kind="slot" parent="table" x="0.32" y="0.24" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="s5" name="slot 5 of the table" kind="slot" parent="table" x="0.47" y="-0.12" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="s6" name="slot 6 of the table" kind="slot" parent="table" x="0.47" y="-0.24" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <object id="ball" name="ball" color="blue" shape="sphere" x="0.32" y="-0.24" z="0.03" size_x="0.05" size_y="0.06" size_z="0.06" on="s2"/>
  <object id="cup" name="cup" color="white" shape="cuboid" x="0.32" y="0" z="0.02" size_x="0.05" size_y="0.06" size_z="0.04" on="s3"/>
  <object id="box" name="box" color="blue" shape="sphere" x="0.47" y="-0.24" z="0.05" size_x="0.06" size_y="0.06" size_z="0.1" on="s6"/>
  <object id="can" name="can" color="yellow" shape="sphere" x="0.32" y="-0.12" z="0.05" size_x="0.06" size_y="0.06" size_z="0.1" on="s1"/>
</semantic_map>
