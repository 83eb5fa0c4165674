// A value of the wrong kind for an option is an error saying what the option needs.
Field[1] = Threshold;
Field[1].SizeMin = {0.1};           // a one-element list is a number
Field[1].IField = 2;                // deprecated spelling of InField
Field[1].DistMax = "far";           // expect error line 5, column 1: Field 1 (Threshold): option 'DistMax' needs a number, not a string
