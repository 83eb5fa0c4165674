// The bytecode compiler (see compiler.h): parsed views, `View "name" { ... };`.
//
// A view becomes a sequence of natives (stdlib/post_natives.cpp): post.ViewBegin(name),
// then per item either post.ViewDataFile(file, offset, length, file size, line, column,
// once) for a plain body of a file (its byte range, decoded by post/io/ when the script
// runs: lang/view_body.h; `once` outside loops, where the body is decoded from the text
// the runner hands over with the chunk, and only once), post.ViewData(text, file, line, column) for
// one of a string (the REPL, -dump of strings), or, for items with expressions, post.ViewItem(type,
// number of coordinates, coordinates..., values...), post.ViewTime(values...) and
// post.ViewInterpolation(rows, row..., rows, row...), and last post.ViewEnd(), which adds the view.
#include <fmt/format.h>

#include "lang/compiler_impl.h"

namespace geovm::lang {

using vm::Op;

void Compiler::viewDefinition(const ViewDef& v) {
  expr(v.name);
  callNativeDiscard(vm::InternalNative::PostViewBegin, 1, v.loc);
  for (const ViewItem& it : v.items) viewItem(it);
  callNativeDiscard(vm::InternalNative::PostViewEnd, 0, v.loc);
}

// One item of a view body; a For or If around items is compiled as the statement it
// is, its items (ViewItemStmt) coming back here.
void Compiler::viewItem(const ViewItem& it) {
  if (it.control) {
    statement(it.control);
  } else if (it.type.empty()) {  // a plain body
    uint32_t line, col;
    prog_.lines.locate(it.loc.begin, line, col, lineHint_);
    if (prog_.onDisk) {  // no copy: the byte range of the file, mapped when it runs
      emitWith(Op::CONST, it.loc, {chunk_.addStringConstant(prog_.file)});
      emitWith(Op::CONST, it.loc,
               {chunk_.addConstant(double(it.data.data() - prog_.source.data()))});
      emitWith(Op::CONST, it.loc, {chunk_.addConstant(double(it.data.size()))});
      emitWith(Op::CONST, it.loc, {chunk_.addConstant(double(prog_.fileSize))});
    } else {
      // One copy of the text (addStringConstant would keep a second one for sharing).
      emitWith(Op::CONST, it.loc, {chunk_.addConstant(vm::Value::makeStr(std::string(it.data)))});
      emitWith(Op::CONST, it.loc, {chunk_.addStringConstant(chunk_.file)});
    }
    emitWith(Op::CONST, it.loc, {chunk_.addConstant(double(line))});
    emitWith(Op::CONST, it.loc, {chunk_.addConstant(double(col))});
    if (prog_.onDisk) {
      bool once = regTop_ == 0;  // not inside a For loop of this chunk
      chunk_.wantsText = chunk_.wantsText || once;
      emitWith(Op::CONST, it.loc, {chunk_.addConstant(once ? 1. : 0.)});
    }
    callNativeDiscard(
        prog_.onDisk ? vm::InternalNative::PostViewDataFile : vm::InternalNative::PostViewData,
        prog_.onDisk ? 7 : 4, it.loc);
  } else if (it.type == "TIME") {
    for (const Expr* e : it.values) expr(e);
    callNativeDiscard(vm::InternalNative::PostViewTime, it.values.size, it.loc);
  } else if (it.type == "INTERPOLATION_SCHEME") {
    uint32_t argc = 0;
    for (const Expr* m : it.values) {
      const ListLit* rows = m->as<ListLit>();
      if (!rows) fail(m->loc, "INTERPOLATION_SCHEME takes braced matrices: {{row}, {row}, ...}");
      emitWith(Op::CONST, m->loc, {chunk_.addConstant(double(rows->items.size))});
      for (const Expr* r : rows->items) expr(r);
      argc += 1 + rows->items.size;
    }
    callNativeDiscard(vm::InternalNative::PostViewInterpolation, argc, it.loc);
  } else {
    emitWith(Op::CONST, it.loc, {chunk_.addStringConstant(std::string(it.type))});
    emitWith(Op::CONST, it.loc, {chunk_.addConstant(double(it.coords.size))});
    for (const Expr* e : it.coords) expr(e);
    for (const Expr* e : it.values) expr(e);
    callNativeDiscard(vm::InternalNative::PostViewItem, 2 + it.coords.size + it.values.size,
                      it.loc);
  }
}

// View.ColorTable = {Red, {0, 0, 255}, ...}; View[i].ColorTable = ...:
// post.ColorTable(view or -1, color...), a color being a name or {r, g, b[, a]}.
void Compiler::colorTableStore(const OptionRef& o, AssignOp op, const Expr* value, const Loc& loc) {
  const ListLit* colors = value ? value->as<ListLit>() : nullptr;
  if (op != AssignOp::Assign || !colors)
    fail(loc, "A color table is set with ColorTable = {color, ...}");
  if (o.index)
    expr(o.index);
  else
    emitWith(Op::CONST, o.loc, {chunk_.addConstant(-1.)});
  for (const Expr* c : colors->items) {
    if (isColorName(c))
      emitWith(Op::CONST, c->loc,
               {chunk_.addStringConstant(std::string(c->as<VarRef>()->name.base))});
    else
      expr(c);
  }
  callNativeDiscard(vm::InternalNative::PostColorTable, 1 + colors->items.size, loc);
}

}  // namespace geovm::lang
