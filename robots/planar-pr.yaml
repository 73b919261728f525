# Planar PR arm in a vertical plane: a lift that slides along +y0 (prismatic joint, q1 in m)
# carrying a 0.5 m revolute link (q2 = 0 points the link along +x0), gravity along -y0.
# The geometry is the textbook's PR arm; no published robot has these masses: the carriage
# (10 kg, at the joint) and the link (4 kg, mid-link) are illustrative values chosen so that
# the prismatic joint's force (N) and the revolute joint's torque (N m) are both visible.
name: planar-pr
description: planar PR arm (vertical lift plus one link), illustrative masses
convention: planar
gravity: [0, -9.81, 0]
joints:
  - {name: lift, type: prismatic, theta: 90, mass: 10, limits: [0, 1.2], tau_max: 800}
  - {name: arm, type: revolute, offset: -90, a: 0.5, mass: 4, com: [-0.25, 0, 0], limits: [-170, 170], tau_max: 40}
