// A NaN in an entity list.
Point(1) = {0, 0, 0};
x[] = Point{Sqrt(-1)};
// expect error line 3, column 7: Tag: NaN is not a valid tag or count (at most 2147483647)
