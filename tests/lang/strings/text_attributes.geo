// TextAttributes(key, value, ...): the text style code align << 16 | font << 8 | size
// (font: index in Gmsh's font menu; size: General.GraphicsFontSize unless given), and
// the plain BoundingBox; statement. Expected output from a gmsh 4.8.4 run
// (gmsh text_attributes.geo -0) of this very script.
Printf("%g", TextAttributes("Font", "Helvetica"));
// expect: 1039
Printf("%g", TextAttributes("Font", "Courier-Bold", "FontSize", "12", "Align", "TopRight"));
// expect: 329996
Printf("%g", TextAttributes("Align", "Center"));
// expect: 65551
General.GraphicsFontSize = 20;
Printf("%g", TextAttributes("Font", "Symbol"));
// expect: 3092
Point(1) = {0, 0, 0}; Point(2) = {2, 1, 0};
BoundingBox;
Printf("bbox ok");
// expect: bbox ok
