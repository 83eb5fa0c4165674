// Tests of the interactive session: how input is classified, how values print, and the
// real program driven through a pseudo-terminal (values, multi-line blocks, error
// recovery with state kept, history across two sessions, completion of option names).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>

#include "repl/repl.h"
#include "support/process.h"
#include "support/pty.h"

using namespace geovm;
using geovm::repl::classifyInput;
using geovm::repl::InputKind;

TEST(ReplInput, Classification) {
  EXPECT_EQ(classifyInput("x = 1;"), InputKind::Statements);
  EXPECT_EQ(classifyInput("x = 1; y = 2;\n"), InputKind::Statements);
  EXPECT_EQ(classifyInput("1+2"), InputKind::Expression);
  EXPECT_EQ(classifyInput("l[]"), InputKind::Expression);
  EXPECT_EQ(classifyInput("Mesh.Algorithm"), InputKind::Expression);
  EXPECT_EQ(classifyInput("\"text\";"), InputKind::Expression);
  EXPECT_EQ(classifyInput("For i In {1:3}\n"), InputKind::Incomplete);
  EXPECT_EQ(classifyInput("For i In {1:3}\n  Printf(\"%g\", i);\n"), InputKind::Incomplete);
  EXPECT_EQ(classifyInput("For i In {1:3}\n  Printf(\"%g\", i);\nEndFor\n"), InputKind::Statements);
  EXPECT_EQ(classifyInput("If (1)\n"), InputKind::Incomplete);
  EXPECT_EQ(classifyInput("Macro m\n"), InputKind::Incomplete);
  EXPECT_EQ(classifyInput("x = 1"), InputKind::Incomplete);
  EXPECT_EQ(classifyInput("x = = 1;"), InputKind::Error);
  EXPECT_EQ(classifyInput("EndFor"), InputKind::Error);
}

TEST(ReplInput, FormatValue) {
  EXPECT_EQ(repl::formatValue(vm::Value(3.0)), "3");
  EXPECT_EQ(repl::formatValue(vm::Value(0.1)), "0.1");
  EXPECT_EQ(repl::formatValue(vm::Value::makeNumList({1, 2, 3})), "{1, 2, 3}");
  EXPECT_EQ(repl::formatValue(vm::Value::makeNumList({})), "{}");
  EXPECT_EQ(repl::formatValue(vm::Value::makeStr("abc")), "\"abc\"");
  EXPECT_EQ(repl::formatValue(vm::Value::makeStrList({"a", "b"})), "{\"a\", \"b\"}");
}

namespace {
struct Session {
  std::string home = test::tempDir();
  test::PtySession pty;
  explicit Session(const std::string& home_)
      : home(home_), pty({GEOVM_BIN}, home_, {"HOME=" + home_}) {}
  Session() : Session(test::tempDir()) {}
  bool prompt() { return pty.waitFor("geovm> "); }
  // Sends a line and waits for the next prompt; returns what was printed in between.
  std::string enter(const std::string& line) {
    pty.sendLine(line);
    size_t from = pty.mark();
    EXPECT_TRUE(pty.waitFor("geovm> ")) << "no prompt after: " << line << "\n" << pty.output();
    return pty.output().substr(from);
  }
};
}  // namespace

TEST(ReplPty, ValuesAndAssignments) {
  Session s;
  ASSERT_TRUE(s.prompt()) << s.pty.output();
  EXPECT_NE(s.enter("1+2").find("\r\n3\r\n"), std::string::npos);
  std::string quiet = s.enter("l[] = {1, 2, 3};");
  EXPECT_EQ(quiet.find("{"), quiet.find("{1, 2, 3};")) << "an assignment prints nothing: " << quiet;
  EXPECT_NE(s.enter("l[]").find("{1, 2, 3}"), std::string::npos);
  std::string alg = s.enter("Mesh.Algorithm");
  EXPECT_NE(alg.find("\r\n6\r\n"), std::string::npos) << alg;
  EXPECT_NE(s.enter("StrCat(\"a\", \"b\")").find("\"ab\""), std::string::npos);
  s.pty.sendLine(".quit");
  EXPECT_EQ(s.pty.wait(), 0);
}

TEST(ReplPty, MultiLineBlock) {
  Session s;
  ASSERT_TRUE(s.prompt());
  s.pty.sendLine("For i In {1:3}");
  ASSERT_TRUE(s.pty.waitFor("   ... "));
  s.pty.sendLine("  Printf(\"i=%g\", i);");
  ASSERT_TRUE(s.pty.waitFor("   ... "));
  std::string out = s.enter("EndFor");
  EXPECT_NE(out.find("i=1\r\ni=2\r\ni=3"), std::string::npos) << out;
}

TEST(ReplPty, ErrorsKeepTheState) {
  Session s;
  ASSERT_TRUE(s.prompt());
  s.enter("x = 5;");
  std::string err = s.enter("y = x + z;");
  EXPECT_NE(err.find("Error   : '<input>', line 1, column"), std::string::npos) << err;
  EXPECT_NE(err.find("Unknown variable 'z'"), std::string::npos) << err;
  std::string syn = s.enter("x = = 2;");
  EXPECT_NE(syn.find("syntax error"), std::string::npos) << syn;
  EXPECT_NE(s.enter("x").find("\r\n5\r\n"), std::string::npos);
  EXPECT_NE(s.enter(".vars").find("x = 5"), std::string::npos);
}

TEST(ReplPty, HistoryAcrossSessions) {
  std::string home = test::tempDir();
  {
    Session s(home);
    ASSERT_TRUE(s.prompt());
    s.enter("hist_value = 42;");
    s.pty.sendLine(".quit");
    EXPECT_EQ(s.pty.wait(), 0);
  }
  // libedit's history file escapes spaces as \040.
  EXPECT_NE(test::readFile(home + "/.geovm_history").find("hist_value\\040=\\04042;"),
            std::string::npos)
      << test::readFile(home + "/.geovm_history");
  Session s(home);
  ASSERT_TRUE(s.prompt());
  ASSERT_TRUE(s.pty.waitForRawMode());
  s.pty.send("\x1b[A\x1b[A");  // Up twice: back past ".quit" to the assignment
  s.pty.send("\r");
  ASSERT_TRUE(s.pty.waitFor("hist_value = 42;\r\n")) << s.pty.output();
  ASSERT_TRUE(s.pty.waitFor("geovm> "));
  EXPECT_NE(s.enter("hist_value").find("\r\n42\r\n"), std::string::npos) << s.pty.output();
}

TEST(ReplPty, CompletesOptionNames) {
  Session s;
  ASSERT_TRUE(s.prompt());
  ASSERT_TRUE(s.pty.waitForRawMode());
  s.pty.send("Mesh.Algori\t");
  ASSERT_TRUE(s.pty.waitFor("Mesh.Algorithm")) << s.pty.output();
  s.pty.send("3D\r");
  EXPECT_TRUE(s.pty.waitFor("\r\n1\r\n")) << s.pty.output();  // Mesh.Algorithm3D = 1
}

TEST(ReplPty, ExitStatusAndEndOfInput) {
  Session s;
  ASSERT_TRUE(s.prompt());
  s.pty.sendLine("Exit 3;");
  EXPECT_EQ(s.pty.wait(), 3);
  Session t;
  ASSERT_TRUE(t.prompt());
  ASSERT_TRUE(t.pty.waitForRawMode());
  t.pty.send("\x04");  // Ctrl-D on an empty line
  EXPECT_EQ(t.pty.wait(), 0);
}

TEST(ReplPty, ReplAfterScriptKeepsItsState) {
  std::string dir = test::tempDir();
  std::ofstream(dir + "/m.geo") << "from_script = 7;\n";
  test::PtySession pty({GEOVM_BIN, "m.geo", "-repl"}, dir, {"HOME=" + dir});
  ASSERT_TRUE(pty.waitFor("geovm> "));
  pty.sendLine("from_script * 2");
  EXPECT_TRUE(pty.waitFor("\r\n14\r\n")) << pty.output();
}

TEST(ReplPty, CtrlCInterruptsAStatementAndKeepsTheSession) {
  Session s;
  ASSERT_TRUE(s.prompt());
  s.enter("kept = 11;");
  ASSERT_TRUE(s.pty.waitForRawMode());
  s.pty.sendLine("For i In {1:1e12} If (i == 1) Printf(\"started\"); EndIf spin = i; EndFor");
  ASSERT_TRUE(s.pty.waitFor("started\r\n"));  // the loop is running
  s.pty.interrupt();
  ASSERT_TRUE(s.pty.waitFor("Interrupted")) << s.pty.output();
  ASSERT_TRUE(s.pty.waitFor("geovm> ")) << s.pty.output();
  EXPECT_NE(s.enter("kept").find("\r\n11\r\n"), std::string::npos) << s.pty.output();
  // At the prompt, Ctrl-C drops the unfinished block.
  s.pty.sendLine("For j In {1:3}");
  ASSERT_TRUE(s.pty.waitFor("   ... "));
  ASSERT_TRUE(s.pty.waitForRawMode());
  s.pty.interrupt();
  ASSERT_TRUE(s.pty.waitFor("geovm> ")) << s.pty.output();
  EXPECT_NE(s.enter("1+1").find("\r\n2\r\n"), std::string::npos) << s.pty.output();
}

TEST(ReplPty, NewcomerSessionBuildsMeshesAndSavesASquare) {
  Session s;
  ASSERT_TRUE(s.prompt());
  s.enter("Point(1) = {0, 0, 0, 0.1}; Point(2) = {1, 0, 0, 0.1};");
  s.enter("Point(3) = {1, 1, 0, 0.1}; Point(4) = {0, 1, 0, 0.1};");
  s.enter("For i In {1:4} Line(i) = {i, i % 4 + 1}; EndFor");
  s.enter("Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};");
  s.enter("Physical Curve(\"border\") = {1:4};");
  std::string ents = s.enter(".entities");
  EXPECT_NE(ents.find("Points:   1 2 3 4 (4)"), std::string::npos) << ents;
  EXPECT_NE(ents.find("Surfaces: 1 (1)"), std::string::npos) << ents;
  EXPECT_NE(ents.find("Curve 1 \"border\": 1 2 3 4"), std::string::npos) << ents;
  s.enter(".mesh 1");
  std::string meshed = s.enter(".entities");
  EXPECT_NE(meshed.find("Mesh (up to 1D): 40 nodes, 44 elements"), std::string::npos) << meshed;
  s.enter(".save square.msh");
  std::string msh = test::readFile(s.home + "/square.msh");
  EXPECT_EQ(msh.rfind("$MeshFormat\n4.1 0 8\n", 0), 0u) << msh.substr(0, 100);
  EXPECT_NE(msh.find("$Elements"), std::string::npos);
  // .print draws a picture (PNG: the 8-byte signature, then the IHDR with 800x600).
  std::string printed = s.enter(".print square.png");
  EXPECT_NE(printed.find("Done writing 'square.png'"), std::string::npos) << printed;
  std::string png = test::readFile(s.home + "/square.png");
  ASSERT_GE(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(png.substr(16, 8), std::string("\0\0\x03\x20\0\0\x02\x58", 8));
  std::string gif = s.enter(".print square.gif");
  EXPECT_NE(gif.find("Error   : Print \"square.gif\": this picture format is not supported"),
            std::string::npos)
      << gif;
  std::string bad = s.enter(".mesh 7");
  EXPECT_NE(bad.find("Error   : .mesh needs a dimension"), std::string::npos) << bad;
  s.enter("Mesh.Algorithm = 5;");
  s.enter("SetFactory(\"OpenCASCADE\"); Box(1) = {2, 0, 0, 1, 1, 1};");
  s.enter("Transfinite Curve{1} = 5;");
  // .entities lists both kernels' entities: the box's are numbered after the square's
  // (gmsh 4.8.4 on these lines: 12 points, 7 surfaces, 1 volume, the last tags 12 and 7;
  // the transfinite command synchronised them).
  std::string both = s.enter(".entities");
  EXPECT_NE(both.find("Points:   1 2 3 4 5 6 7 8 9 10 11 12 (12)"), std::string::npos) << both;
  EXPECT_NE(both.find("Curves:   1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 (16)"), std::string::npos)
      << both;
  EXPECT_NE(both.find("Surfaces: 1 2 3 4 5 6 7 (7)"), std::string::npos) << both;
  EXPECT_NE(both.find("Volumes:  1 (1)"), std::string::npos) << both;
  s.enter(".reset");
  std::string empty = s.enter(".entities");
  EXPECT_NE(empty.find("Points:   (none)"), std::string::npos) << empty;
  EXPECT_EQ(empty.find("Mesh ("), std::string::npos) << empty;
  EXPECT_NE(s.enter("Mesh.Algorithm").find("\r\n6\r\n"), std::string::npos);
  EXPECT_NE(s.enter(".vars").find("(no variables)"), std::string::npos);
  // Both kernels are forgotten (the box is not meshed), the built-in kernel takes the
  // commands again, and its attributes go to the session's tables: a transfinite line
  // made after the reset gets its 5 nodes (3 nodes per the size without it).
  s.enter("Mesh 3;");
  EXPECT_NE(s.enter("Mesh.NbNodes").find("\r\n0\r\n"), std::string::npos) << s.pty.output();
  s.enter("Point(1) = {0, 0, 0, 0.5}; Point(2) = {1, 0, 0, 0.5}; Line(1) = {1, 2};");
  s.enter("Transfinite Curve{1} = 5; Mesh 1;");
  EXPECT_NE(s.enter("Mesh.NbNodes").find("\r\n5\r\n"), std::string::npos) << s.pty.output();
  // both kernels were emptied (the OpenCASCADE box too)
  EXPECT_NE(s.enter("v[] = Volume{:}; Printf(\"volumes %g\", #v[]);").find("volumes 0"),
            std::string::npos);
}
