# The worked examples of the statics chapter as a self-checking problem set:
#   statics run examples/chapter6.yaml
# Expected values are the textbook's (REFERENCE: examples 6.1 and 6.2); the sweeps write
# figures 6.2 and 6.3 beside this file.
robot: planar-3r
frame: world
queries:
  - name: pin push (example 6.1a)
    torques: {pose: {x: 0.6, y: 0, phi: -90}, force: {fy: -10}}
    expect: {q1: 61.9974, q2: -105.0701, q3: -46.9273, tau1: -6.0, tau2: -3.652, tau3: 0, tol: 0.001}
  - name: same push in tool frame (example 6.1a)
    torques: {q: [61.9974, -105.0701, -46.9273], frame: tool, force: {fx: 10}}
    expect: {tau1: -6.0, tau2: -3.652, tau3: 0, tol: 0.001}
  - name: the pin's position
    fk: {q: [61.9974, -105.0701, -46.9273]}
    expect: {x: 0.6, y: 0, phi: -90, tol: 0.0001}
  - name: weigh the object (example 6.2)
    robot: vertical-2r
    estimate-mass: {q: [60, -90], tau: [616, 204]}
    expect: {mass: 5.0101, fx: 0.0860, fy: 49.1490, tol: 0.0005}
  - name: a 5 kg object exactly (example 6.2)
    robot: vertical-2r
    estimate-mass: {q: [60, -90], tau: [615.9170, 203.8970]}
    expect: {mass: 5.0, fx: 0, fy: 49.05, tol: 0.001}
  - name: gravity torques at the weighing pose (example 6.2)
    robot: vertical-2r
    torques: {q: [60, -90]}
    expect: {tau1: 562.3142, tau2: 169.9142, tol: 0.0001}
  - name: figure 6.2
    sweep: {vary: {x: [0.2, 1.1, 0.01]}, pose: {y: 0, phi: 0}, force: {fy: 10}}
    output: fig6-2.csv
    plot: fig6-2.svg
  - name: figure 6.3
    sweep: {vary: {x: [0.2, 1.1, 0.01]}, pose: {y: 0, phi: 0}, force: {fx: 10}}
    output: fig6-3.csv
    plot: fig6-3.svg
