// *= and /= are not available for whole lists.
l[] = {1, 2};
l[] *= 2;                         // expect error line 3, column 1: Operators *= and /= are not available for lists ('l')
