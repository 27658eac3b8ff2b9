# Four contacts of the fuzz harness's hand (ring, middle, index, thumb), metres.
hand: ../hands/four.yaml
units:
  length: m
contacts:
  - finger: ring
    point: [0.02, -0.01, 0.0]
    normal: [0.0, -1.0, 0.0]
  - finger: middle
    point: [0.02, 0.0, 0.01]
    normal: [0.0, 0.0, 1.0]
  - {finger: index, point: [0.02, 0.01, 0.0], normal: [0.0, 1.0, 0.0]}
  - {finger: thumb, point: [-0.01, 0.0, 0.0], normal: [-1.0, 0.0, 0.0]}
couplings:
  - {finger: ring, joints: [3, 4]}
  - {finger: middle, joints: [2, 3]}
