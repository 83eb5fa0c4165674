// The -dump_ast printer: an indented, stable, readable view of a Program, one node per
// line ("Kind details @line:col" for statements), children indented by two spaces and
// introduced by their field name. Golden tests (tests/lang/ast) compare its output.
#include <string>

#include "lang/parser.h"

namespace geovm::lang {

#define GEOVM_AST_NAME(k) #k,
static const char* const kKindNames[] = {GEOVM_AST_KINDS(GEOVM_AST_NAME)};
#undef GEOVM_AST_NAME

const char* kindName(Kind k) { return kKindNames[int(k)]; }

const char* unOpName(UnOp op) {
  static const char* const n[] = {"-", "!", "+", "++", "--"};
  return n[int(op)];
}
const char* binOpName(BinOp op) {
  static const char* const n[] = {"+",  "-",  "*",  "/",  "%",  "^", "<", ">",  "<=",
                                  ">=", "==", "!=", "&&", "||", "|", "&", "<<", ">>"};
  return n[int(op)];
}
const char* assignOpName(AssignOp op) {
  static const char* const n[] = {"", "=", "+=", "-=", "*=", "/="};
  return n[int(op)];
}

namespace {

const char* subName(Subscript s, bool paren) {
  switch (s) {
    case Subscript::None: return "";
    case Subscript::All: return paren ? "()" : "[]";
    case Subscript::Index: return paren ? "(i)" : "[i]";
    case Subscript::Indices: return paren ? "({..})" : "[{..}]";
  }
  return "";
}

class Dumper {
 public:
  explicit Dumper(const Program& p) : prog_(p) {}
  std::string out;

  void stmts(const StmtList& l, int d) {
    for (const Stmt* s : l) node(s, d);
  }

 private:
  const Program& prog_;
  uint32_t lineHint_ = 0;
  void line(int d, const std::string& s) {
    out.append(size_t(d) * 2, ' ');
    out += s;
    out += '\n';
  }
  std::string at(const Loc& l) {
    uint32_t line, col;
    prog_.lines.locate(l.begin, line, col, lineHint_);
    return " @" + std::to_string(line) + ":" + std::to_string(col);
  }
  static std::string str(std::string_view s) { return std::string(s); }
  static std::string quote(std::string_view s) {
    std::string q;  // appended piece by piece: `"\"" + std::string(s)` trips GCC 12's -Wrestrict
    q.reserve(s.size() + 2);
    q += '"';
    q += s;
    q += '"';
    return q;
  }

  void field(int d, const char* label, const Expr* e) {
    if (!e) return;
    line(d, std::string(label) + ":");
    node(e, d + 1);
  }
  void exprs(int d, const char* label, const ExprList& l) {
    line(d, std::string(label) + ":" + (l.empty() ? " (empty)" : ""));
    for (const Expr* e : l) node(e, d + 1);
  }
  void name(int d, const Name& n) {
    for (const Expr* t : n.tildes()) field(d, "tilde", t);
  }
  static std::string nameText(const Name& n) {
    std::string s = n.ns().empty() ? "" : str(n.ns()) + "::";
    s += str(n.base);
    for (size_t i = 0; i < n.tildes().size; ++i) s += "~{}";
    return s;
  }
  void options(int d, const OnelabOptions& opts) {
    for (const OnelabOption& o : opts) {
      line(d, "option " + str(o.name));
      field(d + 1, "value", o.value);
      for (size_t i = 0; i < o.choiceKeys.size; ++i) {
        line(d + 1, "choice:");
        node(o.choiceKeys[i], d + 2);
        node(o.choiceValues[i], d + 2);
      }
    }
  }
  void block(int d, const Block& b) {
    line(d, "block:");
    for (const BlockItem& it : b) {
      std::string s = "item " + (it.kind.empty() ? std::string("(list)") : quote(it.kind));
      if (it.all) s += " all";
      if (!it.word.empty()) s += " word=" + str(it.word);
      line(d + 1, s);
      if (it.hasList)
        for (const Expr* e : it.list) node(e, d + 2);
      if (it.nested) block(d + 2, *it.nested);
      if (it.command) node(it.command, d + 2);
    }
  }

  // A view body's item: a plain body, an element, or a For / If around items.
  void viewItem(const ViewItem& it, int d) {
    if (it.control) {
      node(it.control, d);
    } else if (it.type.empty()) {
      line(d, "data " + std::to_string(it.data.size()) + " bytes" + at(it.loc));
    } else {
      line(d, "element " + str(it.type) + at(it.loc));
      if (!it.coords.empty()) exprs(d + 1, "coords", it.coords);
      exprs(d + 1, "values", it.values);
    }
  }

  void command(const Command* c, int d) {
    std::string s = "Command " + quote(c->phrase);
    if (c->spelling() != c->phrase) s += " spelled " + quote(c->spelling());
    line(d, s + at(c->loc));
    if (c->tagBracket != Bracket::None)
      exprs(d + 1, c->tagBracket == Bracket::Paren ? "tags()" : "tags[]", c->tags);
    if (c->hasArgs) {
      if (c->argsAll)
        line(d + 1, "args: all");
      else
        exprs(d + 1, "args", c->args());
    }
    if (c->op != AssignOp::None) line(d + 1, std::string("op: ") + assignOpName(c->op));
    if (!c->rhs.empty()) exprs(d + 1, c->rhsBraced ? "rhs{}" : "rhs", c->rhs);
    if (!c->operands().empty()) exprs(d + 1, "operands", c->operands());
    if (!c->word().empty()) line(d + 1, "word: " + str(c->word()));
    for (const ListLit* l : c->lists()) exprs(d + 1, "list", l->items);
    for (const Block* b : c->blocks()) block(d + 1, *b);
    for (const Clause& cl : c->clauses()) {
      line(d + 1, "clause " + quote(cl.name) + (cl.braced ? " {}" : ""));
      for (const Expr* e : cl.args) node(e, d + 2);
    }
    options(d + 1, c->options());
  }

  void node(const Node* n, int d) {
    if (n->isExpr())
      expr(n, d);
    else
      stmt(n, d);
  }

  void expr(const Node* n, int d) {
    switch (n->kind) {
      case Kind::Number: line(d, "Number " + str(prog_.textOf(n->loc))); break;
      case Kind::String: {
        auto* s = n->as<String>();
        line(d, "String " + (s->singleQuoted ? "'" + str(s->text) + "'" : quote(s->text)));
        break;
      }
      case Kind::VarRef: {
        auto* v = n->as<VarRef>();
        line(d, "VarRef " + nameText(v->name) + subName(v->sub, v->paren));
        name(d + 1, v->name);
        if (v->sub == Subscript::Index) field(d + 1, "index", v->index);
        if (v->sub == Subscript::Indices) exprs(d + 1, "indices", v->indices());
        break;
      }
      case Kind::ListSize: {
        auto* s = n->as<ListSize>();
        if (s->member) {
          line(d, "ListSize of member");
          node(s->member, d + 1);
        } else {
          line(d, "ListSize " + nameText(s->name));
          name(d + 1, s->name);
        }
        break;
      }
      case Kind::Unary: {
        auto* u = n->as<Unary>();
        line(d, std::string("Unary ") + unOpName(u->op));
        node(u->operand, d + 1);
        break;
      }
      case Kind::Binary: {
        auto* b = n->as<Binary>();
        line(d, std::string("Binary ") + binOpName(b->op));
        node(b->lhs, d + 1);
        node(b->rhs, d + 1);
        break;
      }
      case Kind::Ternary: {
        auto* t = n->as<Ternary>();
        line(d, "Ternary");
        node(t->cond, d + 1);
        node(t->then, d + 1);
        node(t->otherwise, d + 1);
        break;
      }
      case Kind::Call: {
        auto* c = n->as<Call>();
        line(d, "Call " + str(c->name) + (c->square ? "[]" : "()"));
        for (const Expr* e : c->args) node(e, d + 1);
        break;
      }
      case Kind::ListLit: {
        auto* l = n->as<ListLit>();
        line(d, std::string("ListLit") + (l->items.empty() ? " (empty)" : ""));
        for (const Expr* e : l->items) node(e, d + 1);
        break;
      }
      case Kind::Range: {
        auto* r = n->as<Range>();
        line(d, "Range");
        node(r->from, d + 1);
        node(r->to, d + 1);
        field(d + 1, "step", r->step);
        break;
      }
      case Kind::OptionRef: {
        auto* o = n->as<OptionRef>();
        std::string s = "OptionRef ";
        if (!o->ns.empty()) s += str(o->ns) + "::";
        s += o->categoryExpr ? std::string("(expr)") : str(o->category);
        if (o->index) s += "[i]";
        if (!o->arg.empty()) s += "(" + str(o->arg) + ")";
        for (std::string_view p : o->path) {
          s += '.';
          s += p;
        }
        s += subName(o->sub, o->paren);
        line(d, s);
        field(d + 1, "category", o->categoryExpr);
        field(d + 1, "index", o->index);
        field(d + 1, "subscript", o->subIndex);
        break;
      }
      case Kind::EntityQuery: {
        auto* q = n->as<EntityQuery>();
        line(d, "EntityQuery " + quote(q->phrase) + (q->all ? " all" : ""));
        for (const Expr* e : q->args) node(e, d + 1);
        field(d + 1, "name", q->name);
        break;
      }
      case Kind::OnelabDefine: {
        auto* o = n->as<OnelabDefine>();
        line(d, o->isString ? "OnelabDefine String" : "OnelabDefine Number");
        field(d + 1, "value", o->value);
        options(d + 1, o->options);
        break;
      }
      case Kind::CommandExpr: command(n->as<CommandExpr>()->command, d); break;
      default: break;
    }
  }

  void stmt(const Node* n, int d) {
    switch (n->kind) {
      case Kind::Assign: {
        auto* a = n->as<Assign>();
        line(d, std::string("Assign ") + assignOpName(a->op) + at(a->loc));
        field(d + 1, "target", a->target);
        field(d + 1, "value", a->value);
        break;
      }
      case Kind::IncDec: {
        auto* s = n->as<IncDec>();
        line(d, std::string("IncDec ") + (s->increment ? "++" : "--") + at(s->loc));
        node(s->target, d + 1);
        break;
      }
      case Kind::OptionAssign: {
        auto* a = n->as<OptionAssign>();
        line(d, std::string("OptionAssign ") + assignOpName(a->op) + at(a->loc));
        field(d + 1, "target", a->target);
        field(d + 1, "value", a->value);
        break;
      }
      case Kind::If: {
        auto* s = n->as<If>();
        line(d, "If" + at(s->loc));
        for (size_t i = 0; i < s->branches.size; ++i) {
          const IfBranch& b = s->branches[i];
          line(d + 1, std::string(i ? "elseif" : "if") + at(b.loc));
          field(d + 2, "cond", b.cond);
          line(d + 2, "body:");
          stmts(b.body, d + 3);
        }
        if (s->hasElse) {
          line(d + 1, "else" + at(s->elseLoc));
          stmts(s->elseBody, d + 2);
        }
        break;
      }
      case Kind::For: {
        auto* s = n->as<For>();
        line(d, "For" + (s->var ? " " + nameText(*s->var) : std::string()) + at(s->loc));
        if (s->var) name(d + 1, *s->var);
        field(d + 1, "from", s->from);
        field(d + 1, "to", s->to);
        field(d + 1, "step", s->step);
        field(d + 1, "list", s->list);
        line(d + 1, "body:");
        stmts(s->body, d + 2);
        break;
      }
      case Kind::MacroDef: {
        auto* s = n->as<MacroDef>();
        line(d, std::string(s->isFunction ? "MacroDef (Function)" : "MacroDef") + at(s->loc));
        field(d + 1, "name", s->name);
        line(d + 1, "body:");
        stmts(s->body, d + 2);
        break;
      }
      case Kind::CallMacro:
        line(d, "CallMacro" + at(n->loc));
        node(n->as<CallMacro>()->name, d + 1);
        break;
      case Kind::Include:
        line(d, "Include" + at(n->loc));
        node(n->as<Include>()->path, d + 1);
        break;
      case Kind::Return: line(d, "Return" + at(n->loc)); break;
      case Kind::Exit:
        line(d, "Exit" + at(n->loc));
        field(d + 1, "code", n->as<Exit>()->code);
        break;
      case Kind::Abort: line(d, "Abort" + at(n->loc)); break;
      case Kind::DefineConstant: {
        auto* s = n->as<DefineConstant>();
        line(d, std::string(s->undefine ? "UndefineConstant" : "DefineConstant") + at(s->loc));
        for (const ConstItem& c : s->items) {
          if (c.onelabName)
            line(d + 1, "constant \"" + str(c.onelabName->text) + "\"");
          else
            line(d + 1, "constant " + nameText(c.name) + (c.isList ? "[]" : ""));
          name(d + 2, c.name);
          field(d + 2, "value", c.value);
          options(d + 2, c.options);
        }
        break;
      }
      case Kind::Print: {
        auto* s = n->as<Print>();
        const char* r = s->redirect == Redirect::Write    ? " >"
                        : s->redirect == Redirect::Append ? " >>"
                                                          : "";
        line(d, "Print " + str(s->command) + r + at(s->loc));
        field(d + 1, "format", s->format);
        if (!s->args.empty()) exprs(d + 1, "args", s->args);
        field(d + 1, "file", s->file);
        break;
      }
      case Kind::ViewDef: {
        auto* s = n->as<ViewDef>();
        line(d, "ViewDef" + at(s->loc));
        field(d + 1, "name", s->name);
        for (const ViewItem& it : s->items) viewItem(it, d + 1);
        break;
      }
      case Kind::ViewItemStmt: viewItem(n->as<ViewItemStmt>()->item, d); break;
      case Kind::Command: command(n->as<Command>(), d); break;
      default: break;
    }
  }
};

}  // namespace

std::string dumpAst(const Program& program) {
  Dumper d(program);
  d.out = "Program " + program.file + "\n";
  d.stmts(program.body, 1);
  return d.out;
}

}  // namespace geovm::lang
