# Planar 2R arm in a vertical plane: worked example 6.2 of the statics chapter.
# l1 = l2 = 0.8 m, m1 = 100 kg, m2 = 50 kg, each centre of mass at mid-link, gravity along -y0.
# com is in the link frame, which sits at the far end of the link: mid-link is [-a/2, 0, 0].
name: vertical-2r
description: planar 2R arm in a vertical plane, heavy links (textbook example 6.2)
convention: planar
gravity: [0, -9.81, 0]
joints:
  - {name: shoulder, type: revolute, a: 0.8, mass: 100, com: [-0.4, 0, 0]}
  - {name: elbow, type: revolute, a: 0.8, mass: 50, com: [-0.4, 0, 0]}
