name: test
units: {length: mm, angle: deg}
fingers:
  - name: index
    base: [10, 20, 30]
    abduction_axis: [1, 0, 0]
    zero_flexion_axis: [0, 1, 0]
    phalanges: [50, 40]
    tip: [0, 20, 10]
    tip_normal: [0, 0, 1]
    limits: [[-15, 15], [-90, 0], [0, 90], [0, 90]]
  - name: thumb
    base: [40, 30, 60]
    abduction_axis: [-1, 0, 0]
    zero_flexion_axis: [0, -1, 0]
    phalanges: [70, 60]
    tip: [0, 30, 20]
    tip_normal: [0, 0, 1]
    limits: [[-15, 15], [90, 270], [0, 90], [0, 90]]
couplings: [{finger: index, joints: [3, 4]}]
