// Plain view bodies: the body of `View "name" { ... };` made only of primitives with
// number literals (`ST(0,0,0,1,0,0,0,1,0){1,2,3};`, `TIME{0,1};`,
// `INTERPOLATION_SCHEME{{..}}{{..}};`) is data, not code. The parser's driver hands such
// a body to the grammar as one VIEWDATA token (a span of the source), which post/
// decodes into flat arrays when the script runs; a body with any expression, variable or
// string goes through the grammar item by item. See lang/AST.md.
#pragma once

namespace geovm::lang {

// `p` is just after the body's opening '{', `lim` the end of the buffer. Returns the
// position of the body's closing '}' when the body is plain, else null. Plain means a
// sequence of `PRIM(numbers){numbers};` (PRIM one of SP ... TY and their second-order
// forms), `TIME{numbers};` and `INTERPOLATION_SCHEME{{numbers},...}...;`, numbers being
// literals with optional signs, with blanks anywhere and comments between items.
const char* scanPlainViewBody(const char* p, const char* lim);

}  // namespace geovm::lang
