# Example A's planar 3R arm with joint torque limits, for the capacity tests.
name: planar-3r-limits
convention: planar
joints:
  - {name: j1, type: revolute, a: 0.5, tau_max: 10}
  - {name: j2, type: revolute, a: 0.5, tau_max: 5}
  - {name: j3, type: revolute, a: 0.1, tau_max: 2}
