<?xml version="1.0" encoding="UTF-8"?>
<!-- The tables of two_tables.xml, positions only. -->
<semantic_map version="1" scene="two_tables" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="table" name="table" kind="furniture" x="0.45" y="-0.3" z="0"/>
  <location id="low_table" name="low table" kind="furniture" x="0.5" y="0.3" z="0"/>
</semantic_map>
