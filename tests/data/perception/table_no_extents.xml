<?xml version="1.0" encoding="UTF-8"?>
<!-- The table of table_six.xml written by hand: where it is, not how big. -->
<semantic_map version="1" scene="table" frame="world" unit="m">
  <robot id="robot" kind="fixed_manipulator" x="0" y="0" z="0"/>
  <location id="table" name="table" kind="furniture" x="0.45" y="0.05" z="0"/>
</semantic_map>
