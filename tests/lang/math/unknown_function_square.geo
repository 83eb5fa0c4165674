// With brackets too: Foo[1] is an item of list Foo.
y = Foo[2];                       // expect error line 2, column 5: Unknown variable 'Foo'
