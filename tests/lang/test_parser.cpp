// Parser tests: the AST built for each family of constructs (fields, subscripts, spans)
// and the syntax error messages (line, column, source line and caret).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lang/parser.h"

using namespace geovm;
using namespace geovm::lang;

namespace {

// Parses `src`; the error lines go to `errors`.
std::unique_ptr<Program> parse(const std::string& src, std::vector<std::string>* errors = nullptr) {
  Log log;
  std::vector<std::string> sink;
  log.setSink([&](std::string_view line, bool) { sink.emplace_back(line); });
  auto p = parseString(src, "t.geo", log);
  if (errors) *errors = sink;
  return p;
}

std::string firstError(const std::string& src) {
  std::vector<std::string> errors;
  auto p = parse(src, &errors);
  EXPECT_EQ(p, nullptr);
  return errors.empty() ? "" : errors[0];
}

template <class T>
T* stmt(Program& p, size_t i) {
  EXPECT_LT(i, p.body.size);
  T* s = p.body[i]->as<T>();
  EXPECT_NE(s, nullptr) << "statement " << i << " is " << kindName(p.body[i]->kind);
  return s;
}

}  // namespace

TEST(Parser, AssignmentsAndSubscripts) {
  auto p = parse(
      "x = 1;\nl[] = {1, 2:5:2, m()};\nl~{i}~{j} = 2;\nl[{1,2}] = {3,4};\nl(2) += 1;\nx++;\n");
  ASSERT_TRUE(p);
  ASSERT_EQ(p->body.size, 6u);
  auto* a = stmt<Assign>(*p, 0);
  EXPECT_EQ(a->target->name.base, "x");
  EXPECT_EQ(a->value->as<Number>()->value(*p), 1);
  auto* b = stmt<Assign>(*p, 1);
  EXPECT_EQ(b->target->sub, Subscript::All);
  auto* lit = b->value->as<ListLit>();
  ASSERT_TRUE(lit);
  ASSERT_EQ(lit->items.size, 3u);
  auto* r = lit->items[1]->as<Range>();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->step->as<Number>()->value(*p), 2);
  EXPECT_EQ(lit->items[2]->as<VarRef>()->paren, true);
  EXPECT_EQ(stmt<Assign>(*p, 2)->target->name.tildes().size, 2u);
  auto* d = stmt<Assign>(*p, 3);
  EXPECT_EQ(d->target->sub, Subscript::Indices);
  EXPECT_EQ(d->target->indices().size, 2u);
  auto* e = stmt<Assign>(*p, 4);
  EXPECT_EQ(e->op, AssignOp::Add);
  EXPECT_EQ(e->target->sub, Subscript::Index);
  EXPECT_TRUE(stmt<IncDec>(*p, 5)->increment);
}

TEST(Parser, ExpressionPrecedence) {
  auto p = parse("x = -2^2 + 3*4 > 1 && !y ? #l[] : Sin(Pi/2);\n");
  ASSERT_TRUE(p);
  auto* t = stmt<Assign>(*p, 0)->value->as<Ternary>();
  ASSERT_TRUE(t);
  auto* andOp = t->cond->as<Binary>();
  ASSERT_TRUE(andOp);
  EXPECT_EQ(andOp->op, BinOp::And);
  auto* gt = andOp->lhs->as<Binary>();
  EXPECT_EQ(gt->op, BinOp::Gt);
  auto* plus = gt->lhs->as<Binary>();
  EXPECT_EQ(plus->op, BinOp::Add);
  auto* neg = plus->lhs->as<Unary>();  // -(2^2)
  ASSERT_TRUE(neg);
  EXPECT_EQ(neg->operand->as<Binary>()->op, BinOp::Pow);
  EXPECT_TRUE(t->then->as<ListSize>());
  EXPECT_EQ(t->otherwise->as<Call>()->name, "Sin");
}

TEST(Parser, NegativeNumbersAreFolded) {
  auto p = parse("Point(1) = {-1, -.5e-3, 0};");
  ASSERT_TRUE(p);
  auto* c = stmt<Command>(*p, 0);
  EXPECT_EQ(c->rhs[0]->as<Number>()->value(*p), -1);
  EXPECT_EQ(c->rhs[1]->as<Number>()->value(*p), -0.0005);
  EXPECT_EQ(p->textOf(c->rhs[1]->as<Number>()->loc), "-.5e-3");
}

TEST(Parser, Options) {
  auto p = parse(
      "Mesh.Algorithm = 6;\nView[0].Name = \"x\";\nGeneral.Color.Background = {255,255,255};\n"
      "Mesh.Color.Points = Red;\nPlugin(Cut).A = 1;\nPlugin(Cut).Run;\n");
  ASSERT_TRUE(p);
  auto* a = stmt<OptionAssign>(*p, 0);
  EXPECT_EQ(a->target->category, "Mesh");
  EXPECT_EQ(a->target->path[0], "Algorithm");
  auto* b = stmt<OptionAssign>(*p, 1);
  EXPECT_EQ(b->target->category, "View");
  EXPECT_EQ(b->target->index->as<Number>()->value(*p), 0);
  auto* c = stmt<OptionAssign>(*p, 2);
  ASSERT_EQ(c->target->path.size, 2u);
  EXPECT_EQ(c->target->path[0], "Color");
  EXPECT_EQ(c->target->path[1], "Background");
  EXPECT_EQ(stmt<OptionAssign>(*p, 3)->value->as<VarRef>()->name.base, "Red");
  auto* e = stmt<OptionAssign>(*p, 4);
  EXPECT_EQ(e->target->category, "Plugin");
  EXPECT_EQ(e->target->arg, "Cut");
  EXPECT_EQ(e->target->path[0], "A");
  auto* f = stmt<Command>(*p, 5);
  EXPECT_EQ(f->phrase, "Plugin Run");
  EXPECT_EQ(f->word(), "Cut");
}

TEST(Parser, GeometryCommands) {
  auto p = parse(
      "Line Loop(1) = {1, 2, -3};\nPlane Surface(1) = {1};\nPhysical Surface(\"top\", 2) += {1};\n"
      "Transfinite Curve{1,2} = 10 Using Progression 1.2;\nPoint{5} In Surface{1};\n");
  ASSERT_TRUE(p);
  auto* a = stmt<Command>(*p, 0);
  EXPECT_EQ(a->phrase, "Curve Loop");
  EXPECT_EQ(a->spelling(), "Line Loop");
  EXPECT_EQ(a->rhs.size, 3u);
  EXPECT_TRUE(a->rhsBraced);
  auto* c = stmt<Command>(*p, 2);
  EXPECT_EQ(c->phrase, "Physical Surface");
  EXPECT_EQ(c->op, AssignOp::Add);
  EXPECT_EQ(c->tags[0]->as<String>()->text, "top");
  auto* d = stmt<Command>(*p, 3);
  EXPECT_EQ(d->phrase, "Transfinite Curve");
  EXPECT_EQ(d->args().size, 2u);
  EXPECT_EQ(d->rhs[0]->as<Number>()->value(*p), 10);
  ASSERT_EQ(d->clauses().size, 1u);
  EXPECT_EQ(d->clauses()[0].name, "Using Progression");
  auto* e = stmt<Command>(*p, 4);
  EXPECT_EQ(e->phrase, "Point In Surface");
  EXPECT_EQ(e->rhs[0]->as<Number>()->value(*p), 1);
}

TEST(Parser, ExtrudeBooleanTransformAsValues) {
  auto p = parse(
      "out[] = Extrude {0,0,1} { Surface{1}; Layers{10}; Recombine; };\n"
      "v() = BooleanUnion{ Volume{1}; Delete; }{ Volume{2}; Delete; };\n"
      "Translate {1,0,0} { Duplicata { Point{1}; } }\n"
      "b() = Boundary{ Surface{1}; };\n");
  ASSERT_TRUE(p);
  auto* ex = stmt<Assign>(*p, 0)->value->as<CommandExpr>()->command;
  EXPECT_EQ(ex->phrase, "Extrude");
  EXPECT_EQ(ex->args().size, 3u);
  ASSERT_EQ(ex->blocks().size, 1u);
  const Block& b = *ex->blocks()[0];
  ASSERT_EQ(b.size, 3u);
  EXPECT_EQ(b[0].kind, "Surface");
  EXPECT_EQ(b[1].kind, "Layers");
  EXPECT_EQ(b[2].kind, "Recombine");
  auto* bu = stmt<Assign>(*p, 1)->value->as<CommandExpr>()->command;
  ASSERT_EQ(bu->blocks().size, 2u);
  EXPECT_EQ((*bu->blocks()[0])[1].kind, "Delete");
  auto* tr = stmt<Command>(*p, 2);
  ASSERT_EQ(tr->blocks().size, 1u);
  const BlockItem& dup = (*tr->blocks()[0])[0];
  EXPECT_EQ(dup.kind, "Duplicata");
  ASSERT_TRUE(dup.nested);
  EXPECT_EQ((*dup.nested)[0].kind, "Point");
  EXPECT_EQ(stmt<Assign>(*p, 3)->value->as<CommandExpr>()->command->phrase, "Boundary");
}

TEST(Parser, FieldsAndOnelab) {
  auto p = parse(
      "Field[1] = Distance;\nField[1].CurvesList = {1, 2};\nBackground Field = 1;\n"
      "DefineConstant[ x = {1, Min 0, Max 2, Name \"a/b\", Choices {0=\"u\", 1=\"v\"}}, s = \"t\" "
      "];\n"
      "n = DefineNumber[3, Name \"p/n\"];\n");
  ASSERT_TRUE(p);
  auto* f = stmt<Command>(*p, 0);
  EXPECT_EQ(f->phrase, "Field");
  EXPECT_EQ(f->tagBracket, Bracket::Square);
  EXPECT_EQ(f->word(), "Distance");
  EXPECT_EQ(stmt<OptionAssign>(*p, 1)->target->category, "Field");
  EXPECT_EQ(stmt<Command>(*p, 2)->phrase, "Background Field");
  auto* dc = stmt<DefineConstant>(*p, 3);
  ASSERT_EQ(dc->items.size, 2u);
  const ConstItem& x = dc->items[0];
  EXPECT_EQ(x.value->as<Number>()->value(*p), 1);
  ASSERT_EQ(x.options.size, 4u);
  EXPECT_EQ(x.options[0].name, "Min");
  EXPECT_EQ(x.options[2].value->as<String>()->text, "a/b");
  EXPECT_EQ(x.options[3].choiceKeys.size, 2u);
  EXPECT_EQ(dc->items[1].value->as<String>()->text, "t");
  auto* n = stmt<Assign>(*p, 4)->value->as<OnelabDefine>();
  ASSERT_TRUE(n);
  EXPECT_EQ(n->options[0].name, "Name");
}

TEST(Parser, ControlFlowAndMacros) {
  auto p = parse(
      "For i In {1:3}\n  If (i == 2)\n    Printf(\"two\");\n  ElseIf (i == 3)\n    x = 1;\n  Else\n"
      "    x = 2;\n  EndIf\nEndFor\nMacro Foo\n  y = 1;\nReturn\nCall Foo;\nCall Str(\"Foo\");\n"
      "Include \"a.geo\";\nPrintf(\"%g\", x) >> \"out.txt\";\nExit;\n");
  ASSERT_TRUE(p);
  auto* f = stmt<For>(*p, 0);
  EXPECT_EQ(f->var->base, "i");
  EXPECT_EQ(f->to->as<Number>()->value(*p), 3);
  EXPECT_EQ(f->step, nullptr);
  auto* i = f->body[0]->as<If>();
  ASSERT_TRUE(i);
  EXPECT_EQ(i->branches.size, 2u);
  EXPECT_TRUE(i->hasElse);
  EXPECT_EQ(p->locOf(*i).line, 2);
  EXPECT_EQ(p->locOf(*i).column, 3);
  auto* m = stmt<MacroDef>(*p, 1);
  EXPECT_EQ(m->name->as<VarRef>()->name.base, "Foo");
  EXPECT_EQ(m->body.size, 1u);
  EXPECT_TRUE(stmt<CallMacro>(*p, 2)->name->as<VarRef>());
  EXPECT_TRUE(stmt<CallMacro>(*p, 3)->name->as<Call>());
  EXPECT_TRUE(stmt<Include>(*p, 4));
  auto* pr = stmt<Print>(*p, 5);
  EXPECT_EQ(pr->redirect, Redirect::Append);
  EXPECT_EQ(pr->args.size, 1u);
  EXPECT_TRUE(stmt<Exit>(*p, 6));
}

TEST(Parser, Views) {
  auto p = parse(
      "View \"v\" {\n  ST(0,0,0, 1,0,0, 0,1,0){1, 2, 3};\n  T2(10, 20, 0){\"txt\"};\n  TIME{0, "
      "1};\n};\n");
  ASSERT_TRUE(p);
  auto* v = stmt<ViewDef>(*p, 0);
  ASSERT_EQ(v->items.size, 3u);
  EXPECT_EQ(v->items[0].type, "ST");
  EXPECT_EQ(v->items[0].coords.size, 9u);
  EXPECT_EQ(v->items[0].values.size, 3u);
  EXPECT_EQ(v->items[1].values[0]->as<String>()->text, "txt");
  EXPECT_EQ(v->items[2].type, "TIME");
  EXPECT_EQ(v->items[2].values.size, 2u);
}

TEST(Parser, SpansCoverTheStatement) {
  auto p = parse("x = 1;\n  Point(1) = {0, 0, 0};\n");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->textOf(p->body[0]->loc), "x = 1;");
  EXPECT_EQ(p->textOf(p->body[1]->loc), "Point(1) = {0, 0, 0};");
  EXPECT_EQ(p->locOf(*p->body[1]).line, 2);
  EXPECT_EQ(p->locOf(*p->body[1]).column, 3);
}

TEST(Parser, SyntaxErrorMessageWithCaret) {
  std::vector<std::string> errors;
  EXPECT_EQ(parse("x = 1;\ny = 2 +* 3;\n", &errors), nullptr);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0],
            "Error   : 't.geo', line 2, column 8: syntax error near '*'\ny = 2 +* 3;\n       ^");
}

TEST(Parser, EndOfFileAndUnclosedBlocks) {
  EXPECT_EQ(firstError("x = (1 +"),
            "Error   : 't.geo', line 1, column 9: unexpected end of file\nx = (1 +\n        ^");
  auto startsWith = [](const std::string& s, const std::string& prefix) {
    return s.compare(0, prefix.size(), prefix) == 0;
  };
  EXPECT_PRED2(startsWith, firstError("x = 1;\nFor i In {1:2}\n  If (i)\n  EndIf\n"),
               "Error   : 't.geo', line 2, column 1: unclosed For\n");
  EXPECT_PRED2(startsWith, firstError("If (1)\n  Macro m\n x = 1;\n"),
               "Error   : 't.geo', line 2, column 3: unclosed Macro\n");
  EXPECT_PRED2(startsWith, firstError("x = 1;\nEndFor\n"),
               "Error   : 't.geo', line 2, column 1: syntax error near 'EndFor'\n");
  EXPECT_PRED2(startsWith, firstError("For i In {1:2}\n  If (i)\nEndFor\n"),
               "Error   : 't.geo', line 2, column 3: unclosed If\n");
}

TEST(Parser, UnterminatedString) {
  EXPECT_EQ(firstError("Printf(\"abc);\nx = 1;\n"),
            "Error   : 't.geo', line 1, column 8: unterminated string\nPrintf(\"abc);\n       ^");
}

TEST(Parser, IncompleteInputForTheRepl) {
  Log log;
  log.setSink([](std::string_view, bool) {});
  bool incomplete = false;
  EXPECT_EQ(parseString("For i In {1:2}\n  x = i;\n", "<stdin>", log, &incomplete), nullptr);
  EXPECT_TRUE(incomplete);
  EXPECT_EQ(parseString("s = \"abc", "<stdin>", log, &incomplete), nullptr);
  EXPECT_TRUE(incomplete);
  EXPECT_EQ(parseString("x = 1 +* 2;", "<stdin>", log, &incomplete), nullptr);
  EXPECT_FALSE(incomplete);
  EXPECT_NE(parseString("x = 1;", "<stdin>", log, &incomplete), nullptr);
  EXPECT_FALSE(incomplete);
}
