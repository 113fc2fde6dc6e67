format: 1
time: {step: 1h, period: 2}
building:
  chargers: [C1]
  rooms: {R1: {threshold: 3}}
  doors: [[C1, R1]]
robots: {B1: {start: C1, capacity: 3, charge: 1}}
%%
step,robot,place
# a comment
0,B1,C1
0,B1,C1
1,B2,R2
x,B1,C1
7,B1,C1
1,B1
