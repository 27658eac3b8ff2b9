# Contacts made by forward kinematics from a known configuration (allgrasp plant).
# Index, middle and thumb of the Allegro hand, no couplings: a three-dimensional set of
# configurations (the planted one among them), made from allegro-three-finger.plant.json, the
# joint values of allegro-grasp.plant.json without the ring finger.
hand: "allegro-hand.yaml"
units: {length: mm, angle: rad}
contacts:
  - {finger: index, point: [30.596399991551184, 58.273806816007351, -36.97221077774222], normal: [0.029053646313910886, 0.090022575040117042, 0.99551585704046563]}
  - {finger: middle, point: [36.49208029953509, 0, -34.261687378616458], normal: [-0.070737201667702934, -0, 0.99749498660405445]}
  - {finger: thumb, point: [54.980533823710239, 40.714017941305258, -129.48841764017448], normal: [0.46756495507385515, 0.51451310196352318, -0.71879015066614349]}
