<?xml version="1.0" encoding="UTF-8"?>
<!-- Corner of a small warehouse: a pallet rack with two levels, the packing table, an open
     returns bin, and the staging area (bare floor) where deliveries are left. -->
<semantic_map version="1" scene="warehouse_corner" frame="world" unit="m">
  <robot id="robot" kind="mobile_manipulator" x="0" y="0" z="0" at="warehouse_aisle"/>
  <location id="warehouse_aisle" name="warehouse aisle" kind="room" x="0" y="0" z="0"/>
  <location id="staging_area" name="staging area" kind="room" x="0" y="4.5" z="0"/>
  <location id="pallet_rack" name="pallet rack" kind="furniture" parent="warehouse_aisle" x="-1.5" y="0" z="0"/>
  <location id="rack_low" name="lower rack level" kind="layer" parent="pallet_rack" x="-1.5" y="0" z="0.4"/>
  <location id="rack_high" name="upper rack level" kind="layer" parent="pallet_rack" x="-1.5" y="0" z="1.1"/>
  <location id="packing_table" name="packing table" kind="furniture" parent="warehouse_aisle" x="1.3" y="1.0" z="0"/>
  <location id="returns_bin" name="returns bin" kind="container" parent="warehouse_aisle" x="1.3" y="-1.2" z="0"/>
  <object id="small_parcel" name="small parcel" color="brown" shape="cuboid" category="parcel"
          x="1.05" y="1.15" z="0.90" size_x="0.18" size_y="0.12" size_z="0.10" on="packing_table"/>
  <object id="tape_gun" name="tape dispenser gun" color="red" shape="cuboid" category="tool"
          x="1.3" y="1.15" z="0.925" size_x="0.18" size_y="0.08" size_z="0.15" on="packing_table"/>
  <object id="label_box" name="box of shipping labels" color="white" shape="cuboid"
          x="1.55" y="1.15" z="0.89" size_x="0.10" size_y="0.10" size_z="0.08" on="packing_table"/>
  <object id="scanner" name="barcode scanner" color="black" shape="cuboid" category="tool"
          x="-1.75" y="0" z="1.15" size_x="0.07" size_y="0.16" size_z="0.10" on="rack_high"/>
  <object id="spare_parts_box" name="box of spare parts" color="blue" shape="cuboid"
          x="-1.7" y="0" z="0.45" size_x="0.16" size_y="0.12" size_z="0.10" on="rack_low"/>
  <object id="returned_item" name="box of returned headphones" color="black" shape="cuboid" category="parcel"
          x="1.2" y="-1.3" z="0.09" size_x="0.18" size_y="0.18" size_z="0.08" on="returns_bin"/>
  <object id="phone_case_box" name="phone case box" color="white" shape="cuboid" category="parcel"
          x="1.45" y="-1.1" z="0.065" size_x="0.10" size_y="0.18" size_z="0.03" on="returns_bin"/>
  <object id="delivery_box" name="delivery box" color="brown" shape="cuboid" category="parcel"
          x="0.5" y="4.5" z="0.05" size_x="0.18" size_y="0.14" size_z="0.10" on="staging_area"/>
</semantic_map>
