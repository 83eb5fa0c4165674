#!/usr/bin/env python3
"""Re-applies the geocmd branch's hook lines to the VM developer's files after a merge
of branch `vm` (conflicts are resolved in favour of their version, then this runs).
Idempotent: a hook already in place is left alone. Hooks:
  lang/compiler_impl.h   declarations of moduleCommand/entityQuery (compile_commands.cpp)
  lang/compiler.cpp      generalCommand's fallback -> moduleCommand(c, 0)
  lang/compiler_expr.cpp EntityQuery -> entityQuery, CommandExpr -> moduleCommand(.., 1),
                         newp/newl/... -> the natives geo.newp ...
  app/driver.cpp         finishBatch: -0/-1 meshing and output (stdlib/geo_common.h)"""
import os, sys
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

def edit(path, old, new, marker):
    p = os.path.join(ROOT, path)
    s = open(p).read()
    if marker in s:
        return
    if old not in s:
        sys.exit(f'{path}: hook point not found:\n{old}')
    open(p, 'w').write(s.replace(old, new, 1))

edit('lang/compiler_impl.h', '  void generalCommand(const Command& c);\n',
     '''  void generalCommand(const Command& c);
  // Module commands and entity queries (compile_commands.cpp).
  void moduleCommand(const Command& c, int mode);
  void entityQuery(const EntityQuery& q);
  std::string commandPart(const ExprList& items, const Loc& loc, bool separate);
  void commandBlock(const Block& block, std::string& descriptor);
  uint32_t argc_ = 0;  // values pushed for the module command being compiled
''', 'void moduleCommand(')
edit('lang/compiler.cpp', '  notImplemented(c.loc, c.spelling.empty() ? phrase : c.spelling);\n}',
     '  moduleCommand(c, 0);  // module commands: lang/compile_commands.cpp\n}', 'moduleCommand(c, 0)')
edit('lang/compiler_expr.cpp',
     '    case Kind::EntityQuery: notImplemented(e->loc, e->as<EntityQuery>()->phrase); return;',
     '    case Kind::EntityQuery: entityQuery(*e->as<EntityQuery>()); return;', 'entityQuery(*e')
edit('lang/compiler_expr.cpp', '''    case Kind::CommandExpr: {
      const Command* c = e->as<CommandExpr>()->command;
      notImplemented(e->loc, c->spelling.empty() ? c->phrase : c->spelling);
      return;
    }''', '    case Kind::CommandExpr: moduleCommand(*e->as<CommandExpr>()->command, 1); return;',
     'moduleCommand(*e->as<CommandExpr>')
edit('lang/compiler_expr.cpp', '''      notImplemented(v.loc, n);
      return true;''', '''      callNative(fmt::format("geo.{}", n).c_str(), 0, v.loc);  // stdlib/geo_natives.cpp
      return true;''', 'fmt::format("geo.{}", n)')
edit('app/driver.cpp', '#include "stdlib/session.h"',
     '#include "stdlib/geo_common.h"\n#include "stdlib/session.h"', 'stdlib/geo_common.h')
d = open(os.path.join(ROOT, 'app/driver.cpp')).read()
if 'stdlib::meshModel' not in d:
    a = d.index('// What comes after the scripts: batch meshing')
    b = d.index('\n}\n', a) + 3
    d = d[:a] + '''// What comes after the scripts: -0/-1 (and -2/-3 up to 1D, then an error) and the
// output file (stdlib/geo_common.h), as gmsh's batch mode does.
int finishBatch(const CommandLine& cl, stdlib::Session& session, Log& log) {
  if (cl.exitAfterParse || (cl.meshDim < 0 && !cl.save)) return 0;
  try {
    if (cl.meshDim >= 0) stdlib::meshModel(session, cl.meshDim);
    std::string out = cl.output;
    if (out.empty()) {
      const std::string first = cl.files.empty() ? std::string("untitled.geo") : cl.files[0];
      auto w = stdlib::writeSettings(session);
      mesh::Format f = w.format == int(mesh::Format::Auto) ? mesh::Format::Msh : mesh::Format(w.format);
      out = first.substr(0, first.size() - extensionOf(first).size()) + "." + mesh::formatName(f);
    }
    stdlib::saveMesh(session, out);
  } catch (const ScriptError& e) {
    log.error(e.what());
    return 1;
  }
  return 0;
}
''' + d[b:]
    d = d.replace('  return finishBatch(cl, log);', '  return finishBatch(cl, session, log);')
    open(os.path.join(ROOT, 'app/driver.cpp'), 'w').write(d)
