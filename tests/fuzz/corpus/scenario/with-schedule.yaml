format: 1
time: {step: 1h, period: 4}
building:
  chargers: [C1, C2]
  rooms:
    R1: {rate: 1, threshold: 4}
  doors:
    - [C1, R1]
    - [R1, C2]
robots:
  B1: {start: C1, capacity: 4, charge: 2}
  B2: {start: C2, capacity: 4, charge: 2, omega: 2}
timetable:
  R1: ["02:00-03:00"]
%%
step,robot,place
0,B1,C1
0,B2,C2
1,B1,R1
1,B2,C2
2,B1,C1
2,B2,C2
3,B1,C1
3,B2,R1
4,B1,C1
4,B2,C2
