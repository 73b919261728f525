name: dup
convention: planar
name: again
joints:
  - {type: revolute}
