// An unknown variable close to a defined one (a typo) names it: "did you mean".
length = 2;
width = 3;
area = length * widht;            // expect error line 4, column 17: Unknown variable 'widht' (did you mean 'width'?)
