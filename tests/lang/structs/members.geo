// Structures: members, tags per namespace, Append, Enum, DimNameSpace, NameStruct.
Struct S1 [ A 11, B "text", L {1, 2, 3}, SL Str[{"x", "y"}] ];
Struct S2 [ Type 2, Tag 10 ];
t3 = Struct S3 [ Type 3 ];
Printf("%g %g %g", S1.Tag, S2.Tag, t3);  // expect: 1 10 11
Printf("%g %g", S1.A, S1.L(2));          // expect: 11 3
Printf(S1.B);                            // expect: text
Printf("%g %g", #S1.L(), #S1.SL());      // expect: 3 2
Printf(S1.SL(1));                        // expect: y
Printf("%g", S2);                        // expect: 10
Struct NS::P [ Type 1 ];
Struct NS::Q [ Type 2 ];
Printf("%g %g", NS::Q.Tag, DimNameSpace(NS)); // expect: 2 2
Printf("%g", DimNameSpace());            // expect: 3
Printf(NameStruct[NS::#2]);              // expect: Q
Printf(NameStruct(#1));                  // expect: S1
n = "P";
Printf("%g", NS::S2N[n].Type);           // expect: 1
Struct NS::Q (Append) [ Extra 5 ];
Printf("%g %g", NS::Q.Type, NS::Q.Extra); // expect: 2 5
Struct E::T [ Enum, NONE, PHYS, SKIN ];
Struct E::T (Append) [ Enum, MORE ];
Struct E::U [ Enum, A 10, B, C 20, D ];
Printf("%g %g %g %g", E::T.NONE, E::T.SKIN, E::T.MORE, E::U.D); // expect: 0 2 3 21
Printf("%g %g", Exists(S1.A), Exists(S1.Nope)); // expect: 1 0
Printf("%g %g", GetForced(S1.L(1), -1), GetForced(S1.L(99), -1)); // expect: 2 -1
Printf("%g", GetForced(S1.Nope, 7));     // expect: 7
x = S1.Nope;                             // expect error line 28, column 5: Unknown member 'Nope' of structure 'S1'
