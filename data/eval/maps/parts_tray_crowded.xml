<?xml version="1.0" encoding="UTF-8"?>
<!-- Fixed arm beside a workshop bench. A small parts tray on a wall bracket next to the arm
     already holds two items and has no room for a third. Sizes given where the defaults are wrong. -->
<semantic_map version="1" scene="workshop_parts_tray" frame="world" unit="m">
  <robot id="arm" kind="fixed_manipulator" x="0" y="0" z="0.74"/>
  <location id="workbench" name="workbench" kind="furniture" x="0.5" y="0" z="0"
            size_x="0.5" size_y="0.9" size_z="0.74"/>
  <location id="parts_tray" name="small parts tray" kind="surface" x="0.05" y="-0.5" z="0.80"
            size_x="0.30" size_y="0.16" size_z="0.20"/>
  <object id="screw_box" name="box of screws" color="grey" shape="cuboid" category="part"
          x="-0.02" y="-0.5" z="0.825" size_x="0.10" size_y="0.10" size_z="0.05" on="parts_tray"/>
  <object id="tape_roll" name="roll of insulating tape" color="black" shape="cylinder" category="part"
          x="0.12" y="-0.5" z="0.825" size_x="0.10" size_y="0.10" size_z="0.05" on="parts_tray"/>
  <object id="glue_bottle" name="bottle of glue" color="white" shape="cylinder"
          x="0.35" y="0.25" z="0.79" size_x="0.05" size_y="0.05" size_z="0.10" on="workbench"/>
  <object id="washer_box" name="box of washers" color="blue" shape="cuboid" category="part"
          x="0.4" y="-0.2" z="0.76" size_x="0.08" size_y="0.08" size_z="0.04" on="workbench"/>
  <object id="wire_spool" name="spool of wire" color="red" shape="cylinder" category="part"
          x="0.6" y="0.2" z="0.765" size_x="0.08" size_y="0.08" size_z="0.05" on="workbench"/>
  <object id="tape_measure" name="tape measure" color="yellow" shape="cuboid" category="tool"
          x="0.6" y="-0.25" z="0.77" on="workbench"/>
</semantic_map>
