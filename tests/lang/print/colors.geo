// Color gives entities their colour in pictures, by name or {r, g, b}; an unknown name
// is a warning (the picture keeps the default colour) and the script goes on.
Point(1) = {0, 0, 0};
Point(2) = {1, 0, 0};
Point(3) = {0, 1, 0};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 1};
Curve Loop(1) = {1, 2, 3};
Plane Surface(1) = {1};
Color Red { Surface{1}; }
Color {0, 128, 255} { Curve{1, 2}; }
Color NoSuchColour { Point{1}; } // expect warning: Color: unknown color 'NoSuchColour'
Mesh 2;
Print "colors.png";
Printf("%g", FileExists("colors.png")); // expect: 1
