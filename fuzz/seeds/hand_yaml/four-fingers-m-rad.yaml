# A four-finger hand in metres and radians, block and flow styles mixed.
name: four
units:
  length: m
  angle: rad
fingers:
  - {name: ring, base: [0.01, -0.03, 0.1], abduction_axis: [1, 0, 0], zero_flexion_axis: [0, 1, 0],
     phalanges: [0.045, 0.03], tip: [0.0, 0.02, 0.005], tip_normal: [0, 0, 1],
     limits: [[-0.26, 0.26], [0, 1.57], [0, 1.57], [0, 1.57]]}
  - {name: middle, base: [0.01, 0.0, 0.105], abduction_axis: [1, 0, 0], zero_flexion_axis: [0, 1, 0],
     phalanges: [0.05, 0.032], tip: [0.0, 0.021, 0.005], tip_normal: [0, 0, 1],
     limits: [[-0.26, 0.26], [0, 1.57], [0, 1.57], [0, 1.57]]}
  - name: index
    base: [0.01, 0.03, 0.1]
    abduction_axis: [0.99999, 0.001, 0]
    zero_flexion_axis: [0, 1, 0]
    phalanges: [0.048, 0.031]
    tip: [0.0, 0.02, 0.005]
    tip_normal: [0, 0, 1]
    limits: [[-0.26, 0.26], [0, 1.57], [0, 1.57], [0, 1.57]]
  - name: thumb
    base: [0.02, 0.04, 0.03]
    abduction_axis: [0, 0, 1]
    zero_flexion_axis: [0, 1, 0]
    phalanges: [0.04, 0.03]
    tip: [0.0, 0.02, 0.005]
    tip_normal: [0, 0, 1]
    limits: [[-0.5, 0.5], [-1.0, 3.5], [0, 1.57], [0, 1.57]]
couplings:
  - {finger: ring, joints: [3, 4]}
  - {finger: middle, joints: [3, 4]}
