// Built-in functions (manual 2.1.6), checked against Gmsh 4.8.4.
Printf("%g", Acos(1));            // expect: 0
Printf("%g", Asin(1));            // expect: 1.5708
Printf("%g", Atan(1));            // expect: 0.785398
Printf("%g", Atan2(1, -1));       // expect: 2.35619
Printf("%g", Ceil(1.2));          // expect: 2
Printf("%g", Ceil(-1.2));         // expect: -1
Printf("%g", Cos(0));             // expect: 1
Printf("%g", Cosh(0));            // expect: 1
Printf("%g", Exp(1));             // expect: 2.71828
Printf("%g", Fabs(-3));           // expect: 3
Printf("%g", Fmod(7.5, 2));       // expect: 1.5
Printf("%g", Fmod(-7.5, 2));      // expect: -1.5
Printf("%g", Floor(-1.5));        // expect: -2
Printf("%g", Hypot(3, 4));        // expect: 5
Printf("%g", Log(Exp(2)));        // expect: 2
Printf("%g", Log10(1000));        // expect: 3
Printf("%g", Max(1, 5));          // expect: 5
Printf("%g", Min(1, 5));          // expect: 1
Printf("%g", Modulo(-7, 3));      // expect: -1
Printf("%g", Round(2.5));         // expect: 3
Printf("%g", Round(-2.5));        // expect: -2
Printf("%g", Sqrt(16));           // expect: 4
Printf("%g", Sin(Pi / 2));        // expect: 1
Printf("%g", Sinh(0));            // expect: 0
Printf("%g", Tan(0));             // expect: 0
Printf("%g", Tanh(100));          // expect: 1
Printf("%g", Abs(-2));            // expect: 2
r = Rand(10);
Printf("%g", r >= 0 && r <= 10);  // expect: 1
Printf("%g", ArcTan(1) == Atan(1)); // expect: 1
Printf("%g", Sqrt[9]);            // expect: 3
