# Contacts made by forward kinematics from a known configuration (allgrasp plant).
hand: "shadow-hand.yaml"
units: {length: mm, angle: rad}
contacts:
  - {finger: first, point: [11.008778548076764, -19.446118392815279, -15.208763518221952], normal: [-0.04995785830491322, -0.029199522301288749, 0.99832439632163805]}
  - {finger: middle, point: [-9, -23.780767245862769, -11.665939992701517], normal: [-0, 0.070737201667702934, 0.99749498660405445]}
  - {finger: ring, point: [-32.261976298434888, -25.977009847683959, -29.781510475933999], normal: [-0.048672095587510393, -0.22720209469308714, 0.97263057492461846]}
  - {finger: thumb, point: [-3.092060968055383, 0.75419264885179937, -47.773664576648031], normal: [0.42375997452705044, -0.90571359557867059, -0.010505559137420128]}
couplings:
  - {joints: ["rh_FFJ2", "rh_FFJ1"]}
  - {joints: ["rh_MFJ2", "rh_MFJ1"]}
  - {joints: ["rh_RFJ2", "rh_RFJ1"]}
