// An unknown name called like a function reads as a list item (l(1) is l[1]): the
// unknown variable is reported when the statement runs.
Printf("printed first");          // expect: printed first
x = Foo(1);                       // expect error line 4, column 5: Unknown variable 'Foo'
