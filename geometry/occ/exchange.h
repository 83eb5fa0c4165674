// STEP and IGES files for the OpenCASCADE kernel: OCCT's data exchange toolkits (TKSTEP*,
// TKIGES, TKXSBase, about 40% of the relocations of loading OCCT) are in their own module,
// libgeovm_occ_io.so (exchange.cpp), which the kernel's module loads with dlopen on the
// first STEP or IGES import or STEP export (query.cpp), so that the other OpenCASCADE
// scripts do not load them. BREP files need no module.
#pragma once
#include <TopoDS_Shape.hxx>

#include <string>

namespace geovm::geo::occ {

class Exchange {
 public:
  virtual ~Exchange() = default;
  // The shape of a STEP (iges false) or IGES file, in `unit` (Geometry.OCCTargetUnit;
  // "" for OCCT's default); `loaded` gets the number of entities the reader loaded. A
  // file that cannot be read is a ScriptError naming the format and the path.
  virtual TopoDS_Shape read(const std::string& path, bool iges, const std::string& unit,
                            int& loaded) = 0;
  // Writes `shape` as STEP to the file `path` (a ScriptError if OCCT cannot).
  virtual void writeStep(const TopoDS_Shape& shape, const std::string& path) = 0;
};

using NewExchangeFn = Exchange* (*)();
inline constexpr const char* kNewExchangeSymbol = "geovm_occ_new_exchange";

}  // namespace geovm::geo::occ
