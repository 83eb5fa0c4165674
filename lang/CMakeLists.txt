# lang: the .geo/.pos front end (re2c lexer, lemon grammar, AST) and the bytecode compiler.
# The lexer and the parser are generated into the build tree (generated/lang/).
set(LANG_GEN ${CMAKE_BINARY_DIR}/generated/lang)
file(MAKE_DIRECTORY ${LANG_GEN})

# lemon writes grammar.c (compiled as C++) and grammar.h (the token codes); it fails on
# any parsing conflict.
add_custom_command(
  OUTPUT ${LANG_GEN}/grammar.c ${LANG_GEN}/grammar.h
  COMMAND ${LEMON_EXECUTABLE} -q -T${LEMON_TEMPLATE} -d${LANG_GEN} ${CMAKE_CURRENT_SOURCE_DIR}/grammar.y
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/grammar.y ${LEMON_TEMPLATE}
  COMMENT "lemon lang/grammar.y"
  VERBATIM)
add_custom_command(
  OUTPUT ${LANG_GEN}/lexer.cpp
  COMMAND ${RE2C_EXECUTABLE} -W --no-generation-date -o ${LANG_GEN}/lexer.cpp ${CMAKE_CURRENT_SOURCE_DIR}/lexer.re
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lexer.re ${LANG_GEN}/grammar.h
  COMMENT "re2c lang/lexer.re"
  VERBATIM)
set_source_files_properties(${LANG_GEN}/grammar.c PROPERTIES LANGUAGE CXX)

geovm_module(lang DEPS common vm SOURCES ${LANG_GEN}/grammar.c ${LANG_GEN}/lexer.cpp)
# The generated parser trips a few warnings that are not ours to fix.
set_source_files_properties(${LANG_GEN}/grammar.c PROPERTIES COMPILE_OPTIONS "-Wno-unused-variable;-Wno-implicit-fallthrough")
