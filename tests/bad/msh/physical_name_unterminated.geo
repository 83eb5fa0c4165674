// A physical name whose quote never closes.
Merge "physical_name_unterminated.msh";
// expect error: 'physical_name_unterminated.msh', line 7, column 1: expected a quoted physical name
