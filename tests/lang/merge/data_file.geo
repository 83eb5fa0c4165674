// Merge of a data file whose format geovm does not read (yet): a STEP file.
Merge "shape.step";                // expect error line 2, column 1: Cannot merge 'shape.step': the .step format is not supported yet
