// Including a file that does not exist.
x = 1;
Include "nothere.geo";            // expect error line 3, column 1: Cannot open file 'nothere.geo'
