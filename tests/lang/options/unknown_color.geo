// Unknown color names are errors.
Geometry.Color.Points = NotAColor;    // expect error line 2, column 1: Unknown color 'NotAColor'
