// Deleting a field that does not exist is an error.
Field[1] = Box;
Delete Field[2];                    // expect error line 3, column 1: Cannot delete field 2: it does not exist
