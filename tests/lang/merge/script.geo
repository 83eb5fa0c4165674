// Merge of a .geo file runs it like Include.
Merge "_part.geo";
Printf("%g", partValue);           // expect: 17
