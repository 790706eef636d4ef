<?xml version="1.0" encoding="UTF-8"?>
<!-- Fixed arm on a pedestal (flange at bench height) at the electronics assembly bench.
     Component shelf to its left; the storage rack by the far wall is out of the arm's reach. -->
<semantic_map version="1" scene="electronics_bench" frame="world" unit="m">
  <robot id="arm" kind="fixed_manipulator" x="0" y="0" z="0.75"/>
  <location id="assembly_bench" name="assembly bench" kind="furniture" x="0.5" y="0" z="0"/>
  <location id="component_shelf" name="component shelf" kind="furniture" x="0" y="0.65" z="0"/>
  <location id="lower_shelf" name="lower shelf" kind="layer" parent="component_shelf" x="0" y="0.65" z="0.45"/>
  <location id="upper_shelf" name="upper shelf" kind="layer" parent="component_shelf" x="0" y="0.65" z="0.85"/>
  <location id="storage_rack" name="storage rack" kind="furniture" x="-1.6" y="0.8" z="0"/>
  <object id="circuit_board" name="circuit board" color="green" shape="cuboid" category="part"
          x="0.2" y="0.13" z="0.76" size_x="0.10" size_y="0.16" size_z="0.02" on="assembly_bench"/>
  <object id="multimeter" name="multimeter" color="yellow" shape="cuboid" category="tool"
          x="0.42" y="0.13" z="0.775" size_x="0.09" size_y="0.15" size_z="0.05" on="assembly_bench"/>
  <object id="solder_spool" name="spool of solder" color="grey" shape="cylinder" category="part"
          x="0.62" y="0.13" z="0.775" size_x="0.06" size_y="0.06" size_z="0.05" on="assembly_bench"/>
  <object id="screwdriver" name="small screwdriver" color="red" shape="cylinder" category="tool"
          x="0.8" y="0.13" z="0.76" size_x="0.02" size_y="0.15" size_z="0.02" on="assembly_bench"/>
  <object id="resistor_box" name="box of resistors" color="blue" shape="cuboid" category="part"
          x="-0.3" y="0.65" z="0.475" size_x="0.12" size_y="0.08" size_z="0.05" on="lower_shelf"/>
  <object id="usb_cable" name="usb cable" color="black" shape="cuboid"
          x="-0.3" y="0.65" z="0.865" size_x="0.10" size_y="0.10" size_z="0.03" on="upper_shelf"/>
  <object id="flux_pen" name="flux pen" color="white" shape="cylinder"
          x="-0.1" y="0.65" z="0.88" on="upper_shelf"/>
</semantic_map>
