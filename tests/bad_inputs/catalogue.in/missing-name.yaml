convention: planar
joints:
  - {type: revolute}
