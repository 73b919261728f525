name: t
convention: planar
joints:
  - {type: hinge}
