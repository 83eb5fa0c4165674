// Predefined names.
Printf("%.16g", Pi);              // expect: 3.141592653589793
Printf("%g.%g", GMSH_MAJOR_VERSION, GMSH_MINOR_VERSION); // expect: 4.12
Printf("%g", GMSH_PATCH_VERSION >= 0); // expect: 1
Printf("%g %g", MPI_Size, MPI_Rank); // expect: 1 0
Printf("%g", Cpu >= 0);           // expect: 1
Printf("%g", Memory > 0);         // expect: 1
Printf("%g", TotalMemory > Memory); // expect: 1
