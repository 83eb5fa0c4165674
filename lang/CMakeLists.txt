# lang: the .geo/.pos front end (re2c lexer, lemon grammar, AST) and the bytecode compiler.
add_library(lang INTERFACE)
target_link_libraries(lang INTERFACE common vm)
