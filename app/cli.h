// The geovm command line, compatible with gmsh's: one table of flags (name, number
// of arguments, help text) drives parsing, -help and the "valid flags" message.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace geovm {

// What the command line asks for, before anything runs.
struct CommandLine {
  std::vector<std::string> args;   // the whole command line (for the "Running" line)
  std::vector<std::string> files;  // scripts and data files, in order
  // Per file, how it is read: merged into the model (-merge, the default), opened (the
  // model cleared first: -open), or merged into a new model (-new before it).
  enum class Read { Merge, Open, NewModel };
  std::vector<Read> fileReads;
  Read nextRead = Read::Merge;  // while parsing: how the next file is read
  bool refine = false;          // -refine: RefineMesh, then the output
  bool barycentric = false;     // -barycentric_refine: refine by barycentres
  bool check = false;           // -check: mesh checks and the variables, no output
  // -convert: the files after it (all arguments, as gmsh) converted, then exit.
  bool convert = false;
  std::vector<std::string> convertFiles;
  bool combineViews = false;             // -combine: views of one name as time steps
  bool printPid = false;                 // -pid
  bool cpuNotes = false;                 // -cpu: Info lines end with times and memory
  bool showOptions = false;              // -help_options
  std::vector<std::string> optionFiles;  // -option FILE, parsed before the other inputs
  std::vector<std::string> warnings;     // flags mapped to what geovm has, said so
  // String options set through dedicated flags (-theme, -display...): (option, value).
  std::vector<std::pair<std::string, std::string>> stringOptions;
  int meshDim = -1;                  // -0 .. -3; -1: no batch meshing
  bool exitAfterParse = false;       // -parse_and_exit, -
  bool save = false;                 // -save
  int partitions = 0;                // -part N: partition after batch meshing (N > 1, as gmsh)
  std::string output;                // -o
  std::string format;                // -format (validated name)
  std::string logFile;               // -log
  std::vector<std::string> strings;  // -string "CODE", in order
  std::string bgm;  // -bgm FILE: a view merged after the files, the background mesh
  // -setnumber / -setstring, in order: (name, value), number values kept as text.
  std::vector<std::pair<std::string, double>> setNumbers;
  std::vector<std::pair<std::string, std::string>> setStrings;
  // Options set through dedicated flags (-clscale, -bin, -v...), in order: (option, value).
  std::vector<std::pair<std::string, double>> numberOptions;
  std::optional<int> verbosity;  // -v
  bool showVersion = false, showInfo = false, showHelp = false;
  bool checkSyntax = false, dumpAst = false, dumpBytecode = false;
  bool repl = false;             // -repl
  bool allowSystemCall = false;  // -allow_system_call
  // -sandbox DIR: scripts' files confined to DIR (canonical; as given, for messages).
  std::string sandbox, sandboxShown;
  uint64_t maxSteps = 0;  // -max_steps N: loop iterations and macro calls (0: no limit)
  // -max_memory MB: the private memory the process may allocate (0: no limit; unset:
  // the machine's physical memory).
  std::optional<uint64_t> maxMemoryMB;
};

// Parses argv. On error, returns false with a message in `error` (the caller
// prints it with the list of valid flags).
bool parseCommandLine(int argc, char** argv, CommandLine& cl, std::string& error);

// The usage text printed by -help.
std::string usageText();
// The valid flags, comma-separated, for the unknown-flag error.
std::string validFlagList();

// The option assignments a -format NAME stands for (Mesh.Format, and
// Mesh.MshFileVersion for the msh variants); nullopt for an unknown name.
std::optional<std::vector<std::pair<std::string, double>>> formatOptions(const std::string& name);
std::string formatNames();
// -format png, svg, pdf, eps: a picture instead of a mesh file.
bool isPictureFormat(const std::string& name);

}  // namespace geovm
