// The fuzz targets' files: libFuzzer hands bytes, the readers map files. The input (or
// an empty file at a target's output path) is written to /tmp under a name unique to
// the process, and removed when done.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace geovm::fuzz {

class TempInput {
 public:
  // `prefix` names the target, `ext` the file kind the readers go by (".msh", ".pos").
  TempInput(const char* prefix, const char* ext, const uint8_t* data, size_t size)
      : path_("/tmp/" + std::string(prefix) + std::to_string(::getpid()) + ext) {
    if (std::FILE* f = std::fopen(path_.c_str(), "wb")) {
      if (size)
        ok_ = std::fwrite(data, 1, size, f) == size;
      else
        ok_ = true;
      ok_ = std::fclose(f) == 0 && ok_;
    }
  }
  ~TempInput() { std::remove(path_.c_str()); }
  TempInput(const TempInput&) = delete;
  TempInput& operator=(const TempInput&) = delete;
  const std::string& path() const { return path_; }
  bool ok() const { return ok_; }

 private:
  std::string path_;
  bool ok_ = false;
};

}  // namespace geovm::fuzz
