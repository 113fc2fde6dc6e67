// Issue 11: a DTMC whose bottom SCC {0, 8, 9, 4} is the cycle 0 -> 8 -> 9 -> 4 -> 0 with
// self-loops at 0, 9 and 4, on which plain Gauss-Seidel cycles for ever (the exact rational
// cross-check found it: it printed 0.1333 instead of 4/25 with a convergence warning).
// States 1, 2, 3 are transient and feed the cycle at 4. The exact stationary distribution is
// pi = (0.24, 0.2, 0.16, 0.4) on (0, 4, 8, 9); the sound default must enclose it.
dtmc

module m
  s : [0..9] init 1;
  [] s=0 -> 1/3 : (s'=0) + 2/3 : (s'=8);
  [] s=1 -> 7/10 : (s'=1) + 3/10 : (s'=3);
  [] s=2 -> 1/4 : (s'=2) + 3/4 : (s'=3);
  [] s=3 -> 1/5 : (s'=3) + 4/5 : (s'=4);
  [] s=4 -> 4/5 : (s'=0) + 1/5 : (s'=4);
  [] s=5 -> 1/4 : (s'=4) + 3/4 : (s'=5);
  [] s=6 -> 1/4 : (s'=0) + 1/4 : (s'=1) + 1/2 : (s'=7);
  [] s=7 -> 1/3 : (s'=5) + 1/3 : (s'=7) + 1/3 : (s'=9);
  [] s=8 -> (s'=9);
  [] s=9 -> 2/5 : (s'=4) + 3/5 : (s'=9);
endmodule

rewards "r"
  s=9 : 2.5;
  s=0 : 1;
endrewards
