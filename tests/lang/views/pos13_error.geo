// A POS 1.3 file announcing two triangles but holding one: an error at its data
// (gmsh 4.8.4 only says "Read error").
Merge "_pos13_short.pos";
// expect error: '_pos13_short.pos', line 6, column 2: 24 values do not fit in the file
