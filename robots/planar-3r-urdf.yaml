# The planar 3R arm of example 6.1 from its URDF (planar-3r.urdf beside this file), with the
# task space of a planar arm so that J is 3 x 3 and poses take x, y, phi.
name: planar-3r-urdf
description: planar 3R arm of example 6.1, loaded from URDF
urdf: planar-3r.urdf
tip: tool0
gravity: [0, 0, -9.81]
task_space: [x, y, rz]
