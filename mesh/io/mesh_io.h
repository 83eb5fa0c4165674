// Mesh file input and output: the writers' settings (filled by stdlib from the option
// database: Mesh.Format, Mesh.MshFileVersion, Mesh.Binary, Mesh.SaveAll, ...), the
// dispatch by format number or file extension, and the readers (MSH 4.1 and 2.2, ASCII
// and binary; STL). Errors are thrown as geovm::ScriptError naming the file (and the
// line, in ASCII files). Every file is written atomically (common/atomic_file.h).
#pragma once
#include <functional>
#include <string>

#include "common/source_loc.h"
#include "mesh/mesh_data.h"

namespace geovm::mesh {

// Mesh.Format numbers.
enum class Format {
  Unknown = 0,
  Msh = 1,
  Unv = 2,
  Auto = 10,
  Vtk = 16,
  Vrml = 19,
  Mail = 21,
  Pos = 26,
  Stl = 27,
  Medit = 30,
  Bdf = 31,
  Diff = 34,
  Ir3 = 38,
  Inp = 39,
  Ply2 = 40,
  Su2 = 42,
  X3d = 46,
  Tochnog = 47,
  Neu = 49,
  Matlab = 50,
  Key = 51
};

struct WriteSettings {
  int format = 10;                     // Mesh.Format (10: from the file extension)
  double mshVersion = 4.1;             // Mesh.MshFileVersion: 4.1, 4 (MSH 4.0), 3, 2.2 (2), 1
  bool binary = false;                 // Mesh.Binary
  bool saveAll = false;                // Mesh.SaveAll / -save_all
  bool saveParametric = false;         // Mesh.SaveParametric
  double scalingFactor = 1.0;          // Mesh.ScalingFactor
  bool stlOneSolidPerSurface = false;  // Mesh.StlOneSolidPerSurface
  int bdfFieldFormat = 1;              // Mesh.BdfFieldFormat (0 free, 1 small, 2 large field)
  bool saveGroupsOfNodes = false;      // Mesh.SaveGroupsOfNodes (INP node sets)
  bool preserveNumberingMsh2 = false;  // Mesh.PreserveNumberingMsh2: MSH2 element numbers
                                       // are the element tags, not 1, 2, ... in file order
  int saveElementTagType = 1;          // Mesh.SaveElementTagType: element reference in Medit
                                       // and BDF files (1 elementary, 2 physical tag)
  std::string modelName;               // title of VTK files (default: the file's base name)
  bool partOldStyleMsh2 = true;        // Mesh.PartitionOldStyleMsh2: partitioned MSH2 files
                                       // keep the parents' tags, without part boundaries
  bool partSplitFiles = false;         // Mesh.PartitionSplitMeshFiles: name_1.msh ... (4.1)
  // The mesh as a post-processing view (.pos): which values each element carries
  // (Print.PostElementary, PostElement, PostSICN, PostSIGE, PostGamma, PostDisto).
  bool posElementary = true, posElement = false, posSICN = false, posSIGE = false, posGamma = false,
       posDisto = false;
  int x3dSurfaces = 1, x3dEdges = 0, x3dVertices = 0;  // Print.X3dSurfaces, X3dEdges, ...
};

// The format for a file name's extension (.msh, .unv, .vtk, .stl, .mesh, .bdf/.nas,
// .inp, .su2, .wrl/.vrml, .mail, .ir3, .ply2, .m, .key, .dat, .diff, .x3d, .pos), or
// Format::Unknown.
Format formatFromExtension(const std::string& path);
// The name Gmsh prints for a format ("msh", "stl", ...).
const char* formatName(Format f);

// Throws the ScriptError writeMesh would for a format it does not write (Mesh.Format,
// the extension of `path` with Mesh.Format 10), naming the formats it writes, and one
// for an MSH version other than 2.2, 4.0 and 4.1 (2 is 2.2, 4 is 4.0, as in Gmsh);
// writeMesh checks the same first.
void checkWritable(const std::string& path, const WriteSettings& settings);
// The formats writeMesh writes, for messages ("msh (MSH 4.1, 4.0 and 2.2), unv, ...").
std::string writtenFormats();

// Writes `mesh` to `path` in the format given by settings.format (or the extension if
// it is 10). When the mesh has physical groups only their elements are saved (MSH2:
// once per group), unless settings.saveAll. Throws ScriptError.
void writeMesh(const Mesh& mesh, const std::string& path, const WriteSettings& settings);

// Individual writers (same rules as writeMesh).
void writeMsh4(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeMsh3(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeMsh2(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeVtk(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeStl(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeMedit(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeInp(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeBdf(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeSu2(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeUnv(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writePly2(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeVrml(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeMail(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeIr3(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeMatlab(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeKey(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeTochnog(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeNeu(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeDiff(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writeX3d(const Mesh& mesh, const std::string& path, const WriteSettings& s);
void writePos(const Mesh& mesh, const std::string& path, const WriteSettings& s);

// Reads a mesh file into `mesh` (added to what it holds: Merge), by extension or
// content: MSH (any of 4.1, 2.2, ASCII or binary) or STL (ASCII or binary). The mesh
// becomes discrete entities with their physical groups and names.
// `info` receives the readers' progress lines as Gmsh words them ("9 entities", "12 nodes",
// "1 facets in solid 0 a"), in the order Gmsh prints them.
using ReadInfo = std::function<void(const std::string&)>;
void readMesh(Mesh& mesh, const std::string& path, const ReadInfo& info = {});
void readMsh(Mesh& mesh, const std::string& path, const ReadInfo& info = {});
void readStl(Mesh& mesh, const std::string& path, const ReadInfo& info = {});

}  // namespace geovm::mesh
