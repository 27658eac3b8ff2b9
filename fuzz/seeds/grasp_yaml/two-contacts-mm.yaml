hand: hand.yaml
units: {length: mm}
contacts:
  - {finger: index, point: [1, 2, 3], normal: [0, 0, 1]}
  - {finger: thumb, point: [4, 5, 6], normal: [1, 0, 0]}
couplings: [{finger: thumb, joints: [3, 4]}]
object_in_world: [[0, -1, 0, 100], [1, 0, 0, 200], [0, 0, 1, 300], [0, 0, 0, 1]]
