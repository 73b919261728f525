name: nan
convention: planar
joints:
  - {type: revolute, a: 0.5, mass: .nan}
