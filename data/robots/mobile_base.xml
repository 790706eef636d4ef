<!-- The mobile manipulator's base, written for llmbt: a cart that drives in the plane (two
     slide joints, "base_x" and "base_y"; it does not turn: the arm's first joint does) with the
     arm of ur_arm.xml on the body "arm_slot". 0.44 m square, so that it stands clear of the
     furniture at the simulator's 0.5 m standoff. -->
<mujoco model="mobile_base">
  <worldbody>
    <body name="base">
      <joint name="base_x" type="slide" axis="1 0 0" damping="10"/>
      <joint name="base_y" type="slide" axis="0 1 0" damping="10"/>
      <geom name="chassis" type="box" size="0.22 0.22 0.2" pos="0 0 0.215" contype="2"
            conaffinity="1" rgba="0.35 0.4 0.5 1" density="300"/>
      <body name="arm_slot" pos="0 0 0.42"/>
    </body>
  </worldbody>
</mujoco>
