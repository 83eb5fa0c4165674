// Merge of a data file whose format geovm does not read: a Wavefront OBJ file.
Merge "shape.obj";                 // expect error line 2, column 1: Cannot merge 'shape.obj': the .obj format is not supported yet
