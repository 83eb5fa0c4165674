// A stopwatch for Gmsh's timing notes: wall-clock time and the process's CPU time since
// it was started, written as Gmsh writes them ("Wall 0.0586711s, CPU 0.013199s").
#pragma once
#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <string>

namespace geovm {

class Stopwatch {
 public:
  Stopwatch() : wall_(std::chrono::steady_clock::now()), cpu_(std::clock()) {}
  double wall() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_).count();
  }
  double cpu() const { return double(std::clock() - cpu_) / CLOCKS_PER_SEC; }
  std::string note() const { return fmt::format("Wall {:g}s, CPU {:g}s", wall(), cpu()); }

 private:
  std::chrono::steady_clock::time_point wall_;
  std::clock_t cpu_;
};

// The local time as Gmsh prints it in "Started on" / "Stopped on" ("Thu Dec 24 22:21:06 2026").
inline std::string gmshDate() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::tm tm{};
  localtime_r(&t, &tm);
  std::strftime(buf, sizeof buf, "%a %b %e %H:%M:%S %Y", &tm);
  return buf;
}

}  // namespace geovm
