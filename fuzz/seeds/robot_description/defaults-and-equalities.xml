<mujoco model="seed">
  <compiler angle="degree" autolimits="true"/>
  <default>
    <joint axis="0 1 0" range="-30 60"/>
    <default class="flex">
      <joint range="0 90"/>
      <default class="tip"><joint axis="2 0 0"/></default>
    </default>
  </default>
  <worldbody>
    <body name="palm" pos="0.1 0 0" euler="0 0 90">
      <body name="a" pos="0 0 0.05" axisangle="1 0 0 90" childclass="flex">
        <joint name="ja"/>
        <body name="b" pos="0 0.04 0" xyaxes="0 1 0 -1 0 0">
          <joint name="jb1" class="tip" ref="30"/>
          <joint name="jb2" pos="0 0 0.01" axis="0 0 2" limited="false"/>
          <body name="c" pos="0 0 0.03" zaxis="1 0 0">
            <joint name="jc" class="main" range="-10 10"/>
            <body name="d" pos="0 0 0.02" quat="0 0 0 2"/>
          </body>
        </body>
      </body>
      <frame pos="0 -0.03 0" euler="0 10 0">
        <body name="e" pos="0 0 0.04"><joint name="je" type="hinge" axis="1 0 0"/>
          <geom type="capsule" size="0.01 0.02"/>
          <body name="e_tip" pos="0 0 0.03"><site name="contact"/></body>
        </body>
      </frame>
    </body>
    <body name="floating" pos="0 0.1 0"><freejoint name="free"/>
      <body name="socket"><joint name="ball" type="ball"/></body>
    </body>
    <body name="slider"><joint name="js" type="slide" axis="1 0 0" range="0 0.1" ref="0.02"/></body>
  </worldbody>
  <tendon><fixed name="t"><joint joint="ja" coef="1"/><joint joint="jc" coef="1"/></fixed></tendon>
  <equality>
    <joint joint1="jc" joint2="ja" polycoef="0.1 2 0 0 0"/>
    <joint joint1="jb2" joint2="jb1"/>
    <joint joint1="js" polycoef="0.03 0 0 0 0"/>
  </equality>
</mujoco>
