// An integer field option beyond the int range (the Threshold field's StopAtDistMax is
// read as a whole number, like every integer field option).
Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1};
Line(1) = {1, 2};
Field[1] = Distance; Field[1].PointsList = {1};
Field[2] = Threshold; Field[2].InField = 1e10;
Background Field = 2;
Mesh 1;
// expect error line 8, column 1: InField: 1e+10 is not a valid tag or count (at most 2147483647)
