// Tests of command-line parsing: gmsh's flags, their options, and errors.
#include <gtest/gtest.h>

#include <vector>

#include "app/cli.h"
#include "common/suggest.h"

using namespace geovm;

namespace {
bool parse(std::vector<const char*> args, CommandLine& cl, std::string& err) {
  args.insert(args.begin(), "geovm");
  return parseCommandLine(int(args.size()), const_cast<char**>(args.data()), cl, err);
}
double numberOption(const CommandLine& cl, const std::string& name) {
  double v = -12345;
  for (auto& [n, x] : cl.numberOptions)
    if (n == name) v = x;
  return v;
}
}  // namespace

TEST(Cli, FilesAndBatchMeshing) {
  CommandLine cl;
  std::string err;
  ASSERT_TRUE(parse({"a.geo", "-2", "-o", "out.msh", "b.msh", "-save_all", "-bin"}, cl, err))
      << err;
  EXPECT_EQ(cl.files, (std::vector<std::string>{"a.geo", "b.msh"}));
  EXPECT_EQ(cl.meshDim, 2);
  EXPECT_EQ(cl.output, "out.msh");
  EXPECT_EQ(numberOption(cl, "Mesh.SaveAll"), 1);
  EXPECT_EQ(numberOption(cl, "Mesh.Binary"), 1);
}

TEST(Cli, FormatNamesSetMeshFormatAndVersion) {
  CommandLine cl;
  std::string err;
  ASSERT_TRUE(parse({"-format", "msh22"}, cl, err));
  EXPECT_EQ(numberOption(cl, "Mesh.Format"), 1);
  EXPECT_DOUBLE_EQ(numberOption(cl, "Mesh.MshFileVersion"), 2.2);
  CommandLine cl2;
  ASSERT_TRUE(parse({"-format", "vtk"}, cl2, err));
  EXPECT_EQ(numberOption(cl2, "Mesh.Format"), 16);
  CommandLine cl3;
  EXPECT_FALSE(parse({"-format", "xyz"}, cl3, err));
  EXPECT_NE(err.find("unknown mesh format 'xyz'"), std::string::npos) << err;
  EXPECT_NE(err.find("msh41"), std::string::npos) << err;
}

// -format png|svg|pdf|eps: a picture of the result (no Mesh.Format).
TEST(Cli, PictureFormats) {
  CommandLine cl;
  std::string err;
  ASSERT_TRUE(parse({"-format", "svg"}, cl, err)) << err;
  EXPECT_EQ(cl.format, "svg");
  EXPECT_EQ(numberOption(cl, "Mesh.Format"), -12345);
  EXPECT_TRUE(isPictureFormat("png"));
  EXPECT_FALSE(isPictureFormat("gif"));
}

TEST(Cli, SizeAndAlgorithmFlags) {
  CommandLine cl;
  std::string err;
  ASSERT_TRUE(parse({"-clscale", "0.5", "-clmin", "0.01", "-clmax", "2", "-order", "2", "-algo",
                     "del2d", "-algo", "hxt", "-nt", "4", "-optimize"},
                    cl, err))
      << err;
  EXPECT_EQ(numberOption(cl, "Mesh.MeshSizeFactor"), 0.5);
  EXPECT_EQ(numberOption(cl, "Mesh.MeshSizeMin"), 0.01);
  EXPECT_EQ(numberOption(cl, "Mesh.MeshSizeMax"), 2);
  EXPECT_EQ(numberOption(cl, "Mesh.ElementOrder"), 2);
  EXPECT_EQ(numberOption(cl, "Mesh.Algorithm"), 5);
  EXPECT_EQ(numberOption(cl, "Mesh.Algorithm3D"), 10);
  EXPECT_EQ(numberOption(cl, "General.NumThreads"), 4);
  EXPECT_EQ(numberOption(cl, "Mesh.Optimize"), 1);
  CommandLine bad;
  EXPECT_FALSE(parse({"-algo", "fastest"}, bad, err));
  EXPECT_NE(err.find("unknown mesh algorithm 'fastest'"), std::string::npos);
}

TEST(Cli, SetNumberSetStringString) {
  CommandLine cl;
  std::string err;
  ASSERT_TRUE(parse({"-setnumber", "lc", "0.1", "-setstring", "name", "x y", "-string",
                     "Mesh.Algorithm=5;", "-v", "2", "-"},
                    cl, err));
  ASSERT_EQ(cl.setNumbers.size(), 1u);
  EXPECT_EQ(cl.setNumbers[0].first, "lc");
  EXPECT_EQ(cl.setNumbers[0].second, 0.1);
  ASSERT_EQ(cl.setStrings.size(), 1u);
  EXPECT_EQ(cl.setStrings[0].second, "x y");
  EXPECT_EQ(cl.strings.at(0), "Mesh.Algorithm=5;");
  EXPECT_EQ(cl.verbosity.value_or(-1), 2);
  EXPECT_TRUE(cl.exitAfterParse);
}

// A likely typo gets the closest flag (or format, algorithm) instead of the whole list.
TEST(Cli, DidYouMean) {
  std::string err;
  CommandLine a;
  EXPECT_FALSE(parse({"-clscal", "2"}, a, err));
  EXPECT_EQ(err, "Unknown option '-clscal' (did you mean '-clscale'?)");
  CommandLine b;
  EXPECT_FALSE(parse({"-setnumbr", "x", "1"}, b, err));
  EXPECT_EQ(err, "Unknown option '-setnumbr' (did you mean '-setnumber'?)");
  CommandLine c;
  EXPECT_FALSE(parse({"-format", "unvv"}, c, err));
  EXPECT_NE(err.find("unknown mesh format 'unvv' (did you mean 'unv'?)"), std::string::npos) << err;
  CommandLine d;
  EXPECT_FALSE(parse({"-algo", "frontal2d"}, d, err));
  EXPECT_NE(err.find("(did you mean 'front2d'?)"), std::string::npos) << err;
  EXPECT_EQ(editDistance("Mesh", "mesh"), 0u);  // letter case ignored
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(editDistance("widht", "width"), 1u);  // swapped neighbours: one edit
  EXPECT_EQ(closestName("ab", std::vector<std::string>{"abc"}), "") << "short names: no guess";
}

TEST(Cli, Errors) {
  std::string err;
  CommandLine a;
  EXPECT_FALSE(parse({"-bogus"}, a, err));
  EXPECT_NE(err.find("Unknown option '-bogus'"), std::string::npos);
  EXPECT_NE(err.find("-setnumber"), std::string::npos) << "lists the valid flags";
  CommandLine b;
  EXPECT_FALSE(parse({"-o"}, b, err));
  EXPECT_NE(err.find("needs 1 argument"), std::string::npos) << err;
  CommandLine c;
  EXPECT_FALSE(parse({"-setnumber", "x", "abc"}, c, err));
  EXPECT_NE(err.find("'abc' is not a number"), std::string::npos) << err;
  CommandLine d;
  EXPECT_FALSE(parse({"-clscale", "1e"}, d, err));
}

TEST(Cli, UsageListsEveryFlag) {
  std::string u = usageText();
  for (auto f : {"-0",        "-3",         "-o",         "-format", "-bin",
                 "-save_all", "-setnumber", "-setstring", "-string", "-parse_and_exit",
                 "-v",        "-nt",        "-clscale",   "-clmin",  "-clmax",
                 "-order",    "-algo",      "-optimize",  "-log",    "-info",
                 "-version",  "-help"})
    EXPECT_NE(u.find(std::string("  ") + f + " "), std::string::npos) << f;
}

// Every kind of effect the flag table's rows have (app/cli.cpp's Effect), one flag each.
TEST(Cli, EveryKindOfFlagEffect) {
  CommandLine cl;
  std::string err;
  ASSERT_TRUE(parse({"-new",
                     "a.geo",
                     "b.msh",
                     "-open",
                     "c.geo",
                     "-merge",
                     "d.pos",
                     "-n",
                     "-dump_ast",
                     "-theme",
                     "gtk+",
                     "-option",
                     "o.opt",
                     "-log",
                     "x.log",
                     "-bgm",
                     "bg.pos",
                     "-part",
                     "3",
                     "-part_weight",
                     "tet",
                     "2",
                     "-optimize_netgen",
                     "-part_no_topo",
                     "-refine"},
                    cl, err))
      << err;
  using R = CommandLine::Read;
  EXPECT_EQ(cl.fileReads, (std::vector<R>{R::NewModel, R::Merge, R::Open, R::Merge}));
  EXPECT_TRUE(cl.dumpAst);
  ASSERT_EQ(cl.stringOptions.size(), 1u);
  EXPECT_EQ(cl.stringOptions[0].first, "General.FltkTheme");
  EXPECT_EQ(cl.stringOptions[0].second, "gtk+");
  EXPECT_EQ(cl.optionFiles, (std::vector<std::string>{"o.opt"}));
  EXPECT_EQ(cl.logFile, "x.log");
  EXPECT_EQ(cl.bgm, "bg.pos");
  EXPECT_EQ(cl.partitions, 3);
  EXPECT_EQ(numberOption(cl, "Mesh.NbPartitions"), 3);
  EXPECT_EQ(numberOption(cl, "Mesh.PartitionTetWeight"), 2);
  EXPECT_EQ(numberOption(cl, "Mesh.Optimize"), 1);
  EXPECT_EQ(numberOption(cl, "Mesh.PartitionCreateTopology"), 0);
  ASSERT_EQ(cl.warnings.size(), 1u);
  EXPECT_NE(cl.warnings[0].find("no Netgen optimizer"), std::string::npos);
  EXPECT_TRUE(cl.refine && cl.save);
  EXPECT_EQ(cl.meshDim, -1);
  CommandLine m;
  EXPECT_FALSE(parse({"-match"}, m, err));
  EXPECT_EQ(err, "Option '-match': Matching geometries and meshes (-match) is not implemented yet");
  CommandLine p;
  EXPECT_FALSE(parse({"-part", "0"}, p, err));
  EXPECT_EQ(err, "Option '-part': -part needs a number of partitions of at least 1, not '0'");
  CommandLine s;
  EXPECT_FALSE(parse({"-max_steps", "-1"}, s, err));
  EXPECT_EQ(err, "Option '-max_steps': -max_steps needs a whole number of steps, not '-1'");
}
