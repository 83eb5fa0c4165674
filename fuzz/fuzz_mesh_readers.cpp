// libFuzzer target: the mesh file readers. The input is written to a file (the readers
// map files), read as MSH (2.2 or 4.1, ASCII or binary: the file says which) when it
// starts with '$', as STL otherwise; a mesh read without error is then written back as
// MSH 4.1, through the tables indexed by node tag that every merged mesh goes through.
// Anything but a ScriptError escaping is a finding.

#include <cstdint>
#include <string>

#include "common/source_loc.h"
#include "fuzz/temp_input.h"
#include "mesh/io/mesh_io.h"
#include "mesh/mesh_data.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  bool msh = size > 0 && data[0] == '$';
  geovm::fuzz::TempInput input("geovm_fuzz_", msh ? ".msh" : ".stl", data, size);
  geovm::fuzz::TempInput output("geovm_fuzz_", "_out.msh", nullptr, 0);
  if (!input.ok()) return 0;
  const std::string& in = input.path();
  const std::string& out = output.path();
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
  return 0;
}
