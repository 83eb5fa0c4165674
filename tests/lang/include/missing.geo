// Including a file that does not exist.
x = 1;
Include "nothere.geo";            // expect error line 3: Cannot open file 'nothere.geo'
