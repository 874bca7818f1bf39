# A constant 10 % downhill grade from x = 3.5 m (a 1 m vertical curve from 2.5 m).
name: 10 % down from 3.5 m
grade: {x_m: [2.5, 3.5], percent: [0, -10]}
