name: typo
convention: dh
joints:
  - {type: revolute, a: 0.5, alhpa: 90}
