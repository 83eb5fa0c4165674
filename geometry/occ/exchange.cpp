// The module libgeovm_occ_io.so (exchange.h): OCCT's STEP and IGES readers and STEP writer
// behind geo::occ::Exchange, for query.cpp's imports and exports.
#include "geometry/occ/exchange.h"

#include <fmt/format.h>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Reader.hxx>
#include <Interface_InterfaceModel.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Reader.hxx>
#include <STEPControl_Writer.hxx>

#include "common/source_loc.h"

namespace geovm::geo::occ {

namespace {

template <class Reader>
TopoDS_Shape readWith(Reader& r, const std::string& path, const char* format) {
  // OCCT's readers print their diagnostics on standard output, where a script's Printf
  // output goes: a failed read is reported by the error below instead.
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  if (r.ReadFile(path.c_str()) != IFSelect_RetDone)
    throw ScriptError(fmt::format("Merge: could not read {} file '{}'", format, path));
  r.NbRootsForTransfer();
  r.TransferRoots();
  return r.OneShape();
}

class ExchangeImpl final : public Exchange {
 public:
  TopoDS_Shape read(const std::string& path, bool iges, const std::string& unit,
                    int& loaded) override {
    if (!iges) {
      STEPControl_Reader reader;  // first: it registers the unit parameter (set after it)
      if (!unit.empty()) Interface_Static::SetCVal("xstep.cascade.unit", unit.c_str());
      TopoDS_Shape s = readWith(reader, path, "STEP");
      loaded = reader.Model()->NbEntities();
      return s;
    }
    if (!unit.empty()) Interface_Static::SetCVal("xstep.cascade.unit", unit.c_str());
    IGESControl_Reader reader;
    TopoDS_Shape s = readWith(reader, path, "IGES");
    loaded = reader.Model()->NbEntities();
    return s;
  }

  void writeStep(const TopoDS_Shape& shape, const std::string& path) override {
    STEPControl_Writer w;
    if (w.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone ||
        w.Write(path.c_str()) != IFSelect_RetDone)
      throw ScriptError(fmt::format("Save: OpenCASCADE could not write '{}'", path));
  }
};

}  // namespace

}  // namespace geovm::geo::occ

// The module's entry point (exchange.h): the kernel's module finds it with dlsym.
extern "C" __attribute__((visibility("default"))) geovm::geo::occ::Exchange*
geovm_occ_new_exchange() {
  return new geovm::geo::occ::ExchangeImpl();
}
