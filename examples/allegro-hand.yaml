# The Wonik Allegro hand v4 (right), from its published URDF (../shared/data/hands/allegro,
# BSD-2-Clause, SimLab). Fingers along +z, the palmar side +x; each tip link carries a 12 mm
# sphere, the contact is on its palmar side.
name: allegro_right
description: ../../shared/data/hands/allegro/allegro_hand_description_right.urdf
palm: palm_link
units: {length: mm, angle: deg}
fingers:
  - {name: index, tip_link: link_3.0_tip, tip: [12, 0, 0], tip_normal: [1, 0, 0]}
  - {name: middle, tip_link: link_7.0_tip, tip: [12, 0, 0], tip_normal: [1, 0, 0]}
  - {name: ring, tip_link: link_11.0_tip, tip: [12, 0, 0], tip_normal: [1, 0, 0]}
  - {name: thumb, tip_link: link_15.0_tip, tip: [12, 0, 0], tip_normal: [1, 0, 0]}
