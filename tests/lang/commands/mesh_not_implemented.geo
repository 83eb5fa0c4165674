// Mesh commands too.
x = 1;
Field[1] = Distance;               // expect error line 3: 'Field' is not implemented yet
