// A macro that calls itself without end.
Macro M
  Call M;
Return
Call M;
// expect error line 3, column 3: Too many nested calls (calling 'M')
