# lang: the .geo/.pos front end (re2c lexer, lemon grammar, AST) and the bytecode compiler.
geovm_module(lang DEPS common vm)
