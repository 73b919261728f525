# Example A's planar 3R arm (links 0.5, 0.5, 0.1 m, in the horizontal plane) with effort
# limits, for the force polytope and capacity. The limits are illustrative values (a strong
# shoulder, a weaker elbow, a small wrist), not those of any product.
name: planar-3r-limits
description: planar 3R arm of example 6.1 with illustrative effort limits
convention: planar
gravity: [0, 0, -9.81]
joints:
  - {name: j1, type: revolute, a: 0.5, tau_max: 10}
  - {name: j2, type: revolute, a: 0.5, tau_max: 6}
  - {name: j3, type: revolute, a: 0.1, tau_max: 1}
