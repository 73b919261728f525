# An illustrative SCARA (not a published robot): two horizontal links of 0.325 m and
# 0.275 m, a quill that slides down (joint 3, m) and turns the tool about the vertical
# (joint 4). Standard DH; the twist of 180 deg at joint 2 points the quill down, so the
# quill's stroke and the tool's turn are about -z0. The task space is the SCARA's four
# freedoms: position and the heading about the vertical, `--pose x=..,y=..,z=..,yaw=..`.
name: scara
description: illustrative SCARA, RRPR (0.325 m and 0.275 m links, 0.2 m quill stroke)
convention: dh
gravity: [0, 0, -9.81]
task_space: [x, y, z, rz]
joints:
  - {name: shoulder, type: revolute,  a: 0.325, alpha: 0,   d: 0.387, mass: 6.0, com: [-0.16, 0, 0], limits: [-132, 132], tau_max: 20}
  - {name: elbow,    type: revolute,  a: 0.275, alpha: 180, d: 0,     mass: 4.0, com: [-0.13, 0, 0], limits: [-141, 141], tau_max: 10}
  - {name: quill,    type: prismatic, a: 0,     alpha: 0,   theta: 0, mass: 1.5, com: [0, 0, 0.1],   limits: [0, 0.2],    tau_max: 150}
  - {name: wrist,    type: revolute,  a: 0,     alpha: 0,   d: 0,     mass: 0.5, com: [0, 0, 0],     limits: [-360, 360], tau_max: 2}
