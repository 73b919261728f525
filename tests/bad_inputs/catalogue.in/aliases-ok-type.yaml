# Aliases that expand into a long list of the right type.
name: bomb
convention: planar
joints: &j [&a {type: revolute, a: 1}, *a, *a, *a, *a, *a, *a, *a, *a, *a]
base: *j
