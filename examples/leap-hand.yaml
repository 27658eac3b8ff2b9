# The LEAP hand (right), from its published URDF (../shared/data/hands/leap, MIT, Ananye
# Agarwal 2023). Fingers along +x, the palmar side -z. Each finger: MCP flexion, abduction, then
# PIP and DIP parallel; the thumb: two perpendicular turns, then a parallel pair. No finger is
# the paper's. The URDF has no tip frames: the contact is on the distal pad, along the distal
# link (-y in its frame), on its palmar side (-x).
name: leap_right
description: ../../shared/data/hands/leap/LEAP_Hand_Sim_robot.urdf
palm: palm_lower
units: {length: mm, angle: deg}
fingers:
  - {name: index, tip_link: fingertip, tip: [-8, -40, 14.5], tip_normal: [-1, 0, 0]}
  - {name: middle, tip_link: fingertip_2, tip: [-8, -40, 14.5], tip_normal: [-1, 0, 0]}
  - {name: ring, tip_link: fingertip_3, tip: [-8, -40, 14.5], tip_normal: [-1, 0, 0]}
  - {name: thumb, tip_link: thumb_fingertip, tip: [-8, -50, -14.5], tip_normal: [-1, 0, 0]}
