<!-- A UR-type arm with a parallel two-finger gripper, written for llmbt from the published
     Denavit-Hartenberg parameters of Universal Robots' arms: the UR5's six joints and axes at
     the UR10's link lengths (d1 0.1273, a2 0.612, a3 0.5723, d4 0.1639, d5 0.1157, d6 0.0922 m),
     so that it reaches the 0.9 m the simulator's arm_reach promises. Zero pose: straight up.

     What llmbt reads here (src/physics/README.md): the body "arm_mount" (placed at the robot's
     base, or on the mobile base's "arm_slot"); the hinge joints below it, in this order, as the
     arm's six joints; the slide joints of class "finger" (opening = joint value, inner face of
     each pad at that distance from the gripper's axis); the site "grip", the point between the
     pads the gripper closes on, whose z axis is the direction it approaches along; the body
     "gripper", which holds a grasped object. Robot geoms are in class "robot": they collide
     with the world but not with each other. -->
<mujoco model="ur_arm">
  <default>
    <default class="robot">
      <!-- margin and gap: contacts are found 2 cm out, for planning with room to spare, but
           push nothing until they touch -->
      <geom contype="2" conaffinity="1" rgba="0.7 0.72 0.75 1" density="800" margin="0.02"
            gap="0.02"/>
      <joint damping="1" armature="0.1"/>
      <default class="finger">
        <joint type="slide" range="0.004 0.066" damping="1"/>
        <geom type="box" rgba="0.2 0.2 0.22 1"/>
      </default>
    </default>
  </default>
  <worldbody>
    <body name="arm_mount" childclass="robot">
      <geom name="pedestal" type="cylinder" size="0.075 0.03" pos="0 0 0.03"/>
      <body name="shoulder" pos="0 0 0.1273">
        <joint name="shoulder_pan" axis="0 0 1" range="-6.2832 6.2832"/>
        <geom name="shoulder" type="cylinder" size="0.07 0.06" pos="0 0 -0.04"/>
        <body name="upper_arm" pos="0 0.2209 0">
          <joint name="shoulder_lift" axis="0 1 0" range="-6.2832 6.2832"/>
          <geom name="upper_arm" type="capsule" fromto="0 0 0.06 0 0 0.56" size="0.05"/>
          <body name="forearm" pos="0 -0.1719 0.612">
            <joint name="elbow" axis="0 1 0" range="-3.1416 3.1416"/>
            <geom name="forearm" type="capsule" fromto="0 0 0.05 0 0 0.53" size="0.04"/>
            <body name="wrist_1" pos="0 0 0.5723">
              <joint name="wrist_1" axis="0 1 0" range="-6.2832 6.2832"/>
              <geom name="wrist_1" type="cylinder" size="0.04 0.035" pos="0 0.06 0"
                    quat="0.7071 0.7071 0 0"/>
              <body name="wrist_2" pos="0 0.1149 0">
                <joint name="wrist_2" axis="0 0 1" range="-6.2832 6.2832"/>
                <geom name="wrist_2" type="cylinder" size="0.04 0.035" pos="0 0 0.07"/>
                <body name="wrist_3" pos="0 0 0.1157">
                  <joint name="wrist_3" axis="0 1 0" range="-6.2832 6.2832"/>
                  <geom name="wrist_3" type="cylinder" size="0.035 0.02" pos="0 0.06 0"
                        quat="0.7071 0.7071 0 0"/>
                  <!-- The gripper's z axis is the wrist's y: the tool points along it. -->
                  <body name="gripper" pos="0 0.0922 0" quat="0.7071 -0.7071 0 0">
                    <geom name="palm" type="box" size="0.012 0.065 0.02" pos="0 0 0.02"
                          rgba="0.25 0.25 0.28 1"/>
                    <body name="finger_left" pos="0 0 0.07">
                      <joint name="finger_left" class="finger" axis="0 1 0"/>
                      <geom name="finger_left" class="finger" size="0.006 0.005 0.03"
                            pos="0 0.005 0"/>
                    </body>
                    <body name="finger_right" pos="0 0 0.07">
                      <joint name="finger_right" class="finger" axis="0 -1 0"/>
                      <geom name="finger_right" class="finger" size="0.006 0.005 0.03"
                            pos="0 -0.005 0"/>
                    </body>
                    <site name="grip" pos="0 0 0.08" size="0.005"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
