<?xml version="1.0"?>
<!-- A two-finger hand: a paper-like finger (abduction, three flexions, the last two coupled
     by a mimic) and a two-joint finger with a continuous base and a prismatic link below. -->
<robot name="two_fingers">
  <link name="base"/>
  <link name="palm"/>
  <link name="a0"/><link name="a1"/><link name="a2"/><link name="a3"/><link name="a_tip"/>
  <link name="b0"/><link name="b1"/><link name="b_tip"/><link name="b_slide"/>
  <joint name="mount" type="fixed"><parent link="base"/><child link="palm"/>
    <origin xyz="0 0 0.02" rpy="0 0 1.5707963267948966"/></joint>
  <joint name="a_abduction" type="revolute"><parent link="palm"/><child link="a0"/>
    <origin xyz="0.03 0.01 0.08"/><axis xyz="1 0 0"/>
    <limit lower="-0.4" upper="0.4" effort="1" velocity="1"/></joint>
  <joint name="a_flex1" type="revolute"><parent link="a0"/><child link="a1"/>
    <origin xyz="0 0 0.01"/><axis xyz="0 2 0"/>
    <limit lower="-0.2" upper="1.6" effort="1" velocity="1"/></joint>
  <joint name="a_flex2" type="revolute"><parent link="a1"/><child link="a2"/>
    <origin xyz="0 0 0.05" rpy="0.1 0 0"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="1.7" effort="1" velocity="1"/></joint>
  <joint name="a_flex3" type="revolute"><parent link="a2"/><child link="a3"/>
    <origin xyz="0 0 0.035"/><axis xyz="0 1 0"/>
    <limit lower="0" upper="1.7" effort="1" velocity="1"/>
    <mimic joint="a_flex2" multiplier="1" offset="0"/></joint>
  <joint name="a_tip_joint" type="fixed"><parent link="a3"/><child link="a_tip"/>
    <origin xyz="0 0 0.025"/></joint>
  <joint name="b_base" type="continuous"><parent link="palm"/><child link="b0"/>
    <origin xyz="-0.02 0 0.03" rpy="0 -0.5 0"/><axis xyz="0 0 -1"/></joint>
  <joint name="b_flex" type="revolute"><parent link="b0"/><child link="b1"/>
    <origin xyz="0 0 0.04"/><axis xyz="1 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="b_base" multiplier="-1" offset="0.25"/></joint>
  <joint name="b_tip_joint" type="fixed"><parent link="b1"/><child link="b_tip"/>
    <origin xyz="0 0 0.03"/></joint>
  <joint name="b_slider" type="prismatic"><parent link="b1"/><child link="b_slide"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="0.01" effort="1" velocity="1"/></joint>
</robot>
