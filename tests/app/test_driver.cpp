// End-to-end tests of the geovm binary's command line: version, help, and the errors
// for unknown flags, missing and unreadable files (clear message, exit status 1).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>

#include "support/process.h"

using namespace geovm::test;

TEST(Driver, Version) {
  // On stderr, as gmsh 4.8.4 prints its "4.8.4".
  auto r = run(geovmBin() + " -version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.err, "4.12.0\n");
  EXPECT_EQ(r.out, "");
}

TEST(Driver, UnwrittenFormatRefusedBeforeMeshing) {
  // -format p3d (gmsh writes Plot3D files) and the extension of a format geovm does not
  // write stop the run before the script is read: no "Reading" line, no file.
  std::string dir = tempDir();
  std::ofstream(dir + "/p.geo") << "Point(1) = {0, 0, 0};\n";
  auto r = run(geovmBin() + " p.geo -1 -format p3d", dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.rfind("Error   : mesh format 28 (p3d) is not implemented (writing 'p.p3d'; geovm "
                        "writes msh (MSH 4.1, 4.0, 3, 2.2 and 1), unv, vtk",
                        0),
            0u)
      << r.err;
  EXPECT_EQ(r.out.find("Reading"), std::string::npos) << r.out;
  r = run(geovmBin() + " p.geo -1 -o p.cgns", dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("mesh format 32 (cgns) is not implemented (writing 'p.cgns'; geovm writes "
                       "msh (MSH 4.1, 4.0, 3, 2.2 and 1), unv, vtk"),
            std::string::npos)
      << r.err;
  struct stat st;
  EXPECT_NE(stat((dir + "/p.cgns").c_str(), &st), 0);
  EXPECT_NE(stat((dir + "/p.p3d").c_str(), &st), 0);
}

TEST(Driver, Help) {
  auto r = run(geovmBin() + " -help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("Usage: geovm [options] [files]"), std::string::npos);
  EXPECT_NE(r.out.find("-setnumber name value"), std::string::npos);
}

TEST(Driver, UnknownFlag) {
  auto r = run(geovmBin() + " -frobnicate");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.rfind("Error   : Unknown option '-frobnicate' (valid options: -0, -1", 0), 0u)
      << r.err;
}

TEST(Driver, MissingFile) {
  auto r = run(geovmBin() + " no-such-file.geo -0");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "Error   : Cannot open file 'no-such-file.geo': No such file or directory\n");
}

TEST(Driver, UnreadableFile) {
  std::string dir = tempDir();
  EXPECT_EQ(mkdir((dir + "/adir.geo").c_str(), 0755), 0);
  auto r = run(geovmBin() + " adir.geo -0", dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "Error   : Cannot read file 'adir.geo'\n");
}

TEST(Driver, LogFileGetsMessages) {
  std::string dir = tempDir();
  auto r = run(geovmBin() + " -log run.log missing.geo", dir);
  EXPECT_EQ(r.status, 1);
  // As Gmsh's log files: short level names, no padding.
  EXPECT_NE(readFile(dir + "/run.log").find("Error: Cannot open file 'missing.geo'"),
            std::string::npos);
}
