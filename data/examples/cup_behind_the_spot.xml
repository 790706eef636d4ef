<?xml version="1.0" encoding="UTF-8"?>
<!-- The cup to hold stands right behind the spot the plate must take: placed first, the plate
     blocks the cup; held first, the cup keeps the hand from the plate. The task needs a step no
     goal asks for (docs/verdicts.md): llmbt run --goals "Holding(cup); On(plate, front)" -->
<semantic_map version="1" scene="cup_behind_the_spot" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="table" name="table" kind="furniture" x="0.4" y="0" z="-0.7" size_x="0.35" size_y="0.7" size_z="0.7"/>
  <location id="front" name="front spot" kind="slot" parent="table" x="0.32" y="-0.12" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="back" name="back spot" kind="slot" parent="table" x="0.47" y="-0.12" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="side" name="side spot" kind="slot" parent="table" x="0.32" y="0.24" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <location id="side_back" name="back side spot" kind="slot" parent="table" x="0.47" y="0.24" z="0" size_x="0.1" size_y="0.1" size_z="0.12"/>
  <object id="cup" name="cup" color="white" shape="cylinder" x="0.47" y="-0.12" z="0.03" size_x="0.06" size_y="0.06" size_z="0.06" on="back"/>
  <object id="plate" name="plate" color="blue" shape="cuboid" x="0.32" y="0.24" z="0.03" size_x="0.06" size_y="0.06" size_z="0.06" on="side"/>
</semantic_map>
