# A constant 10 % grade from x = 3.5 m (a 1 m vertical curve from 2.5 m): tests/sim/ground_scenarios_test.cpp.
name: 10 % up from 3.5 m
grade: {x_m: [2.5, 3.5], percent: [0, 10]}
