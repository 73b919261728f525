name: strings
convention: dh
joints:
  - {type: revolute, a: 0.5, alpha: "90"}
