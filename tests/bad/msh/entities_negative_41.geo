// MSH 4.1: a negative entity count.
Merge "entities_negative_41.msh";
// expect error: 'entities_negative_41.msh', line 5, column 1: expected the number of entities (an integer), found '-1'
