// Mesh file speed benchmark: builds a structured mesh of n^3 hexahedra (default n = 80:
// 512,000 hexahedra, 531,441 nodes) with its boundary quadrangles, and times writing and
// reading it in MSH 4.1 ASCII and binary (and MSH 2.2). bench/mesh_io.py runs it side by
// side with `gmsh big.msh -0 -o out.msh` and prints the ratios.
//
//   mesh_io_bench DIR [n]     (build: cmake --build build --target mesh_io_bench)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "mesh/box_mesh.h"
#include "mesh/io/mesh_io.h"

using namespace geovm::mesh;

namespace {

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Times a write, a read, and a read+write conversion (what `gmsh in.msh -0 -o out.msh` does).
void measure(const char* label, const std::string& dir, double version, bool binary,
             const Mesh& m) {
  WriteSettings s;
  s.mshVersion = version;
  s.binary = binary;
  s.saveAll = true;
  std::string in = dir + "/" + label + ".msh", out = dir + "/" + label + "_out.msh";
  auto t0 = std::chrono::steady_clock::now();
  writeMesh(m, in, s);
  double w = seconds(t0);
  t0 = std::chrono::steady_clock::now();
  Mesh back;
  readMsh(back, in);
  double r = seconds(t0);
  t0 = std::chrono::steady_clock::now();
  Mesh conv;
  readMsh(conv, in);
  writeMesh(conv, out, s);
  double c = seconds(t0);
  std::printf("%s write %.3f read %.3f convert %.3f (nodes %zu elements %zu)\n", label, w, r, c,
              back.numNodes(), back.numElements());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: mesh_io_bench DIR [n]\n");
    return 2;
  }
  std::string dir = argv[1];
  int n = argc > 2 ? std::atoi(argv[2]) : 80;
  Mesh m = test::boxHexMesh(n);
  std::printf("mesh: %d^3 = %d hexahedra, %zu nodes, %zu elements\n", n, n * n * n, m.numNodes(),
              m.numElements());
  try {
    measure("msh41_ascii", dir, 4.1, false, m);
    measure("msh41_binary", dir, 4.1, true, m);
    measure("msh22_ascii", dir, 2.2, false, m);
    measure("msh22_binary", dir, 2.2, true, m);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "Error   : %s\n", e.what());
    return 1;
  }
  return 0;
}
