// Two overlapping boxes whose twelve faces are taken as one shell: it intersects itself.
Point(1) = {0, 0, 0, 0.3};
Extrude {1, 0, 0} { Point{1}; }
Extrude {0, 1, 0} { Curve{1}; }
Extrude {0, 0, 1} { Surface{5}; }
Point(100) = {0.5, 0.5, 0.5, 0.3};
Extrude {1, 0, 0} { Point{100}; }
Extrude {0, 1, 0} { Curve{28}; }
Extrude {0, 0, 1} { Surface{32}; }
s[] = Surface{:};
Delete { Volume{1, 2}; }
Surface Loop(1000) = {s[]};
Volume(1000) = {1000};
