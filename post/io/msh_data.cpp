// Reading MSH post-processing sections (see msh_data.h). As Gmsh, the file is scanned
// line by line for section lines: the mesh sections between them are skipped, and a
// data section's header (string, real and integer tags) is text even in binary files.
#include "post/io/msh_data.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>

#include "post/io/data_cursor.h"

namespace geovm::post {

namespace {

std::string quoted(std::string_view l) {
  size_t b = l.find('"');
  if (b == std::string_view::npos) return "";
  size_t e = l.find('"', b + 1);
  return std::string(l.substr(b + 1, e == std::string_view::npos ? e : e - b - 1));
}

void readScheme(DataCursor& r, MshData& out) {
  auto& scheme = out.schemes[quoted(r.line())];
  scheme.clear();
  int types = r.number<int>("the number of element types");
  for (int i = 0; i < types; ++i) {
    int type = r.number<int>("an element family");
    int nm = r.number<int>("the number of matrices");
    std::vector<ListData::Matrix>& ms = scheme[type];
    for (int j = 0; j < nm; ++j) {
      ListData::Matrix m;
      m.rows = r.number<int>("the number of rows");
      m.cols = r.number<int>("the number of columns");
      if (m.rows < 0 || m.cols < 0) r.fail("negative matrix size");
      m.v.resize(size_t(m.rows) * size_t(m.cols));
      for (double& x : m.v) x = r.number<double>("a matrix entry");
      ms.push_back(std::move(m));
    }
  }
}

void readBlock(DataCursor& r, ModelKind kind, MshData& out) {
  MshDataBlock b;
  b.kind = kind;
  int n = r.lineNumber<int>("the number of string tags");
  for (int i = 0; i < n; ++i) {
    std::string_view l = r.line();
    if (i == 0) b.name = quoted(l);
    if (i == 1) b.schemeName = quoted(l);
  }
  n = r.lineNumber<int>("the number of real tags");
  for (int i = 0; i < n; ++i) {
    if (i == 0)
      b.step.time = r.lineNumber<double>("the time value");
    else
      r.line();
  }
  n = r.lineNumber<int>("the number of integer tags");
  long records = 0;
  for (int i = 0; i < n; ++i) {
    if (i == 0)
      b.stepIndex = r.lineNumber<int>("the time step index");
    else if (i == 1)
      b.step.numComp = r.lineNumber<int>("the number of components");
    else if (i == 2)
      records = r.lineNumber<long>("the number of records");
    else if (i == 3)
      b.partition = r.lineNumber<int>("the partition");
    else
      r.line();
  }
  if (b.stepIndex < 0 || b.step.numComp < 1 || records < 0)
    r.fail(fmt::format("wrong data header (step {}, {} components, {} records)", b.stepIndex,
                       b.step.numComp, records));
  if (records == 0) return;  // Gmsh creates no view for an empty section
  size_t each = size_t(b.step.numComp) * (r.binary_ ? 8 : 2);
  if (size_t(records) > r.left() / each)
    r.fail(fmt::format("{} records do not fit in the file", records));
  b.step.tags.reserve(size_t(records));
  b.step.values.reserve(size_t(records) * size_t(b.step.numComp));
  for (long i = 0; i < records; ++i) {
    int tag = r.number<int>("a tag (an integer)");
    if (tag < 0) r.fail(fmt::format("negative tag {}", tag));
    int mult = 1;
    if (kind == ModelKind::ElementNodeData) {
      mult = r.number<int>("the number of nodes per element");
      if (mult < 1 || mult > 1000)
        r.fail(fmt::format("wrong number of nodes per element {}", mult));
    }
    double* v = b.step.addRecord(mesh::Tag(tag), mult);
    r.readDoubles(v, size_t(mult) * size_t(b.step.numComp));
    b.step.noteLastRecord();
  }
  out.blocks.push_back(std::move(b));
}

// The kind of data section a section line opens, or -1 (Gmsh compares prefixes).
int sectionKind(std::string_view l) {
  if (l.substr(0, 9) == "$NodeData") return int(ModelKind::NodeData);
  if (l.substr(0, 12) == "$ElementData") return int(ModelKind::ElementData);
  if (l.substr(0, 16) == "$ElementNodeData") return int(ModelKind::ElementNodeData);
  return -1;
}

}  // namespace

bool hasMshData(std::string_view text) {
  for (size_t p = 0; p < text.size();) {
    if (text[p] == '$' && sectionKind(text.substr(p, 16)) >= 0) return true;
    size_t e = text.find('\n', p);
    if (e == std::string_view::npos) break;
    p = e + 1;
  }
  return false;
}

MshData readMshData(const std::string& path, std::string_view text) {
  MshData out;
  DataCursor r(path, text);
  while (!r.atEnd()) {
    std::string_view l = r.line();
    if (l.empty() || l[0] != '$') continue;
    if (l.substr(0, 11) == "$MeshFormat") {
      std::string_view f = r.line();
      double version = 0;
      int type = 0;
      if (std::sscanf(std::string(f).c_str(), "%lf %d", &version, &type) != 2)
        r.fail("expected the MSH version and file type");
      r.binary_ = false;
      if (type == 1) {
        r.binary_ = true;
        if (r.number<int>("the endianness mark") != 1)
          r.fail("byte-swapped binary MSH files are not supported");
      }
      r.binary_ = type == 1;
    } else if (l.substr(0, 20) == "$InterpolationScheme") {
      bool b = r.binary_;
      r.binary_ = false;
      readScheme(r, out);
      r.binary_ = b;
    } else if (int k = sectionKind(l); k >= 0) {
      readBlock(r, ModelKind(k), out);
    }
  }
  return out;
}

}  // namespace geovm::post

namespace geovm::post {

namespace {

template <class T>
void putBinary(std::string& out, const T* v, size_t n) {
  out.append(reinterpret_cast<const char*>(v), n * sizeof(T));
}

void schemeText(std::string& out, const ModelData& d) {
  out += "$InterpolationScheme\n\"" + d.schemeName + "\"\n";
  out += fmt::format("{}\n", d.scheme.size());
  for (const auto& [family, ms] : d.scheme) {
    out += fmt::format("{}\n{}\n", family, ms.size());
    for (const ListData::Matrix& m : ms) {
      out += fmt::format("{} {}\n", m.rows, m.cols);
      for (int i = 0; i < m.rows; ++i) {
        for (int j = 0; j < m.cols; ++j)
          out += fmt::format("{:.16g} ", m.v[size_t(i) * size_t(m.cols) + size_t(j)]);
        out += "\n";
      }
    }
  }
  out += "$EndInterpolationScheme\n";
}

}  // namespace

std::string mshDataText(const ModelData& d, bool binary) {
  static const char* const kSection[] = {"NodeData", "ElementData", "ElementNodeData"};
  const char* sec = kSection[int(d.kind)];
  std::string out;
  if (!d.scheme.empty()) schemeText(out, d);
  for (size_t s = 0; s < d.steps.size(); ++s) {
    const ModelStep& st = d.steps[s];
    if (!st.size()) continue;
    // Records in increasing tag order, the last of equal tags (as Gmsh's tag index).
    std::vector<size_t> order(st.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return st.tags[a] < st.tags[b]; });
    std::vector<size_t> keep;
    for (size_t k = 0; k < order.size(); ++k)
      if (k + 1 == order.size() || st.tags[order[k + 1]] != st.tags[order[k]])
        keep.push_back(order[k]);
    out += fmt::format("${}\n", sec);
    if (d.scheme.empty() || d.kind == ModelKind::NodeData)
      out += fmt::format("1\n\"{}\"\n", d.name);
    else
      out += fmt::format("2\n\"{}\"\n\"{}\"\n", d.name, d.schemeName);
    out += fmt::format("1\n{:.16g}\n3\n{}\n{}\n{}\n", st.time, s, st.numComp, keep.size());
    for (size_t i : keep) {
      int tag = int(st.tags[i]);
      int mult = st.mult.empty() ? 1 : st.mult[i];
      const double* v =
          st.values.data() + (st.start.empty() ? i * size_t(st.numComp) : st.start[i]);
      size_t n = size_t(mult) * size_t(st.numComp);
      if (binary) {
        putBinary(out, &tag, 1);
        if (d.kind == ModelKind::ElementNodeData) putBinary(out, &mult, 1);
        putBinary(out, v, n);
      } else {
        out += std::to_string(tag);
        if (d.kind == ModelKind::ElementNodeData) out += " " + std::to_string(mult);
        for (size_t k = 0; k < n; ++k) out += fmt::format(" {:.16g}", v[k]);
        out += "\n";
      }
    }
    if (binary) out += "\n";
    out += fmt::format("$End{}\n", sec);
  }
  return out;
}

}  // namespace geovm::post
