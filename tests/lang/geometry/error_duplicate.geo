// Tags are unique per dimension.
Point(1) = {0, 0, 0};
Point(2) = {1, 0, 0};
Point(1) = {2, 0, 0};              // expect error line 4, column 1: GEO point with tag 1 already exists
