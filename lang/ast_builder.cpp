// The node builders called by the grammar actions (see ast_builder.h): each allocates
// and fills AST nodes in the arena, sets their source spans, and applies the few
// syntactic normalisations documented in lang/AST.md (canonical phrases, braced
// right-hand sides unpacked, groups told apart as expression lists or blocks).
#include "lang/ast_builder.h"

#include <charconv>
#include <cstdlib>

#include "lang/grammar.h"

namespace geovm::lang {
namespace {

// Canonical phrases that are not just the keywords' canonical spellings joined.
struct PhraseFix {
  const char* from;
  const char* to;
};
// clang-format off
constexpr PhraseFix kPhraseFixes[] = {
    {"Ruled Surface", "Surface"},
    {"Characteristic Length", "MeshSize"},
    {"Compound Line", "Compound Curve"},
};
// clang-format on

// A group is a block (of entity items) when an item is followed by ';' or when it
// holds a block-only item; otherwise it is an expression list.
bool isBlock(const Group* g) { return g->hasSemicolon || g->hasItems; }

// True if an expression group holds entity queries or commands (a transform list).
bool holdsEntities(const Group* g) {
  for (const Expr* e : g->exprs)
    if (e->kind == Kind::EntityQuery || e->kind == Kind::CommandExpr) return true;
  return false;
}

}  // namespace

std::string_view AstBuilder::intern(std::string_view s) {
  char* p = static_cast<char*>(a.alloc(s.size() + 1, 1));
  std::memcpy(p, s.data(), s.size());
  p[s.size()] = 0;
  return {p, s.size()};
}

// ---------------------------------------------------------------------------------------
// Expressions

Expr* AstBuilder::number(const Token& t) { return mk<Number>(loc(t)); }

Expr* AstBuilder::string(const Token& t) {
  auto* s = mk<String>(loc(t));
  s->text = t.view();
  s->singleQuoted = t.singleQuoted();
  return s;
}

// Every Name the grammar builds lives inside the VarRef that will usually hold it, so
// var() reuses that node instead of copying the Name into a new one (a VarRef's
// offset of `name` is computed once: VarRef is not standard-layout for offsetof).
namespace {
size_t nameOffsetInVarRef() {
  static const size_t offset = [] {
    VarRef v;
    return size_t(reinterpret_cast<char*>(&v.name) - reinterpret_cast<char*>(&v));
  }();
  return offset;
}
}  // namespace

Name* AstBuilder::name(const Token& id, const Token* ns) {
  Name* n = &a.make<VarRef>()->name;
  n->base = id.view();
  n->loc = ns ? join(*ns, id) : loc(id);
  if (ns) more(n).ns = ns->view();
  return n;
}

Name* AstBuilder::tilde(Name* n, Expr* e, const Token& close) {
  more(n).tildes.push(a, e);
  n->loc = join(n->loc, close);
  return n;
}

VarRef* AstBuilder::var(Name* n, Subscript s, bool paren, Expr* index, const Token* close) {
  auto* v = reinterpret_cast<VarRef*>(reinterpret_cast<char*>(n) - nameOffsetInVarRef());
  v->loc = close ? join(n->loc, *close) : n->loc;
  v->paren = paren;
  v->sub = s;
  if (s == Subscript::Index && index->kind == Kind::ListLit) v->sub = Subscript::Indices;
  v->index = index;
  return v;
}

Expr* AstBuilder::unary(UnOp op, const Token& t, Expr* e) {
  if (op == UnOp::Neg && e->kind == Kind::Number) {  // fold "-1" into the literal
    auto* n = e->as<Number>();
    uint32_t at = n->literalAt + (n->loc.begin - loc(t).begin);
    if (at <= UINT16_MAX) {  // (else, with a comment of 64 KiB between, stays a Unary)
      n->negated = !n->negated;
      n->literalAt = uint16_t(at);
      n->loc = join(loc(t), n->loc);
      return n;
    }
  }
  auto* u = mk<Unary>(join(loc(t), e->loc));
  u->op = op;
  u->operand = e;
  return u;
}

Expr* AstBuilder::binary(BinOp op, Expr* l, Expr* r) {
  auto* b = mk<Binary>(join(l->loc, r->loc));
  b->op = op;
  b->lhs = l;
  b->rhs = r;
  return b;
}

Expr* AstBuilder::ternary(Expr* c, Expr* x, Expr* y) {
  auto* t = mk<Ternary>(join(c->loc, y->loc));
  t->cond = c;
  t->then = x;
  t->otherwise = y;
  return t;
}

Expr* AstBuilder::hash(const Token& h, Expr* e) {
  Loc l = join(loc(h), e->loc);
  if (auto* v = e->as<VarRef>(); v && v->sub == Subscript::All) {
    auto* s = mk<ListSize>(l);
    s->name = v->name;
    return s;
  }
  if (auto* o = e->as<OptionRef>(); o && o->sub == Subscript::All) {
    auto* s = mk<ListSize>(l);
    s->member = o;
    return s;
  }
  auto* c = mk<Call>(l);  // `#2` in NameStruct(#2): the structure index
  c->name = "#";
  c->args.push(a, e);
  return c;
}

Expr* AstBuilder::scopedIndex(const Token& ns, Expr* e) {
  auto* c = mk<Call>(join(loc(ns), e->loc));  // NS::#2 in NameStruct[NS::#2]
  c->name = "::#";
  auto* v = mk<VarRef>(loc(ns));
  v->name.base = ns.view();
  v->name.loc = loc(ns);
  c->args.push(a, v);
  c->args.push(a, e);
  return c;
}

Expr* AstBuilder::call(const Token& f, ExprList* args, bool square, const Token& close) {
  auto* c = mk<Call>(join(f, close));
  c->name = f.view();
  c->args = *args;
  c->square = square;
  return c;
}

Expr* AstBuilder::listLit(const Token& open, ExprList* items, const Token& close) {
  auto* l = mk<ListLit>(join(open, close));
  l->items = *items;
  return l;
}

Expr* AstBuilder::range(Expr* from, Expr* to, Expr* step) {
  auto* r = mk<Range>(join(from->loc, (step ? step : to)->loc));
  r->from = from;
  r->to = to;
  r->step = step;
  return r;
}

OptionRef* AstBuilder::option(const Token& cat, const Token* arg, Expr* index, const Token& word) {
  auto* o = mk<OptionRef>(join(cat, word));
  o->category = cat.view();
  o->index = index;
  if (arg) {
    o->arg = arg->view();
    return o;  // Plugin(Name).Option: the caller appends the option word
  }
  o->path.push(a, word.view());
  return o;
}

OptionRef* AstBuilder::optionOfName(Name* n, Expr* index, const Token& word) {
  auto* o = mk<OptionRef>(join(n->loc, word));
  o->ns = n->ns();
  o->category = n->base;
  o->index = index;
  o->path.push(a, word.view());
  return o;
}

OptionRef* AstBuilder::optionOfExpr(const Token* ns, const Token& f, ExprList* args,
                                    const Token& word) {
  auto* o = mk<OptionRef>(join(ns ? *ns : f, word));
  if (ns) o->ns = ns->view();
  auto* c = mk<Call>(join(f, word));
  c->name = f.view();
  c->args = *args;
  c->square = true;
  o->categoryExpr = c;
  o->path.push(a, word.view());
  return o;
}

OptionRef* AstBuilder::optionPath(OptionRef* o, const Token& word) {
  o->path.push(a, word.view());
  o->loc = join(o->loc, word);
  return o;
}

OptionRef* AstBuilder::optionSub(OptionRef* o, Subscript s, bool paren, Expr* index,
                                 const Token& close) {
  o->sub = s;
  o->paren = paren;
  o->subIndex = index;
  o->loc = join(o->loc, close);
  return o;
}

Expr* AstBuilder::entity(const Phrase* p, EntArgs* args) {
  auto* q = mk<EntityQuery>(join(p->loc, args->loc));
  q->phrase = p->canonical;
  release(p);
  q->all = args->all;
  q->args = args->list;
  return q;
}

EntArgs* AstBuilder::entArgs(const Token& open, ExprList* l, bool all, const Token& close) {
  EntArgs* e = a.make<EntArgs>();
  if (l) {
    e->list = *l;
    release(l);
  }
  e->all = all;
  e->loc = join(open, close);
  return e;
}

// Gmsh's old spelling of {:} as a command's targets: "*" or "all". Any other string is a
// syntax error at the string, as in Gmsh ("Unknown special string for list replacement").
EntArgs* AstBuilder::entArgsAll(const Token& s) {
  EntArgs* e = a.make<EntArgs>();
  e->all = true;
  e->loc = loc(s);
  if (s.view() != "*" && s.view() != "all" && !failed) {
    errorAt(e->loc);
    errTok = s;  // the error names the whole string
  }
  return e;
}

Expr* AstBuilder::onelabDefine(const Token& kw, ExprList* values, OnelabOptions* opts,
                               const Token& close) {
  auto* d = mk<OnelabDefine>(join(kw, close));
  d->isString = kw.view() == "DefineString";
  if (values->size == 1) {
    d->value = (*values)[0];
  } else {  // several values: a list
    auto* l = mk<ListLit>(join((*values)[0]->loc, values->back()->loc));
    l->items = *values;
    d->value = l;
  }
  if (opts) d->options = *opts;
  return d;
}

OnelabOption* AstBuilder::onelabOption(const Token& name, Expr* value) {
  OnelabOption& o = *a.make<OnelabOption>();
  o.name = name.view();
  o.value = value;
  o.loc = value ? join(loc(name), value->loc) : loc(name);
  return &o;
}

OnelabOption* AstBuilder::onelabChoices(const Token& name, ExprList* keys, ExprList* values,
                                        const Token& close) {
  OnelabOption& o = *a.make<OnelabOption>();
  o.name = name.view();
  o.choiceKeys = *keys;
  o.choiceValues = *values;
  o.loc = join(name, close);
  return &o;
}

Expr* AstBuilder::bracedExpr(Group* g) {
  ListLit* l = newListLit();
  l->loc = g->loc;
  if (!g->hasItems) {
    l->items = g->exprs;  // shared, never grown again
  } else {
    for (const auto& it : g->mixed)
      if (it.expr) l->items.push(a, it.expr);
  }
  if (isBlock(g))
    blockExprs.emplace_back(l, g);
  else
    freeGroups_.push_back(g);  // only its items live on, in the ListLit
  return l;
}

void AstBuilder::checkBlocks() {
  if (!blockExprs.empty()) errorAt(blockExprs.front().first->loc);
}

void AstBuilder::errorAt(const Loc& l) {
  if (failed) return;
  failed = true;
  errMajor = kBuilderError;
  errTok = Token{};
  errTok.p = prog->source.data() + l.begin;
  errTok.len = 1;
}

Expr* AstBuilder::postfix(UnOp op, VarRef* v, const Token& t) {
  auto* u = mk<Unary>(join(v->loc, t));
  u->op = op;
  u->operand = v;
  return u;
}

Expr* AstBuilder::entityByName(const Phrase* p, const Token& name) {
  auto* q = mk<EntityQuery>(join(p->loc, name));
  q->phrase = p->canonical;
  release(p);
  q->name = string(name);
  return q;
}

Expr* AstBuilder::commandExpr(Command* c) {
  auto* e = mk<CommandExpr>(c->loc);
  e->command = c;
  return e;
}

// ---------------------------------------------------------------------------------------
// Phrases

Phrase* AstBuilder::phrase(const Token& t) {
  Phrase* p = newPhrase();
  *p = Phrase{t.view(), t.canonical(), loc(t)};
  return p;
}

Phrase* AstBuilder::phrase(const Phrase* p, const Token& t) {
  Phrase& r = *newPhrase();
  r.loc = join(p->loc, t);
  r.spelling = intern(std::string(p->spelling) + " " + std::string(t.view()));
  std::string canon = std::string(p->canonical) + " " + std::string(t.canonical());
  for (const auto& f : kPhraseFixes)
    if (canon == f.from) canon = f.to;
  r.canonical = canon == r.spelling ? r.spelling : intern(canon);
  release(p);
  return &r;
}

// ---------------------------------------------------------------------------------------
// Groups and clauses

Group* AstBuilder::groupItem(Group* g, Expr* e, BlockItem* item) {
  if (!g) g = newGroup();
  if (item && !g->hasItems) {  // switch to the mixed representation
    g->hasItems = true;
    for (Expr* x : g->exprs) g->mixed.push(a, GroupItem{x, nullptr});
  }
  if (g->hasItems)
    g->mixed.push(a, GroupItem{e, item});
  else
    g->exprs.push(a, e);
  return g;
}

Group* AstBuilder::group(const Token& open, Group* g, const Token& close) {
  if (!g) g = newGroup();
  g->loc = join(open, close);
  return g;
}

Group* AstBuilder::groupAll(const Token& open, const Token& close) {
  Group* g = a.make<Group>();
  g->all = true;
  g->loc = join(open, close);
  return g;
}

BlockItem* AstBuilder::blockItem(const Token& kw, const Token* kw2, Group* g, Expr* e) {
  BlockItem* b = a.make<BlockItem>();
  b->loc = loc(kw);
  if ((kw.view() == "Using" || kw.view() == "Recursive") && kw2) {
    // Using Index[e], Using View[e], Recursive Delete (a boolean's option)
    b->kind = intern(std::string(kw.view()) + " " + std::string(kw2->view()));
  } else {
    b->kind = kw.canonical();
    if (kw2) b->word = kw2->canonical();
  }
  if (e) {
    b->hasList = true;
    b->list.push(a, e);
    b->loc = join(b->loc, e->loc);
  }
  if (g) {
    b->loc = join(b->loc, g->loc);
    if (isBlock(g) || holdsEntities(g) || kw.len == 0) {  // Duplicata { Point{1}; }
      Block* nested = a.make<Block>();
      List<GroupItem> items = g->mixed;
      if (!g->hasItems)
        for (Expr* x : g->exprs) items.push(a, GroupItem{x, nullptr});
      for (const auto& it : items) {
        if (it.item) {
          nested->push(a, *it.item);
          continue;
        }
        BlockItem x;
        x.loc = it.expr->loc;
        if (auto* q = it.expr->as<EntityQuery>()) {
          x.kind = q->phrase;
          x.all = q->all;
          x.hasList = true;
          x.list = q->args;
        } else if (auto* c = it.expr->as<CommandExpr>()) {
          x.kind = c->command->phrase;
          if (x.kind == "Duplicata")  // Duplicata{..} inside a block: its copies
            x.nested = c->command->blocks()[0];
          else
            x.command = c->command;
        } else {
          x.kind = "";
          x.hasList = true;
          x.list.push(a, it.expr);
        }
        nested->push(a, x);
      }
      b->nested = nested;
    } else {  // Layers{..}: an expression list
      b->hasList = true;
      b->list = g->exprs;
    }
  }
  return b;
}

GroupItem AstBuilder::holeItem(const Token& kw, Expr* tag, Group* surfaces, Expr* distance) {
  BlockItem* b = a.make<BlockItem>();
  b->kind = kw.canonical();
  b->hasList = true;
  b->list.push(a, tag);
  b->list.push(a, distance);
  for (Expr* e : surfaces->exprs) b->list.push(a, e);
  b->loc = join(loc(kw), distance->loc);
  return gitem(nullptr, b);
}

Clause* AstBuilder::clause(const Phrase* p, ExprList* args, bool braced, const Loc& end) {
  Clause& c = *a.make<Clause>();
  c.name = p->canonical;
  if (args) c.args = *args;
  c.braced = braced;
  c.loc = join(p->loc, end);
  release(p);
  return &c;
}

Clause* AstBuilder::clauseOfEnt(const Token& in, const Phrase* p, EntArgs* args) {
  Clause& c = *a.make<Clause>();
  c.name = intern("In " + std::string(p->canonical));
  c.args = args->list;
  c.braced = true;
  c.loc = join(loc(in), args->loc);
  release(p);
  return &c;
}

Clause* AstBuilder::usingClause(const Token& u, Expr* e) {
  Clause& c = *a.make<Clause>();
  c.loc = join(loc(u), e->loc);
  if (auto* q = e->as<EntityQuery>()) {  // Using Point{..} (OpenCASCADE surface filling)
    c.name = intern("Using " + std::string(q->phrase));
    c.args = q->args;
    c.braced = true;
    return &c;
  }
  c.name = "Using";  // Compound Spline(1) = {..} Using 5;
  c.args.push(a, e);
  return &c;
}

// ---------------------------------------------------------------------------------------
// Commands

Command* AstBuilder::command(const Phrase* p) {
  auto* c = mk<Command>(p->loc);
  c->phrase = p->canonical;
  if (c->phrase == "Curve") c->phrase = "Line";  // Line(1) and Curve(1) define segments
  setSpelling(c, p->spelling);
  release(p);
  return c;
}

Command* AstBuilder::cmdTags(Command* c, Bracket b, ExprList* tags, const Token& close) {
  c->tagBracket = b;
  c->tags = *tags;
  release(tags);
  c->loc = join(c->loc, close);
  return c;
}

Command* AstBuilder::cmdArgs(Command* c, EntArgs* args) {
  c->hasArgs = true;
  c->argsAll = args->all;
  if (!args->list.empty()) more(c).args = args->list;
  c->loc = join(c->loc, args->loc);
  return c;
}

Command* AstBuilder::cmdRhs(Command* c, AssignOp op, Expr* e) {
  c->op = op;
  if (!e) return c;
  if (auto* l = e->as<ListLit>()) {
    c->rhsBraced = true;
    c->rhs = l->items;
    bool pending = false;  // an entity block still to be reported keeps its node
    for (const auto& b : blockExprs) pending |= b.first == l;
    if (!pending) freeListLits_.push_back(l);  // unpacked: the node itself is dead
  } else {
    c->rhs.push(a, e);
  }
  c->loc = join(c->loc, e->loc);
  return c;
}

// `= expr` (a braced list is unpacked into rhs with rhsBraced), or `= {..}{..}` /
// `= { Volume{1}; Delete; }`: braced groups sorted by cmdGroups.
Command* AstBuilder::cmdDefRhs(Command* c, AssignOp op, const DefRhs& r) {
  const DefRhs* rhs = &r;
  Group* first = nullptr;
  for (size_t i = 0; i < blockExprs.size(); ++i)
    if (blockExprs[i].first == rhs->expr) {
      first = blockExprs[i].second;
      blockExprs.erase(blockExprs.begin() + long(i));
      break;
    }
  if (!first && !rhs->groups) return cmdRhs(c, op, rhs->expr);
  c->op = op;
  List<Group*>* all = list<Group*>();
  if (first) {
    all->push(a, first);
  } else {  // `{..}` followed by more groups: rebuild the first group from the list
    Group* g = a.make<Group>();
    g->loc = rhs->expr->loc;
    g->exprs = rhs->expr->as<ListLit>()->items;
    all->push(a, g);
  }
  if (rhs->groups)
    for (Group* g : *rhs->groups) all->push(a, g);
  return cmdGroups(c, all);
}

Command* AstBuilder::periodicOld(Command* c, Expr* tag, EntArgs* bnd, Expr* masterTag,
                                 EntArgs* masterBnd) {
  // Periodic Surface 28 {11, 10} = 6 {1, 4}: tags [28], args [11, 10], op =, rhs [6],
  // clause "Boundary" [1, 4].
  c->tagBracket = Bracket::None;
  c->tags.push(a, tag);
  cmdArgs(c, bnd);
  c->op = AssignOp::Assign;
  c->rhs.push(a, masterTag);
  Clause cl;
  cl.name = "Boundary";
  cl.args = masterBnd->list;
  cl.braced = true;
  cl.loc = masterBnd->loc;
  more(c).clauses.push(a, cl);
  c->loc = join(c->loc, masterBnd->loc);
  return c;
}

Command* AstBuilder::cmdRhsStrings(Command* c, AssignOp op, ExprList* strings) {
  c->op = op;
  c->rhs = *strings;
  c->loc = join(c->loc, strings->back()->loc);
  return c;
}

// Sorts the braced groups of a command: the first expression-list group (when no
// block came before it) is `args`, later groups are blocks when they hold entity items
// (`;`-separated, block-only items, entity queries or nested commands, or are empty
// after a block: `BooleanFragments{..}{ }`), other expression lists go to `lists`.
Command* AstBuilder::cmdGroups(Command* c, List<Group*>* groups) {
  for (Group* g : *groups) {
    c->loc = join(c->loc, g->loc);
    bool first = !c->hasArgs && c->blocks().empty() && c->lists().empty();
    bool block =
        isBlock(g) || (!first && (holdsEntities(g) || (g->exprs.empty() && !c->blocks().empty())));
    if (block) {
      BlockItem* holder = blockItemFromGroup(g);
      more(c).blocks.push(a, holder->nested ? holder->nested : a.make<Block>());
    } else if (first) {
      c->hasArgs = true;
      c->argsAll = g->all;
      if (!g->exprs.empty()) more(c).args = g->exprs;
    } else {
      auto* ll = mk<ListLit>(g->loc);
      ll->items = g->exprs;
      more(c).lists.push(a, ll);
    }
  }
  return c;
}

BlockItem* AstBuilder::blockItemFromGroup(Group* g) {
  Token t{};
  t.p = prog->source.data() + g->loc.begin;
  return blockItem(t, nullptr, g, nullptr);
}

// `Transfinite Surface(1) = {..};`, `Recombine Surface(2);`: the old parenthesised
// target list is stored as `args` like `{..}`; SetMaxTag Point(n) keeps its tag.
Command* AstBuilder::cmdParenTarget(Command* c) {
  if (c->phrase.substr(0, 9) == "SetMaxTag") return c;
  c->hasArgs = true;
  if (!c->tags.empty()) more(c).args = c->tags;
  c->tags = ExprList();
  c->tagBracket = Bracket::None;
  return c;
}

Command* AstBuilder::cmdOperands(Command* c, ExprList* ops) {
  if (!ops->empty()) more(c).operands = *ops;
  if (!ops->empty()) c->loc = join(c->loc, ops->back()->loc);
  return c;
}

Command* AstBuilder::cmdClauses(Command* c, List<Clause>* cl) {
  if (!cl) return c;
  for (const Clause& x : *cl) {
    more(c).clauses.push(a, x);
    c->loc = join(c->loc, x.loc);
  }
  return c;
}

Command* AstBuilder::cmdWord(Command* c, const Token& w) {
  more(c).word = w.view();
  c->loc = join(c->loc, w);
  // Delete Model; Delete Meshes; ... are phrases of their own.
  if (c->phrase == "Delete") {
    static constexpr const char* kDeleteWhat[] = {"All",       "Model",   "Meshes", "Physicals",
                                                  "Variables", "Options", "Empty"};
    for (const char* w2 : kDeleteWhat)
      if (c->word() == w2) {
        std::string_view what = intern("Delete " + std::string(c->word()));
        setPhrase(c, what);
        setSpelling(c, what);
        c->more->word = {};
      }
  }
  return c;
}

// `Delete Empty Views`: the phrase of both words ("Delete W1 W2"), which no native but
// Delete Empty Views has (an unknown one fails when it runs, as Gmsh's error).
Command* AstBuilder::cmdWords(Command* c, const Token& w, const Token& w2) {
  std::string_view what =
      intern(std::string(c->phrase) + " " + std::string(w.view()) + " " + std::string(w2.view()));
  setPhrase(c, what);
  setSpelling(c, what);
  c->loc = join(join(c->loc, w), w2);
  return c;
}

Command* AstBuilder::cmdWordText(Command* c, const Loc& span) {
  more(c).word = prog->textOf(span);
  c->loc = join(c->loc, span);
  return c;
}

Command* AstBuilder::cmdOptions(Command* c, OnelabOptions* opts) {
  more(c).options = *opts;
  return c;
}

Command* AstBuilder::cmdEnd(Command* c, const Token& end) { return cmdEnd(c, loc(end)); }

Command* AstBuilder::cmdEnd(Command* c, const Loc& end) {
  c->loc = join(c->loc, end);
  return c;
}

Command* AstBuilder::cmdFinishTarget(Command* c) {
  // `Point{1} In Surface{2};` → phrase "Point In Surface", rhs [2].
  // `Intersect Curve{1} Surface{2}` / `Split Curve{1} Point{2,3}` keep the second list in
  // a clause named after its entity ("Surface", "Point").
  if (c->clauses().size == 1 && c->op == AssignOp::None &&
      c->clauses()[0].name.substr(0, 3) == "In " &&
      (c->phrase == "Point" || c->phrase == "Line" || c->phrase == "Surface")) {
    std::string ent = c->phrase == "Line" ? "Curve" : std::string(c->phrase);
    std::string_view spelling =
        intern(std::string(c->spelling()) + " " + std::string(c->clauses()[0].name));
    setPhrase(c, intern(ent + " " + std::string(c->clauses()[0].name)));
    setSpelling(c, spelling);
    c->rhs = c->clauses()[0].args;
    c->rhsBraced = true;
    c->more->clauses = List<Clause>();
  } else if (c->phrase == "Line" && c->hasArgs) {
    setPhrase(c, "Curve");  // Curve{..} targets (not definitions) keep the entity name
  }
  return c;
}

// ---------------------------------------------------------------------------------------
// Statements

Stmt* AstBuilder::assign(VarRef* v, AssignOp op, Expr* e, const Token& semi) {
  // One element takes one value: `l(2) = {1, 2};` is a syntax error, as in Gmsh.
  if (v->sub == Subscript::Index && e->kind == Kind::ListLit) errorAt(e->loc);
  auto* s = mk<Assign>(join(v->loc, semi));
  s->target = v;
  s->op = op;
  s->value = e;
  return s;
}

Stmt* AstBuilder::incdec(Expr* target, bool inc, const Token& semi) {
  auto* s = mk<IncDec>(join(target->loc, semi));
  s->target = target;
  s->increment = inc;
  return s;
}

Stmt* AstBuilder::optAssign(OptionRef* o, AssignOp op, Expr* e, const Token& semi) {
  auto* s = mk<OptionAssign>(join(o->loc, semi));
  s->target = o;
  s->op = op;
  s->value = e;
  return s;
}

IfBranch AstBuilder::ifBranch(const Token& kw, Expr* cond, StmtList* body) {
  IfBranch b;
  b.cond = cond;
  b.body = *body;
  b.loc = loc(kw);
  return b;
}

ElsePart* AstBuilder::elsePart(const Token* kw, StmtList* body) {
  ElsePart* e = a.make<ElsePart>();
  if (kw) {
    e->present = true;
    e->body = *body;
    e->loc = loc(*kw);
  }
  return e;
}

Stmt* AstBuilder::ifStmt(const Token& kw, Expr* cond, StmtList* body, List<IfBranch>* elifs,
                         ElsePart* els, const Token& end) {
  auto* s = mk<If>(join(kw, end));
  s->branches.push(a, ifBranch(kw, cond, body));
  for (const IfBranch& b : *elifs) s->branches.push(a, b);
  s->hasElse = els->present;
  s->elseBody = els->body;
  s->elseLoc = els->loc;
  return s;
}

Stmt* AstBuilder::forRange(const Token& kw, Expr* from, Expr* to, Expr* step, StmtList* body,
                           const Token& end) {
  auto* s = mk<For>(join(kw, end));
  s->from = from;
  s->to = to;
  s->step = step;
  s->body = *body;
  return s;
}

Stmt* AstBuilder::forIn(const Token& kw, Name* var, Expr* list, StmtList* body, const Token& end) {
  auto* s = mk<For>(join(kw, end));
  s->var = var;
  s->body = *body;
  auto* l = list->as<ListLit>();
  if (l && l->items.size == 1 && l->items[0]->kind == Kind::Range) {
    auto* r = l->items[0]->as<Range>();
    s->from = r->from;
    s->to = r->to;
    s->step = r->step;
  } else {
    s->list = list;
  }
  return s;
}

Stmt* AstBuilder::macro(const Token& kw, Expr* name, StmtList* body, const Token& end) {
  auto* s = mk<MacroDef>(join(kw, end));
  s->name = name;
  s->isFunction = kw.view() == "Function";
  s->body = *body;
  return s;
}

Stmt* AstBuilder::callMacro(const Token& kw, Expr* name, const Token& semi) {
  auto* s = mk<CallMacro>(join(kw, semi));
  s->name = name;
  return s;
}

Stmt* AstBuilder::include(const Token& kw, Expr* path, const Token& semi) {
  auto* s = mk<Include>(join(kw, semi));
  s->path = path;
  return s;
}

Stmt* AstBuilder::exitStmt(const Token& kw, Expr* code, const Token& semi) {
  auto* s = mk<Exit>(join(kw, semi));
  s->code = code;
  return s;
}

Stmt* AstBuilder::abortStmt(const Token& kw, const Token& semi) {
  return mk<Abort>(join(kw, semi));
}

Stmt* AstBuilder::print(const Token& kw, ExprList* args, Redirect r, Expr* file,
                        const Token& semi) {
  auto* s = mk<Print>(join(kw, semi));
  s->command = kw.view();
  s->format = (*args)[0];
  for (uint32_t i = 1; i < args->size; ++i) s->args.push(a, (*args)[i]);
  s->redirect = r;
  s->file = file;
  return s;
}

Stmt* AstBuilder::defineConstant(const Token& kw, List<ConstItem>* items, const Token& semi) {
  auto* s = mk<DefineConstant>(join(kw, semi));
  s->undefine = kw.view() == "UndefineConstant";
  s->items = *items;
  return s;
}

ConstItem* AstBuilder::constItem(Name* n, bool isList, Expr* value, OnelabOptions* opts,
                                 const Loc& end) {
  ConstItem& c = *a.make<ConstItem>();
  c.name = *n;
  c.isList = isList;
  c.value = value;
  if (opts) c.options = *opts;
  c.loc = join(n->loc, end);
  return &c;
}

ConstItem* AstBuilder::constValues(Name* n, bool isList, Group* group, OnelabOptions* opts,
                                   const Token& close) {
  ExprList* values = list<Expr*>();
  for (Expr* x : group->exprs) values->push(a, x);
  if (values->empty()) values->push(a, mk<ListLit>(group->loc));
  Expr* v = (*values)[0];
  if (isList || values->size > 1) {
    auto* l = mk<ListLit>(join(v->loc, values->back()->loc));
    l->items = *values;
    v = l;
  }
  return constItem(n, isList, v, opts, loc(close));
}

ConstItem* AstBuilder::constNamed(const Token& s) {
  ConstItem& c = *a.make<ConstItem>();
  c.onelabName = static_cast<String*>(string(s));
  c.loc = loc(s);
  return &c;
}

EntArgs* AstBuilder::entArgsOf(Expr* single) {
  EntArgs* e = a.make<EntArgs>();
  e->list.push(a, single);
  e->loc = single->loc;
  return e;
}

Stmt* AstBuilder::viewDef(const Token& kw, Expr* name, List<ViewItem>* items, const Token& semi) {
  auto* s = mk<ViewDef>(join(kw, semi));
  s->name = name;
  s->items = *items;
  return s;
}

ViewItem* AstBuilder::viewItem(const Token& type, ExprList* coords, ExprList* values,
                               const Token& semi) {
  ViewItem& v = *a.make<ViewItem>();
  v.type = type.view();
  v.coords = *coords;
  v.values = *values;
  v.loc = join(type, semi);
  return &v;
}

ViewItem* AstBuilder::viewData(const Token& body) {
  ViewItem& v = *a.make<ViewItem>();
  v.data = body.view();
  v.loc = loc(body);
  return &v;
}

ViewItem* AstBuilder::viewLists(const Token& type, ExprList* lists, const Token& semi) {
  ViewItem& v = *a.make<ViewItem>();
  v.type = type.view();
  if (lists->size == 1 && type.view() == "TIME") {
    v.values = (*lists)[0]->as<ListLit>()->items;  // TIME{t0, t1, ..}
  } else {
    v.values = *lists;
  }
  v.loc = join(type, semi);
  return &v;
}

namespace {

ViewItem* controlItem(Arena& a, Stmt* s) {
  ViewItem& v = *a.make<ViewItem>();
  v.control = s;
  v.loc = s->loc;
  return &v;
}

}  // namespace

ViewItem* AstBuilder::viewFor(const Token& kw, Expr* from, Expr* to, Expr* step, StmtList* body,
                              const Token& end) {
  return controlItem(a, forRange(kw, from, to, step, body, end));
}

ViewItem* AstBuilder::viewForIn(const Token& kw, Name* var, Expr* list, StmtList* body,
                                const Token& end) {
  return controlItem(a, forIn(kw, var, list, body, end));
}

ViewItem* AstBuilder::viewIf(const Token& kw, Expr* cond, StmtList* body, List<IfBranch>* elifs,
                             ElsePart* els, const Token& end) {
  return controlItem(a, ifStmt(kw, cond, body, elifs, els, end));
}

Stmt* AstBuilder::viewItemStmt(ViewItem* item) {
  auto* s = mk<ViewItemStmt>(item->loc);
  s->item = *item;
  return s;
}

}  // namespace geovm::lang
