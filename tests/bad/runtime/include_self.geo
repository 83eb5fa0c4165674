// A file that includes itself.
Include "include_self.geo";
// expect error line 2, column 1: Too many nested calls or includes
