# The textbook's vertical 2R arm (example 6.2) with a motor and gearbox on each joint, for
# the motor-current tests: 100:1 gears at 80 % efficiency, motors of 0.1 N m/A, so each joint
# gives 8 N m per ampere, within a 5 N m (shoulder) and 2 N m (elbow) Coulomb friction band.
name: vertical-2r-motors
convention: planar
gravity: [0, -9.81, 0]
joints:
  - {name: shoulder, type: revolute, a: 0.8, mass: 100, com: [-0.4, 0, 0], gear_ratio: 100, efficiency: 0.8, torque_constant: 0.1, friction: 5}
  - {name: elbow, type: revolute, a: 0.8, mass: 50, com: [-0.4, 0, 0], gear_ratio: 100, efficiency: 0.8, torque_constant: 0.1, friction: 2}
