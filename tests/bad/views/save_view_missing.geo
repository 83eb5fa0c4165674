// Save View of a view that does not exist.
Save View[0] "out.pos";
// expect error line 2, column 1: Save View: unknown view 0
