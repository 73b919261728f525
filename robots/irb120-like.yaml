# An ABB-like small industrial arm: the standard-DH geometry published for the ABB IRB 120
# (base 290 mm, upper arm 270 mm, elbow offset 70 mm, forearm 302 mm, flange 72 mm past
# the wrist centre), joint ranges as in its data sheet. Kinematics only: no masses.
name: irb120-like
description: ABB-like 6R with a spherical wrist (IRB 120 geometry, kinematics only)
convention: dh
gravity: [0, 0, -9.81]
joints:
  - {name: j1, type: revolute, a: 0,     alpha: -90, d: 0.290, mass: 0, limits: [-165, 165]}
  - {name: j2, type: revolute, a: 0.270, alpha: 0,   d: 0,     mass: 0, limits: [-110, 110], offset: -90}
  - {name: j3, type: revolute, a: 0.070, alpha: -90, d: 0,     mass: 0, limits: [-110, 70]}
  - {name: j4, type: revolute, a: 0,     alpha: 90,  d: 0.302, mass: 0, limits: [-160, 160]}
  - {name: j5, type: revolute, a: 0,     alpha: -90, d: 0,     mass: 0, limits: [-120, 120]}
  - {name: j6, type: revolute, a: 0,     alpha: 0,   d: 0.072, mass: 0, limits: [-400, 400]}
