<?xml version="1.0" encoding="UTF-8"?>
<!-- Fixed arm at the end of an outfeed conveyor, sorting small items into two totes on stands.
     The rejects bin behind the arm has a lid. -->
<semantic_map version="1" scene="parcel_sorting" frame="world" unit="m">
  <robot id="arm" kind="fixed_manipulator" x="0" y="0" z="0.8"/>
  <location id="conveyor_end" name="end of the conveyor" kind="furniture" x="0.6" y="0" z="0"/>
  <location id="blue_tote" name="blue tote" kind="surface" x="0.05" y="0.6" z="0.45"/>
  <location id="grey_tote" name="grey tote" kind="surface" x="0.05" y="-0.6" z="0.45"/>
  <location id="rejects_bin" name="rejects bin" kind="container" x="-0.65" y="0" z="0" open="false"/>
  <object id="small_parcel" name="small parcel" color="brown" shape="cuboid" category="parcel"
          x="0.35" y="0.12" z="0.84" size_x="0.14" size_y="0.10" size_z="0.08" on="conveyor_end"/>
  <object id="padded_envelope" name="padded envelope" color="white" shape="cuboid" category="parcel"
          x="0.35" y="-0.12" z="0.81" size_x="0.14" size_y="0.10" size_z="0.02" on="conveyor_end"/>
  <object id="phone_box" name="phone box" color="black" shape="cuboid" category="parcel"
          x="0.55" y="0.12" z="0.82" size_x="0.08" size_y="0.14" size_z="0.04" on="conveyor_end"/>
  <object id="shampoo_bottle" name="bottle of shampoo" color="blue" shape="cylinder"
          x="-0.16" y="0.71" z="0.52" size_x="0.07" size_y="0.05" size_z="0.14" on="blue_tote"/>
  <object id="tape_roll" name="roll of packing tape" color="brown" shape="cylinder"
          x="0.24" y="-0.70" z="0.48" on="grey_tote"/>
</semantic_map>
