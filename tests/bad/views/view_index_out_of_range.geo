// A view option on a view that does not exist.
View "a" { SP(0,0,0){1}; };
View[3].Visible = 0;
// expect error line 3, column 1: View[3] does not exist (1 view)
