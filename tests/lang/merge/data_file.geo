// Merge of a data file whose reader does not exist yet.
Merge "mesh.msh";                  // expect error line 2: Cannot merge 'mesh.msh': the .msh format is not supported yet
