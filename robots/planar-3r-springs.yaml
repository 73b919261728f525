# The planar 3R arm of example 6.1 (robots/planar-3r.yaml) with a spring in each joint, for
# the compliance examples: gearbox and servo stiffnesses of 2000, 1000 and 500 N m/rad from
# the shoulder out (illustrative values of a small arm's harmonic drives).
name: planar-3r-springs
description: planar 3R arm of example 6.1 with joint stiffnesses
convention: planar
gravity: [0, 0, -9.81]
joints:
  - {name: j1, type: revolute, a: 0.5, stiffness: 2000}
  - {name: j2, type: revolute, a: 0.5, stiffness: 1000}
  - {name: j3, type: revolute, a: 0.1, stiffness: 500}
