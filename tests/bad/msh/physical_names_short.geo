// $PhysicalNames announces 3 names and has 1.
Merge "physical_names_short.msh";
// expect error: 'physical_names_short.msh', line 7, column 1: expected a physical dimension (an integer), found '$EndPhysicalNames'
