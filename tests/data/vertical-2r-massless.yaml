# The load-diagram hand case: a vertical 2R arm (gravity -y) with massless links of 0.5 m
# and effort limits of 60 and 20 N m.
name: vertical-2r-massless
convention: planar
gravity: [0, -9.81, 0]
joints:
  - {name: shoulder, type: revolute, a: 0.5, tau_max: 60, limits: [-180, 180]}
  - {name: elbow, type: revolute, a: 0.5, tau_max: 20, limits: [-180, 180]}
