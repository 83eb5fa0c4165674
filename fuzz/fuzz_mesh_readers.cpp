// libFuzzer target: the mesh file readers. The input is written to a file (the readers
// map files), read as MSH (2.2 or 4.1, ASCII or binary: the file says which) when it
// starts with '$', as STL otherwise; a mesh read without error is then written back as
// MSH 4.1, through the tables indexed by node tag that every merged mesh goes through.
// Anything but a ScriptError escaping is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "common/source_loc.h"
#include "mesh/io/mesh_io.h"
#include "mesh/mesh_data.h"

namespace {

std::string tempPath(const char* ext) {
  return "/tmp/geovm_fuzz_" + std::to_string(::getpid()) + ext;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  bool msh = size > 0 && data[0] == '$';
  std::string in = tempPath(msh ? ".msh" : ".stl"), out = tempPath("_out.msh");
  if (std::FILE* f = std::fopen(in.c_str(), "wb")) {
    if (size) std::fwrite(data, 1, size, f);
    std::fclose(f);
  } else {
    return 0;
  }
  geovm::mesh::Mesh mesh;
  try {
    if (msh)
      geovm::mesh::readMsh(mesh, in);
    else
      geovm::mesh::readStl(mesh, in);
    geovm::mesh::WriteSettings settings;
    geovm::mesh::writeMsh4(mesh, out, settings);
  } catch (const geovm::ScriptError&) {
  }
  std::remove(in.c_str());
  std::remove(out.c_str());
  return 0;
}
