name: sphere
convention: spherical
joints:
  - {type: revolute}
