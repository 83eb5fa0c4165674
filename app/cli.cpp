// Parsing of the gmsh-compatible command line (see cli.h).
#include "app/cli.h"

#include <sys/stat.h>

#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "common/paths.h"
#include "common/suggest.h"

namespace geovm {
namespace {

struct FormatName {
  const char* name;
  int format;         // Mesh.Format
  double mshVersion;  // Mesh.MshFileVersion, 0 when the name does not set it
};

// -format names, as gmsh spells them, with Mesh.Format's numbers.
// clang-format off
constexpr FormatName kFormats[] = {
    {"auto", 10, 0},   {"msh", 1, 0},      {"msh1", 1, 1.0},   {"msh2", 1, 2.2},
    {"msh22", 1, 2.2}, {"msh3", 1, 3.0},   {"msh4", 1, 4.1},   {"msh40", 1, 4.0},
    {"msh41", 1, 4.1}, {"unv", 2, 0},      {"vtk", 16, 0},     {"wrl", 19, 0},
    {"mail", 21, 0},   {"stl", 27, 0},     {"p3d", 28, 0},     {"mesh", 30, 0},
    {"bdf", 31, 0},    {"cgns", 32, 0},    {"med", 33, 0},     {"diff", 34, 0},
    {"ir3", 38, 0},    {"inp", 39, 0},     {"ply2", 40, 0},    {"celum", 41, 0},
    {"su2", 42, 0},    {"x3d", 46, 0},     {"dat", 47, 0},     {"neu", 49, 0},
    {"m", 50, 0},      {"key", 51, 0},
};
// clang-format on

struct AlgoName {
  const char* name;
  const char* option;
  int value;
};

// -algo names and the option each one sets.
// clang-format off
constexpr AlgoName kAlgos[] = {
    {"auto", "Mesh.Algorithm", 2},      {"meshadapt", "Mesh.Algorithm", 1},
    {"del2d", "Mesh.Algorithm", 5},     {"front2d", "Mesh.Algorithm", 6},
    {"bamg", "Mesh.Algorithm", 7},      {"delquad", "Mesh.Algorithm", 8},
    {"pack", "Mesh.Algorithm", 9},      {"quadqs", "Mesh.Algorithm", 11},
    {"initial2d", "Mesh.Algorithm", 3}, {"del3d", "Mesh.Algorithm3D", 1},
    {"front3d", "Mesh.Algorithm3D", 4}, {"mmg3d", "Mesh.Algorithm3D", 7},
    {"hxt", "Mesh.Algorithm3D", 10},    {"initial3d", "Mesh.Algorithm3D", 3},
};
// clang-format on

using Args = std::vector<std::string>;
// A flag whose effect is none of Effect's kinds: a function of its own.
using Handler = bool (*)(CommandLine&, const Args&, std::string&);

// What a flag does, as data: a kind of effect and its parameters.
struct Effect {
  enum Kind {
    MeshDim,       // cl.meshDim = value
    SetBool,       // cl.*flag = true
    SetNumber,     // number option `text` = value
    NumberArg,     // number option `text` = the argument (a number)
    StringArg,     // string option `text` = the argument
    StringMember,  // cl.*string = the argument
    StringList,    // the argument appended to cl.*list
    ReadMode,      // how the next files are read (-merge, -open, -new): Read(value)
    Nothing,       // a display setting: nothing to do (geovm has no graphical interface)
    Missing,       // refused before anything runs: `text` is not implemented yet
    Custom,        // handler(cl, args, err)
  };
  Kind kind;
  const char* text = nullptr;
  double value = 0;
  bool CommandLine::*flag = nullptr;
  std::string CommandLine::*string = nullptr;
  std::vector<std::string> CommandLine::*list = nullptr;
  Handler handler = nullptr;
};

constexpr Effect meshDim(int d) { return {Effect::MeshDim, nullptr, double(d)}; }
constexpr Effect setBool(bool CommandLine::*m) { return {Effect::SetBool, nullptr, 0, m}; }
constexpr Effect setOption(const char* option, double v) { return {Effect::SetNumber, option, v}; }
constexpr Effect numberOption(const char* option) { return {Effect::NumberArg, option}; }
constexpr Effect setStringOption(const char* option) { return {Effect::StringArg, option}; }
constexpr Effect setString(std::string CommandLine::*m) {
  return {Effect::StringMember, nullptr, 0, nullptr, m};
}
constexpr Effect append(std::vector<std::string> CommandLine::*m) {
  return {Effect::StringList, nullptr, 0, nullptr, nullptr, m};
}
constexpr Effect readMode(CommandLine::Read r) { return {Effect::ReadMode, nullptr, double(r)}; }
constexpr Effect kNothing{Effect::Nothing};
constexpr Effect missing(const char* what) { return {Effect::Missing, what}; }
constexpr Effect custom(Handler h) {
  return {Effect::Custom, nullptr, 0, nullptr, nullptr, nullptr, h};
}

struct Flag {
  const char* name;
  int nargs;
  const char* argHelp;
  const char* help;
  Effect effect;
};

bool toNumber(const std::string& s, double& v) {
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return !s.empty() && end && *end == '\0';
}

// A flag's argument as a whole number from 0 to `max` (a budget: -max_steps,
// -max_memory); otherwise false with "FLAG needs a whole number of UNIT, not 'ARG'".
bool wholeNumber(const std::string& arg, double max, const char* flag, const char* unit,
                 std::string& err, uint64_t& out) {
  double v;
  if (!toNumber(arg, v) || v < 0 || v != std::floor(v) || v > max) {
    err = fmt::format("{} needs a whole number of {}, not '{}'", flag, unit, arg);
    return false;
  }
  out = uint64_t(v);
  return true;
}

// Runs a flag's effect on its arguments; false with `err` set when they are refused.
bool apply(const Effect& e, CommandLine& cl, const Args& a, std::string& err) {
  switch (e.kind) {
    case Effect::MeshDim:  // the last of -0..-3, -refine, -check wins, as gmsh's batch mode
      cl.meshDim = int(e.value);
      cl.refine = cl.check = false;
      return true;
    case Effect::SetBool: cl.*e.flag = true; return true;
    case Effect::SetNumber: cl.numberOptions.emplace_back(e.text, e.value); return true;
    case Effect::NumberArg: {
      double v;
      if (!toNumber(a[0], v)) {
        err = fmt::format("'{}' is not a number", a[0]);
        return false;
      }
      cl.numberOptions.emplace_back(e.text, v);
      return true;
    }
    case Effect::StringArg: cl.stringOptions.emplace_back(e.text, a[0]); return true;
    case Effect::StringMember: cl.*e.string = a[0]; return true;
    case Effect::StringList: (cl.*e.list).push_back(a[0]); return true;
    case Effect::ReadMode: cl.nextRead = CommandLine::Read(int(e.value)); return true;
    case Effect::Nothing: return true;
    case Effect::Missing: err = fmt::format("{} is not implemented yet", e.text); return false;
    case Effect::Custom: return e.handler(cl, a, err);
  }
  return false;
}

// -format: a mesh format (the options it sets) or a picture of the result (stdlib/print.h).
bool formatFlag(CommandLine& cl, const Args& a, std::string& err) {
  if (isPictureFormat(a[0])) {
    cl.format = a[0];
    return true;
  }
  auto opts = formatOptions(a[0]);
  if (!opts) {
    std::vector<std::string_view> names = {"png", "svg", "pdf", "eps"};
    for (const auto& f : kFormats) names.push_back(f.name);
    err = fmt::format("unknown mesh format '{}'{} (valid formats: {}, png, svg, pdf, eps)", a[0],
                      didYouMean(a[0], names), formatNames());
    return false;
  }
  cl.format = a[0];
  for (auto& o : *opts) cl.numberOptions.push_back(o);
  return true;
}

// -algo: a name of kAlgos, which sets Mesh.Algorithm or Mesh.Algorithm3D.
bool algoFlag(CommandLine& cl, const Args& a, std::string& err) {
  for (const auto& al : kAlgos)
    if (a[0] == al.name) {
      cl.numberOptions.emplace_back(al.option, al.value);
      return true;
    }
  std::string names;
  for (const auto& al : kAlgos) names += std::string(names.empty() ? "" : ", ") + al.name;
  std::vector<std::string_view> list;
  for (const auto& al : kAlgos) list.push_back(al.name);
  err =
      fmt::format("unknown mesh algorithm '{}'{} (valid: {})", a[0], didYouMean(a[0], list), names);
  return false;
}

bool verbosityFlag(CommandLine& cl, const Args& a, std::string& err) {
  double v;
  if (!toNumber(a[0], v)) {
    err = fmt::format("'{}' is not a number", a[0]);
    return false;
  }
  cl.verbosity = int(v);
  cl.numberOptions.emplace_back("General.Verbosity", v);
  return true;
}

bool setNumberFlag(CommandLine& cl, const Args& a, std::string& err) {
  double v;
  if (!toNumber(a[1], v)) {
    err = fmt::format("-setnumber {}: '{}' is not a number", a[0], a[1]);
    return false;
  }
  cl.setNumbers.emplace_back(a[0], v);
  return true;
}

bool setStringFlag(CommandLine& cl, const Args& a, std::string&) {
  cl.setStrings.emplace_back(a[0], a[1]);
  return true;
}

bool sandboxFlag(CommandLine& cl, const Args& a, std::string& err) {
  struct stat st;
  std::string dir = canonicalPath(a[0]);
  if (dir.empty() || ::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    err = fmt::format("-sandbox: '{}' is not a folder", a[0]);
    return false;
  }
  cl.sandbox = dir, cl.sandboxShown = a[0];
  return true;
}

bool maxStepsFlag(CommandLine& cl, const Args& a, std::string& err) {
  return wholeNumber(a[0], 1e18, "-max_steps", "steps", err, cl.maxSteps);
}

bool maxMemoryFlag(CommandLine& cl, const Args& a, std::string& err) {
  uint64_t mb = 0;
  if (!wholeNumber(a[0], 1e12, "-max_memory", "megabytes", err, mb)) return false;
  cl.maxMemoryMB = mb;
  return true;
}

bool refineFlag(CommandLine& cl, const Args&, std::string&) {
  cl.refine = cl.save = true;
  cl.check = false;
  cl.barycentric = false;
  cl.meshDim = -1;
  return true;
}

bool checkFlag(CommandLine& cl, const Args&, std::string&) {
  cl.check = true;
  cl.refine = false;
  cl.meshDim = -1;
  return true;
}

bool barycentricRefineFlag(CommandLine& cl, const Args& a, std::string& err) {
  refineFlag(cl, a, err);
  cl.barycentric = true;
  return true;
}

bool partFlag(CommandLine& cl, const Args& a, std::string& err) {
  double v;
  if (!toNumber(a[0], v) || v < 1 || v != std::floor(v)) {
    err = fmt::format("-part needs a number of partitions of at least 1, not '{}'", a[0]);
    return false;
  }
  cl.numberOptions.emplace_back("Mesh.NbPartitions", v);
  cl.partitions = int(v);
  return true;
}

// -part_weight KIND N: the partitioner's weight of one element kind.
bool partWeightFlag(CommandLine& cl, const Args& a, std::string& err) {
  static const std::pair<const char*, const char*> kinds[] = {
      {"tri", "Mesh.PartitionTriWeight"},       {"quad", "Mesh.PartitionQuadWeight"},
      {"tet", "Mesh.PartitionTetWeight"},       {"hex", "Mesh.PartitionHexWeight"},
      {"pri", "Mesh.PartitionPrismWeight"},     {"pyr", "Mesh.PartitionPyramidWeight"},
      {"trih", "Mesh.PartitionTrihedronWeight"}};
  double v;
  for (auto [k, o] : kinds)
    if (a[0] == k && toNumber(a[1], v)) {
      cl.numberOptions.emplace_back(o, v);
      return true;
    }
  err = fmt::format(
      "'{} {}' is not an element kind (tri, quad, tet, hex, pri, pyr, trih) and a number", a[0],
      a[1]);
  return false;
}

// -optimize_netgen: geovm's own tetrahedral optimizer, said so.
bool optimizeNetgenFlag(CommandLine& cl, const Args&, std::string&) {
  cl.numberOptions.emplace_back("Mesh.Optimize", 1);
  cl.warnings.push_back(
      "-optimize_netgen: geovm has no Netgen optimizer; its own tetrahedral optimizer "
      "(Mesh.Optimize) is used");
  return true;
}

// Every flag, in gmsh's order of its -help (the usage text lists them in this order).
// clang-format off
constexpr Flag kFlags[] = {
    {"-0", 0, "", "Output model, then exit", meshDim(0)},
    {"-1", 0, "", "Perform 1D mesh generation, then exit", meshDim(1)},
    {"-2", 0, "", "Perform 2D mesh generation, then exit", meshDim(2)},
    {"-3", 0, "", "Perform 3D mesh generation, then exit", meshDim(3)},
    {"-save", 0, "", "Save mesh, then exit", setBool(&CommandLine::save)},
    {"-o", 1, "file", "Specify output file name", setString(&CommandLine::output)},
    {"-format", 1, "string", "Select output mesh format (Mesh.Format)", custom(formatFlag)},
    {"-bin", 0, "", "Create binary files when possible (Mesh.Binary)", setOption("Mesh.Binary", 1)},
    {"-save_all", 0, "", "Save all elements (Mesh.SaveAll)", setOption("Mesh.SaveAll", 1)},
    {"-preserve_numbering_msh2", 0, "", "Preserve element numbering in MSH2 format (Mesh.PreserveNumberingMsh2)",
     setOption("Mesh.PreserveNumberingMsh2", 1)},
    {"-algo", 1, "string",
     "Select mesh algorithm: auto, meshadapt, del2d, front2d, delquad, pack, initial2d, del3d, "
     "front3d, mmg3d, hxt, initial3d (Mesh.Algorithm and Mesh.Algorithm3D)", custom(algoFlag)},
    {"-order", 1, "int", "Set mesh order (Mesh.ElementOrder)", numberOption("Mesh.ElementOrder")},
    {"-optimize", 0, "", "Optimize quality of tetrahedral elements (Mesh.Optimize)",
     setOption("Mesh.Optimize", 1)},
    {"-clscale", 1, "value", "Set mesh element size factor (Mesh.MeshSizeFactor)",
     numberOption("Mesh.MeshSizeFactor")},
    {"-clmin", 1, "value", "Set minimum mesh element size (Mesh.MeshSizeMin)",
     numberOption("Mesh.MeshSizeMin")},
    {"-clmax", 1, "value", "Set maximum mesh element size (Mesh.MeshSizeMax)",
     numberOption("Mesh.MeshSizeMax")},
    {"-clcurv", 1, "value",
     "Compute mesh element size from curvature (Mesh.MeshSizeFromCurvature)",
     numberOption("Mesh.MeshSizeFromCurvature")},
    {"-smooth", 1, "int", "Set number of mesh smoothing steps (Mesh.Smoothing)",
     numberOption("Mesh.Smoothing")},
    {"-tol", 1, "value", "Set geometrical tolerance (Geometry.Tolerance)",
     numberOption("Geometry.Tolerance")},
    {"-nt", 1, "int", "Set number of threads (General.NumThreads)",
     numberOption("General.NumThreads")},
    {"-v", 1, "int", "Set verbosity level (General.Verbosity)", custom(verbosityFlag)},
    {"-setnumber", 2, "name value", "Set constant or option number name=value", custom(setNumberFlag)},
    {"-setstring", 2, "name value", "Set constant or option string name=value", custom(setStringFlag)},
    {"-string", 1, "\"string\"", "Parse command string at startup", append(&CommandLine::strings)},
    {"-bgm", 1, "file", "Load background mesh from file", setString(&CommandLine::bgm)},
    {"-parse_and_exit", 0, "", "Parse input files, then exit", setBool(&CommandLine::exitAfterParse)},
    {"-", 0, "", "Parse input files, then exit", setBool(&CommandLine::exitAfterParse)},
    {"-check_syntax", 0, "", "Check the syntax of the input files, run nothing",
     setBool(&CommandLine::checkSyntax)},
    {"-dump_ast", 0, "", "Print the syntax tree of the input files", setBool(&CommandLine::dumpAst)},
    {"-dump_bytecode", 0, "", "Print the bytecode of the input files",
     setBool(&CommandLine::dumpBytecode)},
    {"-repl", 0, "", "Start the interactive session (after running the input files)",
     setBool(&CommandLine::repl)},
    {"-allow_system_call", 0, "", "Let scripts run SystemCall, NonBlockingSystemCall, OnelabRun",
     setBool(&CommandLine::allowSystemCall)},
    {"-sandbox", 1, "dir",
     "Confine every file a script reads or writes to dir, refuse system calls (beyond Gmsh)", custom(sandboxFlag)},
    {"-max_steps", 1, "int",
     "Stop a script after this many loop iterations and macro calls (beyond Gmsh; 0: no limit)", custom(maxStepsFlag)},
    {"-max_memory", 1, "MB",
     "Memory the run may allocate, in MB; past it, an Out of memory error (beyond Gmsh; "
     "default: the machine's memory, 0: no limit)", custom(maxMemoryFlag)},
    {"-log", 1, "filename", "Log all messages to filename", setString(&CommandLine::logFile)},
    {"-nopopup", 0, "", "Don't popup dialog windows in scripts (General.NoPopup)",
     setOption("General.NoPopup", 1)},
    {"-match", 0, "", "Match geometries and meshes", missing("Matching geometries and meshes (-match)")},
    {"-refine", 0, "", "Perform uniform mesh refinement, then exit", custom(refineFlag)},
    {"-barycentric_refine", 0, "", "Perform barycentric mesh refinement, then exit",
     custom(barycentricRefineFlag)},
    {"-reclassify", 1, "angle", "Reclassify surface mesh, then exit",
     missing("Reclassifying a surface mesh (-reclassify)")},
    {"-reparam", 1, "angle", "Reparametrize surface mesh, then exit",
     missing("Reparametrizing a surface mesh (-reparam)")},
    {"-part", 1, "int", "Partition after batch mesh generation (Mesh.NbPartitions)", custom(partFlag)},
    {"-part_weight", 2, "[tri,quad,tet,hex,pri,pyr,trih] int",
     "Weight of a triangle/quad/etc. during partitioning (Mesh.Partition[Tri,Quad,...]Weight)", custom(partWeightFlag)},
    {"-part_split", 0, "", "Save mesh partitions in separate files (Mesh.PartitionSplitMeshFiles)",
     setOption("Mesh.PartitionSplitMeshFiles", 1)},
    {"-part_topo", 0, "", "Create the partition topology (Mesh.PartitionCreateTopology)",
     setOption("Mesh.PartitionCreateTopology", 1)},
    {"-part_no_topo", 0, "", "Do not create the partition topology (Mesh.PartitionCreateTopology)",
     setOption("Mesh.PartitionCreateTopology", 0)},
    {"-part_ghosts", 0, "", "Create ghost cells (Mesh.PartitionCreateGhostCells)",
     setOption("Mesh.PartitionCreateGhostCells", 1)},
    {"-part_no_ghosts", 0, "", "Do not create ghost cells (Mesh.PartitionCreateGhostCells)",
     setOption("Mesh.PartitionCreateGhostCells", 0)},
    {"-part_physicals", 0, "", "Create physical groups for partitions (Mesh.PartitionCreatePhysicals)",
     setOption("Mesh.PartitionCreatePhysicals", 1)},
    {"-part_no_physicals", 0, "", "Do not create physical groups for partitions (Mesh.PartitionCreatePhysicals)",
     setOption("Mesh.PartitionCreatePhysicals", 0)},
    {"-part_topo_pro", 0, "", "Save the partition topology .pro file (Mesh.PartitionTopologyFile)",
     setOption("Mesh.PartitionTopologyFile", 1)},
    {"-save_parametric", 0, "", "Save nodes with their parametric coordinates (Mesh.SaveParametric)",
     setOption("Mesh.SaveParametric", 1)},
    {"-save_topology", 0, "", "Save model topology (Mesh.SaveTopology)", setOption("Mesh.SaveTopology", 1)},
    {"-optimize_netgen", 0, "", "Optimize quality of tetrahedral elements (Mesh.OptimizeNetgen: geovm's optimizer, Mesh.Optimize)", custom(optimizeNetgenFlag)},
    {"-optimize_threshold", 1, "value", "Optimize tetrahedral elements that have a quality less than a threshold (Mesh.OptimizeThreshold)",
     numberOption("Mesh.OptimizeThreshold")},
    {"-optimize_ho", 0, "", "Optimize high order meshes (Mesh.HighOrderOptimize)",
     missing("High-order mesh optimization (-optimize_ho, Mesh.HighOrderOptimize)")},
    {"-ho_min", 1, "value", "High-order optimization threshold (Mesh.HighOrderThresholdMin)",
     numberOption("Mesh.HighOrderThresholdMin")},
    {"-ho_max", 1, "value", "High-order optimization threshold (Mesh.HighOrderThresholdMax)",
     numberOption("Mesh.HighOrderThresholdMax")},
    {"-ho_nlayers", 1, "int", "High-order optimization layers (Mesh.HighOrderNumLayers)",
     numberOption("Mesh.HighOrderNumLayers")},
    {"-clextend", 1, "value", "Extend mesh element sizes from boundaries (Mesh.MeshSizeExtendFromBoundary)",
     numberOption("Mesh.MeshSizeExtendFromBoundary")},
    {"-aniso_max", 1, "value", "Set maximum anisotropy for bamg (Mesh.AnisoMax)", numberOption("Mesh.AnisoMax")},
    {"-smooth_ratio", 1, "value", "Set smoothing ratio between mesh sizes at nodes of a same edge for bamg (Mesh.SmoothRatio)",
     numberOption("Mesh.SmoothRatio")},
    {"-epslc1d", 1, "value", "Set accuracy of evaluation of mesh size field for 1D mesh (Mesh.LcIntegrationPrecision)",
     numberOption("Mesh.LcIntegrationPrecision")},
    {"-swapangle", 1, "value", "Set the threshold angle (in degrees) between two adjacent faces below which a swap is allowed (Mesh.AllowSwapAngle)",
     numberOption("Mesh.AllowSwapAngle")},
    {"-rand", 1, "value", "Set random perturbation factor (Mesh.RandomFactor)", numberOption("Mesh.RandomFactor")},
    {"-check", 0, "", "Perform various consistency checks on mesh", custom(checkFlag)},
    {"-ignore_periocity", 0, "", "Ignore periodic boundaries (Mesh.IgnorePeriodicity)",
     setOption("Mesh.IgnorePeriodicity", 1)},
    {"-link", 1, "int", "Select link mode between views (PostProcessing.Link)", numberOption("PostProcessing.Link")},
    {"-combine", 0, "", "Combine views having identical names into multi-time-step views",
     setBool(&CommandLine::combineViews)},
    {"-listen", 1, "string", "Always listen to incoming connection requests (Solver.AlwaysListen) on the given socket",
     missing("Listening to ONELAB clients (-listen)")},
    {"-minterpreter", 1, "string", "Name of Octave interpreter (Solver.OctaveInterpreter)",
     setStringOption("Solver.OctaveInterpreter")},
    {"-pyinterpreter", 1, "string", "Name of Python interpreter (Solver.PythonInterpreter)",
     setStringOption("Solver.PythonInterpreter")},
    {"-run", 0, "", "Run ONELAB solver(s)", missing("Running ONELAB solvers (-run)")},
    {"-n", 0, "", "Hide all meshes and post-processing views on startup (no display in geovm)", kNothing},
    {"-nodb", 0, "", "Disable double buffering (General.DoubleBuffer)", setOption("General.DoubleBuffer", 0)},
    {"-numsubedges", 1, "int", "Set num of subdivisions for high order element display (Mesh.NumSubEdges)",
     numberOption("Mesh.NumSubEdges")},
    {"-fontsize", 1, "int", "Specify the font size for the GUI (General.FontSize)", numberOption("General.FontSize")},
    {"-theme", 1, "string", "Specify FLTK GUI theme (General.FltkTheme)", setStringOption("General.FltkTheme")},
    {"-display", 1, "string", "Specify display (General.Display)", setStringOption("General.Display")},
    {"-camera", 0, "", "Use camera mode view (General.Camera)", setOption("General.Camera", 1)},
    {"-stereo", 0, "", "OpenGL quad-buffered stereo rendering (General.Stereo)", setOption("General.Stereo", 1)},
    {"-gamepad", 0, "", "Use gamepad controller if available (no display in geovm)", kNothing},
    {"-new", 0, "", "Create new model before merge next file", readMode(CommandLine::Read::NewModel)},
    {"-merge", 0, "", "Merge next files", readMode(CommandLine::Read::Merge)},
    {"-open", 0, "", "Open next files", readMode(CommandLine::Read::Open)},
    {"-a", 0, "", "Start in automatic mode (General.InitialModule)", setOption("General.InitialModule", 0)},
    {"-g", 0, "", "Start in geometry mode (General.InitialModule)", setOption("General.InitialModule", 1)},
    {"-m", 0, "", "Start in mesh mode (General.InitialModule)", setOption("General.InitialModule", 2)},
    {"-s", 0, "", "Start in solver mode (General.InitialModule)", setOption("General.InitialModule", 3)},
    {"-p", 0, "", "Start in post-processing mode (General.InitialModule)", setOption("General.InitialModule", 4)},
    {"-pid", 0, "", "Print process id on stdout", setBool(&CommandLine::printPid)},
    {"-watch", 1, "pattern", "Pattern of files to merge as they become available (General.WatchFilePattern)",
     missing("Watching files (-watch, needs the graphical interface's event loop)")},
    {"-bg", 1, "file", "Load background (image or PDF) file (General.BackgroundImageFileName)",
     setStringOption("General.BackgroundImageFileName")},
    {"-noenv", 0, "", "Don't modify the environment at startup (geovm never does)", kNothing},
    {"-nolocale", 0, "", "Don't modify the locale at startup (geovm never does)", kNothing},
    {"-option", 1, "file", "Parse option file at startup", append(&CommandLine::optionFiles)},
    {"-convert", 0, "files", "Convert files into latest binary formats, then exit",
     setBool(&CommandLine::convert)},
    {"-cpu", 0, "", "Report CPU times for all operations", setBool(&CommandLine::cpuNotes)},
    {"-help_options", 0, "", "Show all options", setBool(&CommandLine::showOptions)},
    {"-info", 0, "", "Show detailed version information", setBool(&CommandLine::showInfo)},
    {"-version", 0, "", "Show version number", setBool(&CommandLine::showVersion)},
    {"--version", 0, "", "Show version number", setBool(&CommandLine::showVersion)},
    {"-help", 0, "", "Show command line usage", setBool(&CommandLine::showHelp)},
    {"--help", 0, "", "Show command line usage", setBool(&CommandLine::showHelp)},
    {"-h", 0, "", "Show command line usage", setBool(&CommandLine::showHelp)},
};
// clang-format on

}  // namespace

std::optional<std::vector<std::pair<std::string, double>>> formatOptions(const std::string& name) {
  for (const auto& f : kFormats)
    if (name == f.name) {
      std::vector<std::pair<std::string, double>> v{{"Mesh.Format", f.format}};
      if (f.mshVersion > 0) v.emplace_back("Mesh.MshFileVersion", f.mshVersion);
      return v;
    }
  return std::nullopt;
}

bool isPictureFormat(const std::string& name) {
  return name == "png" || name == "svg" || name == "pdf" || name == "eps";
}

std::string formatNames() {
  std::string s;
  for (const auto& f : kFormats) s += std::string(s.empty() ? "" : ", ") + f.name;
  return s;
}

bool parseCommandLine(int argc, char** argv, CommandLine& cl, std::string& error) {
  cl.args.assign(argv, argv + argc);
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.size() < 2 || arg[0] != '-') {
      if (arg == "-") {
        cl.exitAfterParse = true;
        continue;
      }
      cl.files.push_back(arg);
      cl.fileReads.push_back(cl.nextRead);
      if (cl.nextRead == CommandLine::Read::NewModel) cl.nextRead = CommandLine::Read::Merge;
      continue;
    }
    const Flag* flag = nullptr;
    for (const auto& f : kFlags)
      if (arg == f.name) flag = &f;
    if (!flag) {  // the closest flag when it is likely a typo, else the whole list
      std::vector<std::string_view> names;
      for (const auto& f : kFlags) names.push_back(f.name);
      const std::string hint = didYouMean(arg, names);
      error = hint.empty()
                  ? fmt::format("Unknown option '{}' (valid options: {})", arg, validFlagList())
                  : fmt::format("Unknown option '{}'{}", arg, hint);
      return false;
    }
    if (i + flag->nargs >= argc) {
      error = fmt::format("Option '{}' needs {} argument{} ({})", arg, flag->nargs,
                          flag->nargs > 1 ? "s" : "", flag->argHelp);
      return false;
    }
    Args a(argv + i + 1, argv + i + 1 + flag->nargs);
    i += flag->nargs;
    std::string err;
    if (!apply(flag->effect, cl, a, err)) {
      error = fmt::format("Option '{}': {}", arg, err);
      return false;
    }
    if (cl.convert) {  // -convert: as gmsh, every argument after it is a file to convert
      cl.convertFiles.assign(argv + i + 1, argv + argc);
      return true;
    }
  }
  return true;
}

std::string validFlagList() {
  std::string s;
  for (const auto& f : kFlags) s += std::string(s.empty() ? "" : ", ") + f.name;
  return s;
}

std::string usageText() {
  std::string s =
      "geovm, a Gmsh-compatible mesh generator running .geo and .pos scripts\n"
      "Usage: geovm [options] [files]\n"
      "  .geo files are run as scripts; .msh and .pos files are merged.\n"
      "  With no file on a terminal, geovm starts an interactive session; without a\n"
      "  terminal, it reads a script from standard input.\n"
      "Options:\n";
  for (const auto& f : kFlags) {
    std::string left = std::string(f.name) + (f.nargs ? std::string(" ") + f.argHelp : "");
    s += fmt::format("  {:<22} {}\n", left, f.help);
  }
  return s;
}

}  // namespace geovm
