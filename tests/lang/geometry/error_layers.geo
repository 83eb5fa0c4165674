// Extrusion layers need as many heights as element counts.
Point(1) = {0, 0, 0};
Extrude {1, 0, 0} { Point{1}; Layers{ {2, 3}, {1} }; }   // expect error line 3, column 1: Layers: 2 element counts for 1 heights
