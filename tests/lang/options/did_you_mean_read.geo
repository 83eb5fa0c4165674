// A misspelt option read in an expression gets the closest existing name too.
x = General.Verbosty;             // expect error line 2, column 5: Unknown option 'General.Verbosty' (did you mean 'General.Verbosity'?)
