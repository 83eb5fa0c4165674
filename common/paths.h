// File-name helpers shared by the modules: the directory of a path and the resolution of
// a script's relative paths against the directory of the running file (as Gmsh does for
// Include, Merge, Printf > file, ListFromFile...).
#pragma once
#include <climits>
#include <cstdlib>
#include <string>

namespace geovm {

// "a/b/" for "a/b/c.geo", "" when there is no directory part.
inline std::string dirName(const std::string& path) {
  auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

// `path` relative to the directory of `currentFile` (absolute paths unchanged; a pseudo
// file such as "<string>" or "<stdin>" resolves against the working directory).
inline std::string resolvePath(const std::string& path, const std::string& currentFile) {
  if (path.empty() || path[0] == '/') return path;
  if (currentFile.empty() || currentFile[0] == '<') return path;
  return dirName(currentFile) + path;
}

// `path` made absolute with symbolic links and ".." resolved; for a file that does not
// exist yet, its nearest existing folder is resolved and the rest appended. "" if even
// the working directory cannot be resolved.
inline std::string canonicalPath(const std::string& path) {
  std::string p = path.empty() ? "." : path, rest;
  for (;;) {
    if (char* r = ::realpath(p.c_str(), nullptr)) {
      std::string out = r;
      std::free(r);
      return rest.empty() ? out : (out == "/" ? "" : out) + "/" + rest;
    }
    auto slash = p.find_last_of('/');
    std::string last = slash == std::string::npos ? p : p.substr(slash + 1);
    if (last == ".." || last == ".") return "";  // under a missing folder: cannot be placed
    rest = rest.empty() ? last : last + "/" + rest;
    if (slash == std::string::npos)
      p = ".";
    else
      p = slash == 0 ? "/" : p.substr(0, slash);
  }
}

// Whether `path` (resolved as canonicalPath does) lies inside folder `root` (canonical).
inline bool insideFolder(const std::string& path, const std::string& root) {
  std::string c = canonicalPath(path);
  if (c.empty()) return false;
  if (root == "/") return true;
  return c == root ||
         (c.size() > root.size() && c.compare(0, root.size(), root) == 0 && c[root.size()] == '/');
}

// The extension of a file name, with its dot, lower-cased (".geo"), "" if none.
inline std::string extensionOf(const std::string& path) {
  auto slash = path.find_last_of('/');
  auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot);
  for (auto& c : e) c = char(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return e;
}

// The file name of a path without its directory and its last extension ("c" for
// "a/b/c.geo"), as Gmsh names a model after its file.
inline std::string stemOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto dot = name.find_last_of('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

}  // namespace geovm
