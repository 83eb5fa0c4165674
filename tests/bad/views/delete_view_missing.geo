// Delete View of a view that does not exist.
Delete View[2];
// expect error line 2, column 1: Delete View: unknown view 2
