# Example B's vertical 2R arm with joint torque limits, for the capacity tests.
name: vertical-2r-limits
convention: planar
gravity: [0, -9.81, 0]
joints:
  - {name: shoulder, type: revolute, a: 0.8, mass: 100, com: [-0.4, 0, 0], tau_max: 1500}
  - {name: elbow, type: revolute, a: 0.8, mass: 50, com: [-0.4, 0, 0], tau_max: 600}
