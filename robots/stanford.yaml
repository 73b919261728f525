# Stanford (Scheinman) arm, standard DH, joint 3 prismatic. Kinematics from Stanford AIM-177
# (figure 2.3) as in P. Corke's Robotics Toolbox model mdl_stanford; masses and centres of
# mass from R. Paul, "Robot Manipulators: Mathematics, Programming and Control" (1981),
# tables 6.5 and 6.6. Paul tabulates centres of mass in cm; the toolbox model converts link 1
# to metres but not links 2 to 6, which are converted here (e.g. link 3: -6.447 cm -> -0.06447 m).
# The prismatic stroke is the toolbox's 12 in to 50 in.
name: stanford
description: Stanford arm, RRPRRR (Paul 1981; AIM-177)
convention: dh
gravity: [0, 0, -9.81]
joints:
  - {name: j1, type: revolute,  a: 0, alpha: -90, d: 0.412, mass: 9.29, com: [0, 0.0175, -0.1105],    limits: [-170, 170]}
  - {name: j2, type: revolute,  a: 0, alpha: 90,  d: 0.154, mass: 5.01, com: [0, -0.01054, 0],        limits: [-170, 170]}
  - {name: j3, type: prismatic, a: 0, alpha: 0,   theta: -90, mass: 4.25, com: [0, 0, -0.06447],      limits: [0.3048, 1.27]}
  - {name: j4, type: revolute,  a: 0, alpha: -90, d: 0,     mass: 1.08, com: [0, 0.00092, -0.00054],  limits: [-170, 170]}
  - {name: j5, type: revolute,  a: 0, alpha: 90,  d: 0,     mass: 0.63, com: [0, 0.00566, 0.00003],   limits: [-90, 90]}
  - {name: j6, type: revolute,  a: 0, alpha: 0,   d: 0.263, mass: 0.51, com: [0, 0, 0.01554],         limits: [-170, 170]}
