// Running a plugin with no view is gmsh 4.8.4's error "View[-1] does not exist".
Plugin(CutPlane).Run; // expect error: View[-1] does not exist
Printf("%g views", PostProcessing.NbViews); // expect: 0 views
