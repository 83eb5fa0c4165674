// LinSpace needs at least one point.
l[] = LinSpace(0, 1, 0);          // expect error line 2, column 7: LinSpace: the number of points must be at least 1, not 0
