// The front end's public entry points: parse a .geo/.pos file or a string into a
// Program (lang/ast.h), reporting the first syntax error through the Log, and print
// a Program as an indented tree (-dump_ast).
#pragma once
#include <memory>
#include <string>
#include <string_view>

#include "common/log.h"
#include "lang/ast.h"

namespace geovm::lang {

// Parses the file at `path`. On a syntax error (or an unreadable file) logs
// "Error   : 'file', line L, column C: <message>" followed by the source line and a
// caret, and returns null.
std::unique_ptr<Program> parseFile(const std::string& path, Log& log);

// Parses `text`; `name` is the file name used in messages (e.g. "<string>"). When
// `incomplete` is given it is set to true if the error is only that the text ended too
// early (unexpected end of file, unclosed For/If/Macro, unterminated string or
// comment): the REPL then asks for more lines.
std::unique_ptr<Program> parseString(std::string_view text, const std::string& name, Log& log,
                                     bool* incomplete = nullptr);

// False when the file is a data file rather than a script: it starts with '$'
// (MSH meshes and MSH-style post-processing files such as "$PostFormat").
bool isScriptFile(const std::string& path);

// The indented, stable tree printed by `geovm -dump_ast`.
std::string dumpAst(const Program& program);

}  // namespace geovm::lang
