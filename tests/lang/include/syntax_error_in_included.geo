// A syntax error in an included file is reported with that file's name and line.
Printf("before");                 // expect: before
Include "lib/_syntax.geo";
Printf("after");
// expect error: 'lib/_syntax.geo', line 3, column 5: syntax error near '='
