// CutGrid of 10^6 x 10^6 points: refused at the Run (10^12 points would exhaust the memory).
View "a" { ST(0,0,0,1,0,0,0,1,0){1,2,3}; };
Plugin(CutGrid).NumPointsU = 1e6;
Plugin(CutGrid).NumPointsV = 1e6;
Plugin(CutGrid).Run;
// expect error line 5, column 1: Plugin(CutGrid): a grid of 1e+06 x 1e+06 points (at most 1e+08 in all)
