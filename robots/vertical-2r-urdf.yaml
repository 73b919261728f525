# The vertical 2R arm of example 6.2 from its URDF (vertical-2r.urdf beside this file), with
# gravity along -y0 and the position-only task space of a 2R arm.
name: vertical-2r-urdf
description: vertical 2R arm of example 6.2, loaded from URDF
urdf: vertical-2r.urdf
gravity: [0, -9.81, 0]
task_space: [x, y]
