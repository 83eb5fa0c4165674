// op= works on numeric options, from their default when unset (SizeMax is 1 by default).
Field[1] = Threshold;
Field[1].SizeMax *= 3;
Field[1].SizeMax += 1;
Field[1].CurvesList += 1;           // expect error line 5, column 1: Field 1 of type Threshold has no option 'CurvesList' (its options: InField, DistMin, DistMax, SizeMin, SizeMax, Sigmoid, StopAtDistMax)
