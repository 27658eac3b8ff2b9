<robot name="floating">
  <link name="world"/><link name="body"/><link name="plate"/><link name="finger"/><link name="tip"/>
  <joint name="free" type="floating"><parent link="world"/><child link="body"/></joint>
  <joint name="slide" type="planar"><parent link="body"/><child link="plate"/>
    <axis xyz="0 0 1"/></joint>
  <joint name="hinge" type="revolute"><parent link="plate"/><child link="finger"/>
    <origin xyz="0 0 0.1" rpy="3.14159 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/><dynamics damping="0.1"/></joint>
  <joint name="end" type="fixed"><parent link="finger"/><child link="tip"/>
    <origin xyz="0.05 0 0"/></joint>
</robot>
