<mujoco model="radians">
  <compiler angle="radian" eulerseq="XYZ"/>
  <default class="main"><joint limited="true" range="-1 1"/></default>
  <worldbody>
    <body name="palm" childclass="main">
      <body name="p1" pos="0 0 0.05" euler="0.1 0.2 0.3">
        <joint name="abduction" axis="1 0 0"/>
        <joint name="flexion" pos="0 0 0.01" axis="0 1 0" range="0 1.5"/>
        <body name="p2" pos="0 0 0.04">
          <joint name="middle" axis="0 1 0"/>
          <body name="p3" pos="0 0 0.03"><joint name="distal" axis="0 1 0"/>
            <body name="fingertip" pos="0 0 0.02"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <equality><joint joint1="distal" joint2="middle" polycoef="0 1 0 0 0"/></equality>
</mujoco>
