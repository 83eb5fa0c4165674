// Mesh commands too.
x = 1;
Mesh 2;                            // expect error line 3: 'Mesh' is not implemented yet
