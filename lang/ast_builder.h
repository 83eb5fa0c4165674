// The AST builder: the parser's state (lemon %extra_context) and the node builders the
// grammar actions call. Each action calls exactly one builder: the elementary builders
// (ast_builder.cpp) make one node or set one part; the composite builders of the grammar
// rules (ast_builder_rules.cpp) chain them for a rule, like the thin actions of SQLite's
// parse.y. Builders only allocate and fill AST nodes in the Program's arena; nothing is
// evaluated.
#pragma once
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lang/ast.h"
#include "lang/lexer.h"

namespace geovm::lang {

// A keyword phrase being built: "Plane Surface", "Physical Curve" ...
struct Phrase {
  std::string_view spelling;   // as written, single-spaced
  std::string_view canonical;  // canonical spelling (keyword canonicals joined)
  Loc loc;
};

// One item of a braced group before it is known whether the group is an expression
// list (`{1, 2}`) or a block of entity items (`{ Point{1}; Layers{2}; }`).
struct GroupItem {  // trivial: it is a lemon value type
  Expr* expr;       // an expression item (entity queries included), or null
  BlockItem* item;  // a block-only item (Layers, Recombine, Duplicata, Delete...)
};
struct Group {
  ExprList exprs;             // the items while all are expressions (the common case)
  List<GroupItem> mixed;      // all items in order, once a block-only item was seen
  bool hasItems = false;      // some item is block-only (then `mixed` is used)
  bool hasSemicolon = false;  // some item was followed by ';'
  bool all = false;           // `{:}`
  Loc loc;
};
// The braces after an entity word: `{1, 2}` or `{:}`.
struct EntArgs {
  ExprList list;
  bool all = false;
  Loc loc;
};
// The right-hand side of a definition: one expression, or braced groups
// (`BooleanUnion(3) = {Volume{1}; Delete;}{Volume{2};}`).
struct DefRhs {  // trivial: a lemon value type
  Expr* expr;
  List<Group*>* groups;  // when the first expression was followed by more groups, or null
};
// The Else part of an If.
struct ElsePart {
  bool present = false;
  StmtList body;
  Loc loc;
};

struct AstBuilder {
  Program* prog;
  Arena& a;
  // Syntax error state (set by %syntax_error).
  bool failed = false;
  Token errTok{};
  int errMajor = -1;
  bool tooDeep = false;  // the parser's stack overflowed (%stack_overflow): no token to blame

  explicit AstBuilder(Program* p) : prog(p), a(p->arena) {}

  // --- locations
  Loc loc(const Token& t) const {
    uint32_t off = uint32_t(t.p - prog->source.data());
    return Loc{off, off + t.len};
  }
  static Loc join(const Loc& b, const Loc& e) { return Loc{b.begin, e.end}; }
  Loc join(const Loc& b, const Token& e) const { return join(b, loc(e)); }
  Loc join(const Token& b, const Token& e) const { return join(loc(b), loc(e)); }
  template <class T>
  T* mk(const Loc& l) {
    T* n = a.make<T>();
    n->loc = l;
    return n;
  }
  template <class T>
  List<T>* list() {
    if constexpr (std::is_same_v<T, Expr*>) return reuse(freeExprLists_);
    return a.make<List<T>>();
  }
  template <class T>
  List<T>* list(const T& first) {
    auto* l = list<T>();
    l->push(a, first);
    return l;
  }
  template <class T>
  List<T>* concat(List<T>* l, const List<T>* more) {
    for (const T& v : *more) l->push(a, v);
    return l;
  }
  template <class T>
  List<T>* append(List<T>* l, const T& v) {
    l->push(a, v);
    return l;
  }

  // --- expressions
  Expr* number(const Token& t);
  Expr* string(const Token& t);
  Name* name(const Token& id, const Token* ns = nullptr);
  Name* tilde(Name* n, Expr* e, const Token& close);
  VarRef* var(Name* n, Subscript s, bool paren, Expr* index, const Token* close);
  Expr* unary(UnOp op, const Token& t, Expr* e);
  Expr* binary(BinOp op, Expr* l, Expr* r);
  Expr* ternary(Expr* c, Expr* a, Expr* b);
  Expr* hash(const Token& h, Expr* e);
  Expr* scopedIndex(const Token& ns, Expr* e);
  Expr* call(const Token& f, ExprList* args, bool square, const Token& close);
  Expr* listLit(const Token& open, ExprList* items, const Token& close);
  Expr* range(Expr* from, Expr* to, Expr* step);
  OptionRef* option(const Token& cat, const Token* nsTok, Expr* index, const Token& word);
  OptionRef* optionOfName(Name* n, Expr* index, const Token& word);
  OptionRef* optionOfExpr(const Token* ns, const Token& f, ExprList* args, const Token& word);
  OptionRef* optionPath(OptionRef* o, const Token& word);
  OptionRef* optionSub(OptionRef* o, Subscript s, bool paren, Expr* index, const Token& close);
  Expr* entity(const Phrase* p, EntArgs* args);
  EntArgs* entArgs(const Token& open, ExprList* l, bool all, const Token& close);
  EntArgs* entArgsAll(const Token& s);  // "*" or "all": every entity, as {:}
  Expr* onelabDefine(const Token& kw, ExprList* values, OnelabOptions* opts, const Token& close);
  OnelabOption* onelabOption(const Token& name, Expr* value);
  OnelabOption* onelabChoices(const Token& name, ExprList* keys, ExprList* values,
                              const Token& close);
  Expr* commandExpr(Command* c);
  Expr* bracedExpr(Group* g);
  Expr* postfix(UnOp op, VarRef* v, const Token& t);
  Expr* entityByName(const Phrase* p, const Token& name);
  // Braced groups used as expressions that turned out to be entity blocks: they are
  // only valid as definition right-hand sides; checkBlocks() reports any left over.
  std::vector<std::pair<Expr*, Group*>> blockExprs;
  void checkBlocks();
  // A syntax error found by a builder (reported as "syntax error near" the text at `l`).
  static constexpr int kBuilderError = -2;
  void errorAt(const Loc& l);

  // --- phrases
  Phrase* phrase(const Token& t);
  Phrase* phrase(const Phrase* p, const Token& t);

  // --- groups, clauses
  Group* group(const Token& open, Group* g, const Token& close);
  Group* groupAll(const Token& open, const Token& close);
  Group* groupItem(Group* g, Expr* e, BlockItem* item);
  static GroupItem gitem(Expr* e, BlockItem* item) { return GroupItem{e, item}; }
  BlockItem* blockItem(const Token& kw, const Token* kw2, Group* g, Expr* e);
  // `Hole(n) = {surfaces} Using d;` in an extrusion: kind "Hole", list {n, d, surfaces..}.
  GroupItem holeItem(const Token& kw, Expr* tag, Group* surfaces, Expr* distance);
  Clause* clause(const Phrase* p, ExprList* args, bool braced, const Loc& end);
  Clause* clauseOfEnt(const Token& in, const Phrase* p, EntArgs* args);
  Clause* usingClause(const Token& u, Expr* e);

  // --- commands
  Command* command(const Phrase* p);
  // Changes the phrase of `c`, keeping its spelling; sets its spelling.
  void setPhrase(Command* c, std::string_view phrase) {
    if (phrase != c->phrase && !(c->more && c->more->spelling.data())) more(c).spelling = c->phrase;
    c->phrase = phrase;
  }
  void setSpelling(Command* c, std::string_view s) {
    if ((c->more && c->more->spelling.data()) || s != c->phrase) more(c).spelling = s;
  }
  // The out-of-line parts of `c` and `n`, created on first use.
  NameMore& more(Name* n) {
    if (!n->more) n->more = a.make<NameMore>();
    return *n->more;
  }
  CommandMore& more(Command* c) {
    if (!c->more) c->more = a.make<CommandMore>();
    return *c->more;
  }
  Command* cmdTags(Command* c, Bracket b, ExprList* tags, const Token& close);
  Command* cmdArgs(Command* c, EntArgs* args);
  Command* cmdRhs(Command* c, AssignOp op, Expr* e);
  Command* cmdDefRhs(Command* c, AssignOp op, const DefRhs& rhs);
  static DefRhs defRhs(Expr* first, List<Group*>* more) { return DefRhs{first, more}; }
  Command* periodicOld(Command* c, Expr* tag, EntArgs* bnd, Expr* masterTag, EntArgs* masterBnd);
  Command* cmdRhsStrings(Command* c, AssignOp op, ExprList* strings);
  Command* cmdGroups(Command* c, List<Group*>* groups);
  BlockItem* blockItemFromGroup(Group* g);
  Command* cmdParenTarget(Command* c);
  Command* cmdOperands(Command* c, ExprList* ops);
  Command* cmdClauses(Command* c, List<Clause>* cl);
  Command* cmdWord(Command* c, const Token& w);
  Command* cmdWords(Command* c, const Token& w, const Token& w2);
  Command* cmdWordText(Command* c, const Loc& span);
  Command* cmdOptions(Command* c, OnelabOptions* opts);
  Command* cmdEnd(Command* c, const Token& end);
  Command* cmdEnd(Command* c, const Loc& end);
  // `Point{1} In Surface{2};` and `Intersect Curve{..} Surface{..}` phrase fix-ups.
  Command* cmdFinishTarget(Command* c);

  // --- statements
  Stmt* assign(VarRef* v, AssignOp op, Expr* e, const Token& semi);
  Stmt* incdec(Expr* target, bool inc, const Token& semi);
  Stmt* optAssign(OptionRef* o, AssignOp op, Expr* e, const Token& semi);
  Stmt* ifStmt(const Token& kw, Expr* cond, StmtList* body, List<IfBranch>* elifs, ElsePart* els,
               const Token& end);
  IfBranch ifBranch(const Token& kw, Expr* cond, StmtList* body);
  ElsePart* elsePart(const Token* kw, StmtList* body);
  Stmt* forRange(const Token& kw, Expr* from, Expr* to, Expr* step, StmtList* body,
                 const Token& end);
  Stmt* forIn(const Token& kw, Name* var, Expr* list, StmtList* body, const Token& end);
  Stmt* macro(const Token& kw, Expr* name, StmtList* body, const Token& end);
  Stmt* callMacro(const Token& kw, Expr* name, const Token& semi);
  Stmt* include(const Token& kw, Expr* path, const Token& semi);
  Stmt* exitStmt(const Token& kw, Expr* code, const Token& semi);
  Stmt* abortStmt(const Token& kw, const Token& semi);
  Stmt* print(const Token& kw, ExprList* args, Redirect r, Expr* file, const Token& semi);
  Stmt* defineConstant(const Token& kw, List<ConstItem>* items, const Token& semi);
  ConstItem* constItem(Name* n, bool isList, Expr* value, OnelabOptions* opts, const Loc& end);
  ConstItem* constValues(Name* n, bool isList, Group* values, OnelabOptions* opts,
                         const Token& close);
  ConstItem* constNamed(const Token& s);
  EntArgs* entArgsOf(Expr* single);
  Stmt* viewDef(const Token& kw, Expr* name, List<ViewItem>* items, const Token& semi);
  ViewItem* viewItem(const Token& type, ExprList* coords, ExprList* values, const Token& semi);
  ViewItem* viewData(const Token& body);  // a plain body (lang/view_body.h)
  ViewItem* viewLists(const Token& type, ExprList* lists, const Token& semi);
  // For / If around view items (their bodies are ViewItemStmt statements).
  ViewItem* viewFor(const Token& kw, Expr* from, Expr* to, Expr* step, StmtList* body,
                    const Token& end);
  ViewItem* viewForIn(const Token& kw, Name* var, Expr* list, StmtList* body, const Token& end);
  ViewItem* viewIf(const Token& kw, Expr* cond, StmtList* body, List<IfBranch>* elifs,
                   ElsePart* els, const Token& end);
  Stmt* viewItemStmt(ViewItem* item);

  std::string_view intern(std::string_view s);

  // --- composite builders, one per grammar rule shape (ast_builder_rules.cpp). Heads are
  // the keyword tokens of the phrase; tags in (..) or [..] end at `close`; `semi` ends the
  // statement.
  Phrase* phrase(const Token& t, const Token& u);
  Phrase* phrase(const Token& t, const Token& u, const Token& v);
  Expr* entity(const Token& t, EntArgs* args);
  Expr* entity(const Token& t, const Token& u, EntArgs* args);
  Expr* entity(const Token& t, const Token& u, const Token& v, EntArgs* args);
  Expr* entityByName(const Token& t, const Token& name);
  Expr* entityByName(const Token& t, const Token& u, const Token& name);
  GroupItem rangeItem(Expr* from, Expr* to, Expr* step);
  GroupItem blockGroupItem(const Token& kw, const Token* kw2, Group* g, Expr* e);
  List<Clause>* addClause(List<Clause>* l, Clause* c);
  Clause* exprClause(const Token& kw, const Token& word, Expr* e);    // Using Progression 2
  Clause* wordClause(const Token& kw, const Token& word);             // Using Sewing
  Clause* wordClause(const Token& word);                              // Alternate
  Clause* entClause(const Token& kw, const Token& word, EntArgs* t);  // In Sphere{1}
  Clause* entClause(const Token& word, EntArgs* t);                   // Layers{..}
  Clause* numberClause(const Token& word, const Token& number);
  Clause* clauseOfEnt(const Token& in, const Token& ent, EntArgs* args);
  Clause* usingClause(const Token& u, const Token& number);
  List<Clause>* usingClauses(const Token& u, const Token& word, EntArgs* t);
  ExprList* strings(const Token& s, const Token& t);
  ExprList* firstViewList(const Token& open, ExprList* items, const Token& close);
  ExprList* choices(Expr* key, Expr* value);  // keys and values: two consecutive lists
  void addChoice(ExprList* choices, Expr* key, Expr* value);
  DefRhs defRhsGroups(Group* first, List<Group*>* more);
  Stmt* pluginOptionAssign(const Token& plugin, const Token& name, const Token& word, AssignOp op,
                           Expr* e, const Token& semi);
  Stmt* macro(const Token& kw, Name* name, StmtList* body, const Token& end);
  Stmt* macro(const Token& kw, const Token& name, StmtList* body, const Token& end);
  // Definitions: Phrase (tags) op rhs clauses ;
  Command* definition(Phrase* h, ExprList* tags, const Token& close, AssignOp op, const DefRhs& rhs,
                      List<Clause>* cl, const Token& semi);
  Command* definition(const Token& h, ExprList* tags, const Token& close, AssignOp op,
                      const DefRhs& rhs, List<Clause>* cl, const Token& semi);
  Command* definitionStrings(Phrase* h, ExprList* tags, const Token& close, AssignOp op,
                             ExprList* strings, const Token& semi);
  // Targets: Phrase {list} <op expr> clauses ;  and the old Phrase (tags) forms.
  Command* target(Phrase* h, EntArgs* args, List<Clause>* cl, const Token& semi);
  Command* target(Phrase* h, EntArgs* args, AssignOp op, Expr* e, List<Clause>* cl,
                  const Token& semi);
  Command* parenTarget(Phrase* h, ExprList* tags, const Token& close, List<Clause>* cl,
                       const Token& semi);
  Command* parenTarget(Phrase* h, ExprList* tags, const Token& close, AssignOp op, Expr* e,
                       List<Clause>* cl, const Token& semi);
  Command* periodicOld(Phrase* h, Expr* tag, EntArgs* bnd, Expr* masterTag, EntArgs* masterBnd,
                       const Token& semi);
  Command* unbracedTarget(Phrase* h, Expr* tag, List<Clause>* cl, const Token& semi);
  // Commands with braced groups (value commands also appear in expressions).
  Command* valueCommand(const Token& h, List<Group*>* groups, List<Clause>* cl);
  Command* duplicataCommand(const Token& h, Group* g);
  Command* groupsCommand(const Token& h, List<Group*>* groups);
  Command* groupsCommand(const Token& h, const Token& h2, List<Group*>* groups);
  Command* groupsCommand(const Token& h, Group* first, List<Group*>* more, const Token& semi);
  Command* tagsCommand(const Token& h, ExprList* tags, const Token& close);
  Command* tagsCommand(const Token& h, ExprList* tags, const Token& close, const Token& semi);
  Command* targetPair(const Token& h, const Token& u, EntArgs* t, const Token& v, EntArgs* w);
  Command* splitCurveOld(const Token& h, const Token& u, Expr* tag, EntArgs* points,
                         const Token& semi);
  Command* structCommand(const Token& h, Name* n, OnelabOptions* opts, const Token& close);
  Command* structCommand(const Token& h, Name* n, const Token& clause, OnelabOptions* opts,
                         const Token& close);
  Command* colorCommand(const Token& h, Expr* color, List<Group*>* groups);
  Command* colorCommand(const Token& k, const Token& h, Expr* color, List<Group*>* groups);
  // Simple commands: Phrase <operands> ;
  Command* simpleCommand(const Token& h, const Token& semi);
  Command* simpleCommand(const Token& h, const Token& h2, const Token& semi);
  Command* wordCommand(const Token& h, const Token& word, const Token& semi);
  // `Delete Empty Views;`: two words make the phrase.
  Command* wordsCommand(const Token& h, const Token& word, const Token& word2, const Token& semi);
  Command* stringCommand(const Token& h, const Token& str, const Token& semi);
  Command* operandsCommand(const Token& h, ExprList* ops, const Token& semi);
  Command* operandsCommand(const Token& h, const Token& h2, Expr* tag, const Token& semi);
  EntArgs* homologyGroups(const Token& h, ExprList* ops);
  Command* argsCommand(const Token& h, EntArgs* args, const Token& semi);
  Command* allCommand(const Token& h, const Token& open, const Token& close);  // Phrase {:}
  Command* tagArgsCommand(const Token& h, Expr* tag, const Token& close, EntArgs* args,
                          const Token& semi);
  Command* indexCommand(const Token& h, const Token& h2, Expr* i, const Token& close,
                        const Token& semi);
  Command* indexCommand(const Token& h, const Token& h2, const Token& h3, Expr* i,
                        const Token& close, const Token& semi);
  Command* indexPairCommand(const Token& h, const Token& h2, Expr* i, Expr* j, const Token& close,
                            const Token& semi);
  Command* indexOperandsCommand(const Token& h, const Token& h2, Expr* i, const Token& close,
                                ExprList* ops, const Token& semi);
  Command* assignCommand(const Token& h, const Token& h2, Expr* e, const Token& semi);
  Command* fieldCommand(const Token& h, Expr* i, const Token& close, const Token& type,
                        const Token& semi);  // Field[1] = Box;
  Command* pluginCommand(const Token& h, const Token& name, const Token& word, const Token& semi);

 private:
  // Node recycling. Phrases are consumed exactly once (by command, entity, clause or a
  // longer phrase); the Group of a braced list is dead once it became a ListLit, and a
  // ListLit once a command unpacked it into its rhs (their item arrays live on, shared);
  // so is the header of an expression list once a command's tags or an entity's braces
  // copied it.
  // Dead ones go to a pool, so a 200,000-line script does not keep 200,000 of each.
  std::vector<Phrase*> freePhrases_;
  std::vector<Group*> freeGroups_;
  std::vector<ListLit*> freeListLits_;
  std::vector<ExprList*> freeExprLists_;  // list headers whose items were copied out
  template <class T>
  T* reuse(std::vector<T*>& pool) {
    if (pool.empty()) return a.make<T>();
    T* x = pool.back();
    pool.pop_back();
    *x = T();
    return x;
  }
  Phrase* newPhrase() { return reuse(freePhrases_); }
  Group* newGroup() { return reuse(freeGroups_); }
  ListLit* newListLit() { return reuse(freeListLits_); }
  void release(const Phrase* p) { freePhrases_.push_back(const_cast<Phrase*>(p)); }
  void release(ExprList* l) { freeExprLists_.push_back(l); }
};

}  // namespace geovm::lang
