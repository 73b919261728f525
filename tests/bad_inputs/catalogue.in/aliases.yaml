# A "billion laughs" alias bomb inside a field that takes a list.
name: bomb
convention: planar
task_space: [&a0 [x, x, x, x, x, x, x, x, x, x], &a1 [*a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0], &a2 [*a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1], &a3 [*a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2], &a4 [*a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3], &a5 [*a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4], &a6 [*a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5], &a7 [*a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6], &a8 [*a7, *a7, *a7, *a7, *a7, *a7, *a7, *a7, *a7, *a7]]
joints:
  - {type: revolute, a: 1}
