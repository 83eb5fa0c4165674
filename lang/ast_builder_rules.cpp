// The composite builders of the grammar rules (see ast_builder.h): each is what one
// grammar action does, written as the chain of elementary builders (ast_builder.cpp) that
// the action used to nest, so that every action in lang/grammar.y is one builder call.
#include "lang/ast_builder.h"

namespace geovm::lang {

// ---------------------------------------------------------------------------------------
// Phrases, entity queries, group items, clauses

Phrase* AstBuilder::phrase(const Token& t, const Token& u) { return phrase(phrase(t), u); }

Phrase* AstBuilder::phrase(const Token& t, const Token& u, const Token& v) {
  return phrase(phrase(t, u), v);
}

Expr* AstBuilder::entity(const Token& t, EntArgs* args) { return entity(phrase(t), args); }

Expr* AstBuilder::entity(const Token& t, const Token& u, EntArgs* args) {
  return entity(phrase(t, u), args);
}

Expr* AstBuilder::entity(const Token& t, const Token& u, const Token& v, EntArgs* args) {
  return entity(phrase(t, u, v), args);
}

Expr* AstBuilder::entityByName(const Token& t, const Token& name) {
  return entityByName(phrase(t), name);
}

Expr* AstBuilder::entityByName(const Token& t, const Token& u, const Token& name) {
  return entityByName(phrase(t, u), name);
}

GroupItem AstBuilder::rangeItem(Expr* from, Expr* to, Expr* step) {
  return gitem(range(from, to, step), nullptr);
}

GroupItem AstBuilder::blockGroupItem(const Token& kw, const Token* kw2, Group* g, Expr* e) {
  return gitem(nullptr, blockItem(kw, kw2, g, e));
}

List<Clause>* AstBuilder::addClause(List<Clause>* l, Clause* c) {
  if (!l) l = list<Clause>();
  l->push(a, *c);
  return l;
}

Clause* AstBuilder::exprClause(const Token& kw, const Token& word, Expr* e) {
  return clause(phrase(kw, word), list<Expr*>(e), false, e->loc);
}

Clause* AstBuilder::wordClause(const Token& kw, const Token& word) {
  return clause(phrase(kw, word), nullptr, false, loc(word));
}

Clause* AstBuilder::wordClause(const Token& word) {
  return clause(phrase(word), nullptr, false, loc(word));
}

Clause* AstBuilder::entClause(const Token& kw, const Token& word, EntArgs* t) {
  return clause(phrase(kw, word), &t->list, true, t->loc);
}

Clause* AstBuilder::entClause(const Token& word, EntArgs* t) {
  return clause(phrase(word), &t->list, true, t->loc);
}

Clause* AstBuilder::numberClause(const Token& word, const Token& n) {
  return clause(phrase(word), list<Expr*>(number(n)), false, loc(n));
}

Clause* AstBuilder::clauseOfEnt(const Token& in, const Token& ent, EntArgs* args) {
  return clauseOfEnt(in, phrase(ent), args);
}

Clause* AstBuilder::usingClause(const Token& u, const Token& n) {
  return usingClause(u, number(n));
}

List<Clause>* AstBuilder::usingClauses(const Token& u, const Token& word, EntArgs* t) {
  return list<Clause>(*entClause(u, word, t));
}

// ---------------------------------------------------------------------------------------
// Lists, right-hand sides, statements

ExprList* AstBuilder::strings(const Token& s, const Token& t) {
  ExprList* l = list<Expr*>(string(s));
  l->push(a, string(t));
  return l;
}

ExprList* AstBuilder::firstViewList(const Token& open, ExprList* items, const Token& close) {
  return list<Expr*>(listLit(open, items, close));
}

ExprList* AstBuilder::choices(Expr* key, Expr* value) {
  auto* c = static_cast<ExprList*>(a.alloc(2 * sizeof(ExprList), alignof(ExprList)));
  new (c) ExprList();
  new (c + 1) ExprList();
  addChoice(c, key, value);
  return c;
}

void AstBuilder::addChoice(ExprList* c, Expr* key, Expr* value) {
  c[0].push(a, key);
  c[1].push(a, value);
}

DefRhs AstBuilder::defRhsGroups(Group* first, List<Group*>* more) {
  return defRhs(bracedExpr(first), more);
}

Stmt* AstBuilder::pluginOptionAssign(const Token& plugin, const Token& name, const Token& word,
                                     AssignOp op, Expr* e, const Token& semi) {
  return optAssign(optionPath(option(plugin, &name, nullptr, word), word), op, e, semi);
}

Stmt* AstBuilder::macro(const Token& kw, Name* name, StmtList* body, const Token& end) {
  return macro(kw, var(name, Subscript::None, false, nullptr, nullptr), body, end);
}

Stmt* AstBuilder::macro(const Token& kw, const Token& name, StmtList* body, const Token& end) {
  return macro(kw, string(name), body, end);
}

// ---------------------------------------------------------------------------------------
// Definitions and targets

Command* AstBuilder::definition(Phrase* h, ExprList* tags, const Token& close, AssignOp op,
                                const DefRhs& rhs, List<Clause>* cl, const Token& semi) {
  return cmdEnd(
      cmdClauses(cmdDefRhs(cmdTags(command(h), Bracket::Paren, tags, close), op, rhs), cl), semi);
}

Command* AstBuilder::definition(const Token& h, ExprList* tags, const Token& close, AssignOp op,
                                const DefRhs& rhs, List<Clause>* cl, const Token& semi) {
  return definition(phrase(h), tags, close, op, rhs, cl, semi);
}

Command* AstBuilder::definitionStrings(Phrase* h, ExprList* tags, const Token& close, AssignOp op,
                                       ExprList* strs, const Token& semi) {
  return cmdEnd(cmdRhsStrings(cmdTags(command(h), Bracket::Paren, tags, close), op, strs), semi);
}

Command* AstBuilder::target(Phrase* h, EntArgs* args, List<Clause>* cl, const Token& semi) {
  return cmdFinishTarget(cmdEnd(cmdClauses(cmdArgs(command(h), args), cl), semi));
}

Command* AstBuilder::target(Phrase* h, EntArgs* args, AssignOp op, Expr* e, List<Clause>* cl,
                            const Token& semi) {
  return cmdFinishTarget(cmdEnd(cmdClauses(cmdRhs(cmdArgs(command(h), args), op, e), cl), semi));
}

Command* AstBuilder::parenTarget(Phrase* h, ExprList* tags, const Token& close, List<Clause>* cl,
                                 const Token& semi) {
  return cmdEnd(cmdClauses(cmdParenTarget(cmdTags(command(h), Bracket::Paren, tags, close)), cl),
                semi);
}

Command* AstBuilder::parenTarget(Phrase* h, ExprList* tags, const Token& close, AssignOp op,
                                 Expr* e, List<Clause>* cl, const Token& semi) {
  Command* c = cmdParenTarget(cmdTags(command(h), Bracket::Paren, tags, close));
  return cmdEnd(cmdClauses(cmdRhs(c, op, e), cl), semi);
}

Command* AstBuilder::periodicOld(Phrase* h, Expr* tag, EntArgs* bnd, Expr* masterTag,
                                 EntArgs* masterBnd, const Token& semi) {
  return cmdEnd(periodicOld(command(h), tag, bnd, masterTag, masterBnd), semi);
}

Command* AstBuilder::unbracedTarget(Phrase* h, Expr* tag, List<Clause>* cl, const Token& semi) {
  return cmdEnd(cmdClauses(cmdArgs(command(h), entArgsOf(tag)), cl), semi);
}

// ---------------------------------------------------------------------------------------
// Commands with braced groups

Command* AstBuilder::valueCommand(const Token& h, List<Group*>* groups, List<Clause>* cl) {
  return cmdClauses(groupsCommand(h, groups), cl);
}

// Duplicata{ items }: phrase Duplicata, one block (empty when the braces hold none).
Command* AstBuilder::duplicataCommand(const Token& h, Group* g) {
  BlockItem* b = blockItem(h, nullptr, g, nullptr);
  Command* c = command(phrase(h));
  more(c).blocks.push(a, b->nested ? b->nested : a.make<Block>());
  c->loc = join(c->loc, g->loc);
  return c;
}

Command* AstBuilder::groupsCommand(const Token& h, List<Group*>* groups) {
  return cmdGroups(command(phrase(h)), groups);
}

Command* AstBuilder::groupsCommand(const Token& h, const Token& h2, List<Group*>* groups) {
  return cmdGroups(command(phrase(h, h2)), groups);
}

Command* AstBuilder::groupsCommand(const Token& h, Group* first, List<Group*>* more,
                                   const Token& semi) {
  return cmdEnd(cmdGroups(command(phrase(h)), concat(list<Group*>(first), more)), semi);
}

Command* AstBuilder::tagsCommand(const Token& h, ExprList* tags, const Token& close) {
  return cmdTags(command(phrase(h)), Bracket::Paren, tags, close);
}

Command* AstBuilder::tagsCommand(const Token& h, ExprList* tags, const Token& close,
                                 const Token& semi) {
  return cmdEnd(tagsCommand(h, tags, close), semi);
}

// Intersect Curve{..} Surface{..}: the second entity list is a clause.
Command* AstBuilder::targetPair(const Token& h, const Token& u, EntArgs* t, const Token& v,
                                EntArgs* w) {
  Command* c = cmdArgs(command(phrase(h, u)), t);
  return cmdFinishTarget(cmdClauses(c, list<Clause>(*entClause(v, w))));
}

// `Split Curve(c) {p..};`, Gmsh's deprecated spelling of `Split Curve {c} Point {p..};`,
// built as that command (a syntax error after any other phrase).
Command* AstBuilder::splitCurveOld(const Token& h, const Token& u, Expr* tag, EntArgs* points,
                                   const Token& semi) {
  Phrase* p = phrase(h, u);
  if (p->canonical != "Split Curve") errorAt(p->loc);
  Phrase* point = newPhrase();
  *point = Phrase{"Point", "Point", points->loc};
  Command* c = cmdArgs(command(p), entArgsOf(tag));
  c = cmdClauses(c, list<Clause>(*clause(point, &points->list, true, points->loc)));
  return cmdEnd(cmdFinishTarget(c), semi);
}

// Struct NS::S [ member value, ... ] (opts null for `Struct S [ ]`).
Command* AstBuilder::structCommand(const Token& h, Name* n, OnelabOptions* opts,
                                   const Token& close) {
  Command* c = cmdWordText(command(phrase(h)), n->loc);
  if (opts) c = cmdOptions(c, opts);
  return cmdEnd(c, close);
}

// Struct NS::S (Append) [ ... ]
Command* AstBuilder::structCommand(const Token& h, Name* n, const Token& clause,
                                   OnelabOptions* opts, const Token& close) {
  Command* c = cmdWordText(command(phrase(h)), n->loc);
  return cmdEnd(cmdOptions(cmdClauses(c, list<Clause>(*wordClause(clause))), opts), close);
}

Command* AstBuilder::colorCommand(const Token& h, Expr* color, List<Group*>* groups) {
  return cmdGroups(cmdOperands(command(phrase(h)), list<Expr*>(color)), groups);
}

Command* AstBuilder::colorCommand(const Token& k, const Token& h, Expr* color,
                                  List<Group*>* groups) {
  return cmdGroups(cmdOperands(command(phrase(k, h)), list<Expr*>(color)), groups);
}

// ---------------------------------------------------------------------------------------
// Simple commands

Command* AstBuilder::simpleCommand(const Token& h, const Token& semi) {
  return cmdEnd(command(phrase(h)), semi);
}

Command* AstBuilder::simpleCommand(const Token& h, const Token& h2, const Token& semi) {
  return cmdEnd(command(phrase(h, h2)), semi);
}

Command* AstBuilder::wordCommand(const Token& h, const Token& word, const Token& semi) {
  return cmdEnd(cmdWord(command(phrase(h)), word), semi);
}

Command* AstBuilder::wordsCommand(const Token& h, const Token& word, const Token& word2,
                                  const Token& semi) {
  return cmdEnd(cmdWords(command(phrase(h)), word, word2), semi);
}

Command* AstBuilder::stringCommand(const Token& h, const Token& str, const Token& semi) {
  return cmdEnd(cmdOperands(command(phrase(h)), list<Expr*>(string(str))), semi);
}

// `Merge "f";`, `Print "x.png";`; `Coherence Point {1, 2};`: an entity query alone is the
// command's block of entities, as if written `Coherence {Point {1, 2};}`.
Command* AstBuilder::operandsCommand(const Token& h, ExprList* ops, const Token& semi) {
  if (ops->size == 1 && (*ops)[0]->as<EntityQuery>()) {
    Group* g = groupItem(nullptr, (*ops)[0], nullptr);
    g->loc = (*ops)[0]->loc;
    Command* c = command(phrase(h));
    more(c).blocks.push(a, blockItemFromGroup(g)->nested);
    c->loc = join(c->loc, g->loc);
    return cmdEnd(c, semi);
  }
  if (EntArgs* groups = homologyGroups(h, ops)) return argsCommand(h, groups, semi);
  return cmdEnd(cmdOperands(command(phrase(h)), ops), semi);
}

// `Homology {{domain}, {subdomain}};`: in Gmsh's grammar the outer braces are syntax
// (two lists, not one list of lists), as after `Homology (dims)`; nullptr otherwise.
EntArgs* AstBuilder::homologyGroups(const Token& h, ExprList* ops) {
  const std::string_view w = h.view();
  if (ops->size != 1 || (w != "Homology" && w != "Cohomology" && w != "Betti")) return nullptr;
  const auto* l = (*ops)[0]->as<ListLit>();
  if (!l || l->items.size != 2) return nullptr;
  for (Expr* e : l->items)
    if (!e->as<ListLit>()) return nullptr;
  EntArgs* e = a.make<EntArgs>();
  e->list = l->items;
  e->loc = l->loc;
  return e;
}

Command* AstBuilder::operandsCommand(const Token& h, const Token& h2, Expr* tag,
                                     const Token& semi) {
  return cmdEnd(cmdOperands(command(phrase(h, h2)), list<Expr*>(tag)), semi);
}

Command* AstBuilder::argsCommand(const Token& h, EntArgs* args, const Token& semi) {
  return cmdEnd(cmdArgs(command(phrase(h)), args), semi);
}

Command* AstBuilder::allCommand(const Token& h, const Token& open, const Token& close) {
  return cmdEnd(cmdArgs(command(phrase(h)), entArgs(open, nullptr, true, close)), close);
}

// Homology ({dims}) {{domain}, {subdomain}};
Command* AstBuilder::tagArgsCommand(const Token& h, Expr* tag, const Token& close, EntArgs* args,
                                    const Token& semi) {
  Command* c = cmdTags(command(phrase(h)), Bracket::Paren, list<Expr*>(tag), close);
  return cmdEnd(cmdArgs(c, args), semi);
}

Command* AstBuilder::indexCommand(const Token& h, const Token& h2, Expr* i, const Token& close,
                                  const Token& semi) {
  return cmdEnd(cmdTags(command(phrase(h, h2)), Bracket::Square, list<Expr*>(i), close), semi);
}

Command* AstBuilder::indexCommand(const Token& h, const Token& h2, const Token& h3, Expr* i,
                                  const Token& close, const Token& semi) {
  return cmdEnd(cmdTags(command(phrase(h, h2, h3)), Bracket::Square, list<Expr*>(i), close), semi);
}

Command* AstBuilder::indexPairCommand(const Token& h, const Token& h2, Expr* i, Expr* j,
                                      const Token& close, const Token& semi) {
  return cmdEnd(cmdTags(command(phrase(h, h2)), Bracket::Square, append(list<Expr*>(i), j), close),
                semi);
}

Command* AstBuilder::indexOperandsCommand(const Token& h, const Token& h2, Expr* i,
                                          const Token& close, ExprList* ops, const Token& semi) {
  Command* c = cmdTags(command(phrase(h, h2)), Bracket::Square, list<Expr*>(i), close);
  return cmdEnd(cmdOperands(c, ops), semi);
}

Command* AstBuilder::assignCommand(const Token& h, const Token& h2, Expr* e, const Token& semi) {
  return cmdEnd(cmdRhs(command(phrase(h, h2)), AssignOp::Assign, e), semi);
}

Command* AstBuilder::fieldCommand(const Token& h, Expr* i, const Token& close, const Token& type,
                                  const Token& semi) {
  Command* c = cmdTags(command(phrase(h)), Bracket::Square, list<Expr*>(i), close);
  return cmdEnd(cmdWord(cmdRhs(c, AssignOp::Assign, nullptr), type), semi);
}

// Plugin(Name).Run;
Command* AstBuilder::pluginCommand(const Token& h, const Token& name, const Token& word,
                                   const Token& semi) {
  return cmdEnd(cmdWord(command(phrase(h, word)), name), semi);
}

}  // namespace geovm::lang
