# A KUKA-like industrial arm: the standard-DH geometry published for the KUKA KR 6 R900
# (shoulder offset a1 = 25 mm, upper arm 455 mm, elbow offset 35 mm, forearm 420 mm, flange
# 80 mm past the wrist centre), joint ranges as in its data sheet. Kinematics only: no
# masses, so it serves inverse kinematics, Jacobians and wrenches, not gravity.
name: kr6-like
description: KUKA-like 6R with a spherical wrist (KR 6 R900 geometry, kinematics only)
convention: dh
gravity: [0, 0, -9.81]
joints:
  - {name: a1, type: revolute, a: 0.025, alpha: -90, d: 0.400, mass: 0, limits: [-170, 170]}
  - {name: a2, type: revolute, a: 0.455, alpha: 0,   d: 0,     mass: 0, limits: [-190, 45], offset: -90}
  - {name: a3, type: revolute, a: 0.035, alpha: -90, d: 0,     mass: 0, limits: [-120, 156]}
  - {name: a4, type: revolute, a: 0,     alpha: 90,  d: 0.420, mass: 0, limits: [-185, 185]}
  - {name: a5, type: revolute, a: 0,     alpha: -90, d: 0,     mass: 0, limits: [-120, 120]}
  - {name: a6, type: revolute, a: 0,     alpha: 0,   d: 0.080, mass: 0, limits: [-350, 350]}
