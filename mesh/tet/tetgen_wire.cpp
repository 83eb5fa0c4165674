// The frames and packed arrays exchanged with a TetGen child (see tetgen_wire.h).
#define TETLIBRARY
#include "mesh/tet/tetgen_wire.h"

#include <tetgen.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <exception>

#include "common/source_loc.h"

namespace geovm::mesh::tetwire {
namespace {

// Appends the raw bytes of n values of T.
template <class T>
void put(std::vector<char>& b, const T* v, size_t n) {
  if (!n) return;
  // resize + memcpy, not insert(): GCC 12 reports a bogus overflow for the inlined insert.
  const size_t at = b.size();
  b.resize(at + n * sizeof(T));
  std::memcpy(b.data() + at, v, n * sizeof(T));
}

template <class T>
void putOne(std::vector<char>& b, T v) {
  put(b, &v, 1);
}

// Reads n values of T at `pos` into a new[] array (TetGen's tetgenio frees with delete[]).
template <class T>
T* take(const std::vector<char>& b, size_t& pos, size_t n) {
  if (pos + n * sizeof(T) > b.size())
    throw ScriptError("internal error: truncated TetGen data from or to its child process");
  T* a = new T[std::max<size_t>(n, 1)];
  if (n) std::memcpy(a, b.data() + pos, n * sizeof(T));
  pos += n * sizeof(T);
  return a;
}

template <class T>
T takeOne(const std::vector<char>& b, size_t& pos) {
  T* a = take<T>(b, pos, 1);
  const T v = *a;
  delete[] a;
  return v;
}

// A count read back, refused when negative (the bytes are not what was packed).
int takeCount(const std::vector<char>& b, size_t& pos) {
  const int n = takeOne<int>(b, pos);
  if (n < 0) throw ScriptError("internal error: bad TetGen data from or to its child process");
  return n;
}

}  // namespace

bool writeAll(int fd, const void* p, size_t n) {
  const char* c = static_cast<const char*>(p);
  while (n) {
    const ssize_t w = ::write(fd, c, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    c += w, n -= size_t(w);
  }
  return true;
}

bool readExact(int fd, void* p, size_t n) {
  char* c = static_cast<char*>(p);
  while (n) {
    const ssize_t r = ::read(fd, c, n);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    c += r, n -= size_t(r);
  }
  return true;
}

void readAll(int fd, std::vector<char>& out) {
  char buf[1 << 16];
  for (;;) {
    const ssize_t r = ::read(fd, buf, sizeof buf);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    out.insert(out.end(), buf, buf + r);
  }
}

bool runAndSendFrame(int fd, const std::function<std::vector<char>()>& work) {
  FrameHeader h{0, 0, 0};  // ChildOutcome::Ok
  std::vector<char> bytes;
  try {
    bytes = work();
  } catch (int code) {
    h.kind = 2, h.code = code;  // ChildOutcome::ThrewInt
  } catch (const std::exception& e) {
    h.kind = 1;  // ChildOutcome::Threw
    bytes.assign(e.what(), e.what() + std::strlen(e.what()));
  } catch (...) {
    h.kind = 1;
    const char* what = "unknown exception";
    bytes.assign(what, what + std::strlen(what));
  }
  if (h.kind == 2) bytes.clear();
  h.size = bytes.size();
  return writeAll(fd, &h, sizeof h) && writeAll(fd, bytes.data(), bytes.size());
}

std::vector<char> packInput(const std::string& switches, const tetgenio& in) {
  std::vector<char> b;
  putOne(b, int(switches.size()));
  put(b, switches.data(), switches.size());
  const int mtrs = in.pointmtrlist ? in.numberofpointmtrs : 0;
  putOne(b, in.firstnumber);
  putOne(b, in.numberofpoints);
  putOne(b, mtrs);
  put(b, in.pointlist, 3 * size_t(in.numberofpoints));
  put(b, in.pointmtrlist, size_t(in.numberofpoints) * size_t(mtrs));
  putOne(b, in.numberoffacets);
  for (int f = 0; f < in.numberoffacets; ++f) {
    const tetgenio::facet& fc = in.facetlist[f];
    putOne(b, fc.numberofpolygons);
    for (int p = 0; p < fc.numberofpolygons; ++p) {
      putOne(b, fc.polygonlist[p].numberofvertices);
      put(b, fc.polygonlist[p].vertexlist, size_t(fc.polygonlist[p].numberofvertices));
    }
    const int holes = fc.holelist ? fc.numberofholes : 0;
    putOne(b, holes);
    put(b, fc.holelist, 3 * size_t(holes));
  }
  putOne(b, in.facetmarkerlist ? 1 : 0);
  put(b, in.facetmarkerlist, in.facetmarkerlist ? size_t(in.numberoffacets) : 0);
  const int holes = in.holelist ? in.numberofholes : 0;
  putOne(b, holes);
  put(b, in.holelist, 3 * size_t(holes));
  const int regions = in.regionlist ? in.numberofregions : 0;
  putOne(b, regions);
  put(b, in.regionlist, 5 * size_t(regions));
  return b;
}

void unpackInput(const std::vector<char>& b, std::string& switches, tetgenio& in) {
  size_t pos = 0;
  const int len = takeCount(b, pos);
  char* sw = take<char>(b, pos, size_t(len));
  switches.assign(sw, size_t(len));
  delete[] sw;
  in.firstnumber = takeOne<int>(b, pos);
  in.numberofpoints = takeCount(b, pos);
  const int mtrs = takeCount(b, pos);
  in.pointlist = take<REAL>(b, pos, 3 * size_t(in.numberofpoints));
  if (mtrs) {
    in.numberofpointmtrs = mtrs;
    in.pointmtrlist = take<REAL>(b, pos, size_t(in.numberofpoints) * size_t(mtrs));
  }
  in.numberoffacets = takeCount(b, pos);
  // Every facet and polygon is empty before any is read: tetgenio's destructor frees
  // them all when the bytes end early.
  in.facetlist = new tetgenio::facet[std::max(in.numberoffacets, 1)];
  for (int f = 0; f < in.numberoffacets; ++f) tetgenio::init(&in.facetlist[f]);
  for (int f = 0; f < in.numberoffacets; ++f) {
    tetgenio::facet& fc = in.facetlist[f];
    const int polygons = takeCount(b, pos);
    fc.polygonlist = new tetgenio::polygon[std::max(polygons, 1)];
    for (int p = 0; p < polygons; ++p) tetgenio::init(&fc.polygonlist[p]);
    fc.numberofpolygons = polygons;
    for (int p = 0; p < fc.numberofpolygons; ++p) {
      tetgenio::polygon& pg = fc.polygonlist[p];
      pg.numberofvertices = takeCount(b, pos);
      pg.vertexlist = take<int>(b, pos, size_t(pg.numberofvertices));
    }
    fc.numberofholes = takeCount(b, pos);
    if (fc.numberofholes) fc.holelist = take<REAL>(b, pos, 3 * size_t(fc.numberofholes));
  }
  if (takeCount(b, pos)) in.facetmarkerlist = take<int>(b, pos, size_t(in.numberoffacets));
  in.numberofholes = takeCount(b, pos);
  if (in.numberofholes) in.holelist = take<REAL>(b, pos, 3 * size_t(in.numberofholes));
  in.numberofregions = takeCount(b, pos);
  if (in.numberofregions) in.regionlist = take<REAL>(b, pos, 5 * size_t(in.numberofregions));
}

std::vector<char> packOutput(const tetgenio& out) {
  std::vector<char> b;
  const int counts[5] = {out.numberofpoints, out.pointmtrlist ? out.numberofpointmtrs : 0,
                         out.numberoftetrahedra, out.numberofcorners, out.neighborlist ? 1 : 0};
  put(b, counts, 5);
  put(b, out.pointlist, 3 * size_t(counts[0]));
  put(b, out.pointmtrlist, size_t(counts[0]) * size_t(counts[1]));
  put(b, out.tetrahedronlist, size_t(counts[2]) * size_t(counts[3]));
  put(b, out.neighborlist, counts[4] ? 4 * size_t(counts[2]) : 0);
  return b;
}

void unpackOutput(const std::vector<char>& b, tetgenio& out) {
  size_t pos = 0;
  int counts[5];
  for (int& c : counts) c = takeCount(b, pos);
  out.numberofpoints = counts[0];
  out.pointlist = take<REAL>(b, pos, 3 * size_t(counts[0]));
  out.numberofpointmtrs = counts[1];
  if (counts[1]) out.pointmtrlist = take<REAL>(b, pos, size_t(counts[0]) * size_t(counts[1]));
  out.numberoftetrahedra = counts[2];
  out.numberofcorners = counts[3];
  out.tetrahedronlist = take<int>(b, pos, size_t(counts[2]) * size_t(counts[3]));
  if (counts[4]) out.neighborlist = take<int>(b, pos, 4 * size_t(counts[2]));
}

}  // namespace geovm::mesh::tetwire
