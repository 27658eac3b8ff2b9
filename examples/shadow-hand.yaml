# The Shadow Dexterous Hand E3M5 (right), from MuJoCo Menagerie's MJCF (../shared/data/hands/
# shadow, Apache-2.0). Fingers along +z, the palmar side -y. First, middle and ring fingers:
# abduction, then three parallel flexions; the thumb: five joints, two universal joints and a
# distal flexion (not the paper's finger). The distal links are meshes: the contact is on the
# distal pad, 22 mm along the distal link past J1 and 8 mm to its palmar side (-y).
name: shadow_right
description: ../../shared/data/hands/shadow/menagerie_right_hand.xml
palm: rh_palm
units: {length: mm, angle: deg}
fingers:
  - {name: first, tip_link: rh_ffdistal, tip: [0, -8, 22], tip_normal: [0, -1, 0]}
  - {name: middle, tip_link: rh_mfdistal, tip: [0, -8, 22], tip_normal: [0, -1, 0]}
  - {name: ring, tip_link: rh_rfdistal, tip: [0, -8, 22], tip_normal: [0, -1, 0]}
  - {name: thumb, tip_link: rh_thdistal, tip: [0, -8, 22], tip_normal: [0, -1, 0]}
