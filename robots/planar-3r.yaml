# Planar 3R arm in the horizontal plane: worked example 6.1 of the statics chapter
# (L.-W. Tsai, Robot Analysis, planar 3R figure): a1 = a2 = 0.5 m, a3 = 0.1 m, tool frame at
# the end of link 3 with its x-axis along the link. The example treats the links as massless
# and the joint axes are parallel to gravity, so G(q) = 0 whatever masses are given.
name: planar-3r
description: planar 3R arm in the horizontal plane (textbook example 6.1)
convention: planar
gravity: [0, 0, -9.81]
joints:
  - {name: j1, type: revolute, a: 0.5}
  - {name: j2, type: revolute, a: 0.5}
  - {name: j3, type: revolute, a: 0.1}
