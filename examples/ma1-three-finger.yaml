# Contacts made by forward kinematics from a known configuration (allgrasp plant).
# Three fingers of the MA-I hand, no couplings: a three-dimensional set of configurations
# (the planted one among them), made from ma1-three-finger.plant.json. The joint values are
# those of ../shared/data/ma1/grasp-points.plant.json without the ring finger.
hand: "ma1-hand.yaml"
units: {length: mm, angle: deg}
contacts:
  - {finger: middle, point: [13.58437116205552, -1.9630226145905256, 52.958394622074074], normal: [0.66913060635885813, 0.012969665535995604, 0.74303164092097129]}
  - {finger: index, point: [21.176002407614469, 64.7907143840484, 23.746164070804486], normal: [0.74314482547739424, 0.017515797293871652, 0.66890131201196878]}
  - {finger: thumb, point: [49.320959032626675, 7.9780547665676336, -57.903712295270523], normal: [0.97437006478523525, 0.052513780731073198, -0.21873563880571775]}
