# A tool load as it is bought: a gripper mounted on the flange and the part it holds.
# com: each body's centre of mass in tool axes (m), from the tool point or from `at`.
bodies:
  - {name: gripper, mass: 1.2, com: [0, 0, 0.03], at: [0, 0, 0.03]}
  - {name: part, mass: 0.8, com: [0.02, 0, 0.15]}
