# Joint 3 sits at the tool point: forces there do not load it, but its link's weight does,
# more than its tau_max.
name: zero-length-wrist
convention: planar
gravity: [0, -9.81, 0]
joints:
  - {name: a, type: revolute, a: 1, tau_max: 100}
  - {name: b, type: revolute, a: 1, tau_max: 100}
  - {name: c, type: revolute, a: 0, mass: 2, com: [0.5, 0, 0], tau_max: 5}
