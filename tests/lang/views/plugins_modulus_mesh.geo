// Plugin(ModulusPhase) on mesh-based views (MSH 2.2 $NodeData and $ElementData with two
// steps, real and imaginary parts): node values changed once per node, an element's
// value once per node of the element (three times for a triangle, as gmsh 4.8.4's walk
// does); MinMax then reads the steps. Values from a gmsh 4.8.4 run of this file (the
// files gmsh saves for the views hold the same values).
Merge "_modulus_phase.msh";
Plugin(ModulusPhase).View = 0;
Plugin(ModulusPhase).Run;
Plugin(ModulusPhase).View = 1;
Plugin(ModulusPhase).Run;
Printf("%g %g %g / %g %g %g", PostProcessing.NbViews, View[0].Min, View[0].Max, View[1].NbTimeStep, View[1].Min, View[1].Max); // expect: 2 -1.5708 5 / 2 0.0760912 5.48424
Plugin(MinMax).View = 0; Plugin(MinMax).Run;
Printf("%g %g", View[2].Min, View[2].Max); // expect: -1.5708 1.41421
Plugin(MinMax).View = 1; Plugin(MinMax).Run;
Printf("%g %g %g %g", View[4].Min, View[4].Max, View[5].Min, View[5].Max); // expect: 0.0760912 1.69524 0.303689 5.48424
Printf("%s %s", View[0].Name, View[1].Name); // expect: nd_ModulusPhase.pos ed_ModulusPhase.pos
