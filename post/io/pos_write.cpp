// Writers of list-based views (see pos_write.h), laid out as Gmsh 4.8.4 writes them.
#include "post/io/pos_write.h"

#include <fmt/format.h>

#include <cmath>
#include <cstring>

#include "common/atomic_file.h"

namespace geovm::post {

namespace {

void elementsText(std::string& out, const ListData& d) {
  for (int list = 0; list < kNumLists; ++list) {
    const ElementList& l = d.lists[list];
    std::string name = listName(list) + (l.order2 ? "2" : "");
    for (size_t e = 0; e < l.count; ++e) {
      const double* x = l.data.data() + e * l.stride;
      int nn = l.nodes;
      out += name;
      out += '(';
      for (int j = 0; j < nn; ++j) {
        if (j) out += ',';
        fmt::format_to(std::back_inserter(out), "{:.16g},{:.16g},{:.16g}", x[j], x[nn + j],
                       x[2 * nn + j]);
      }
      out += "){";
      for (int j = 3 * nn; j < l.stride; ++j) {
        if (j > 3 * nn) out += ',';
        fmt::format_to(std::back_inserter(out), "{:.16g}", x[j]);
      }
      out += "};\n";
    }
  }
}

void textsText(std::string& out, const TextList& t, int dim) {
  size_t nb = size_t(dim + 2);
  for (size_t i = 0; i < t.count; ++i) {
    const double* d = t.data.data() + i * nb;
    if (dim == 2)
      fmt::format_to(std::back_inserter(out), "T2({:g},{:g},{:g}){{", d[0], d[1], d[2]);
    else
      fmt::format_to(std::back_inserter(out), "T3({:g},{:g},{:g},{:g}){{", d[0], d[1], d[2], d[3]);
    size_t beg = size_t(d[nb - 1]);
    size_t end = i + 1 < t.count ? size_t(t.data[(i + 1) * nb + nb - 1]) : t.chars.size();
    for (size_t p = beg; p < end;) {
      const char* s = t.chars.data() + p;
      if (p > beg) out += ',';
      fmt::format_to(std::back_inserter(out), "\"{}\"", s);
      p += std::strlen(s) + 1;
    }
    out += "};\n";
  }
}

// The $View section of the 1.3 format: the name (blanks as '^'), the counts, then every
// list (binary: raw doubles after the integer 1 that tells the byte order).
std::string format13(const ListData& d, bool binary) {
  std::string out;
  std::string name = d.name.empty() ? "noname" : d.name;
  for (char& c : name)
    if (c == ' ') c = '^';
  fmt::format_to(std::back_inserter(out), "$View /* {} */\n{} {}", d.name, name, d.time.size());
  for (const ElementList& l : d.lists) fmt::format_to(std::back_inserter(out), " {}", l.count);
  fmt::format_to(std::back_inserter(out), " {} {} {} {}\n", d.text2d.count, d.text2d.chars.size(),
                 d.text3d.count, d.text3d.chars.size());
  auto doubles = [&](const std::vector<double>& v) {
    if (binary)
      out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
    else
      for (double x : v) fmt::format_to(std::back_inserter(out), " {:.16g}", x);
  };
  if (binary) {
    int one = 1;
    out.append(reinterpret_cast<const char*>(&one), sizeof one);
  }
  doubles(d.time);
  for (const ElementList& l : d.lists) doubles(l.data);
  doubles(d.text2d.data);
  out.append(d.text2d.chars.begin(), d.text2d.chars.end());
  doubles(d.text3d.data);
  out.append(d.text3d.chars.begin(), d.text3d.chars.end());
  out += "\n$EndView\n";
  return out;
}

}  // namespace

std::string parsedText(const ListData& d) {
  std::string out = fmt::format("View \"{}\" {{\n", d.name);
  if (d.time.size() > 1) {  // as Gmsh: a single time is not written
    out += "TIME{";
    for (size_t i = 0; i < d.time.size(); ++i)
      fmt::format_to(std::back_inserter(out), "{}{:.16g}", i ? "," : "", d.time[i]);
    out += "};\n";
  }
  elementsText(out, d);
  textsText(out, d.text2d, 2);
  textsText(out, d.text3d, 3);
  out += "};\n";
  return out;
}

std::string writePos(const ListData& d, const std::string& path, PosFormat format, bool append) {
  if (!d.interpolation.empty())
    return "Cannot write a view with an interpolation scheme in the POS format: use the MSH format";
  std::string text;
  if (format == PosFormat::Parsed) {
    text = parsedText(d);
  } else {
    bool binary = format == PosFormat::Binary13;
    if (!append)
      text = fmt::format("$PostFormat /* Gmsh 1.3, {} */\n1.3 {} {}\n$EndPostFormat\n",
                         binary ? "binary" : "ascii", binary ? 1 : 0, sizeof(double));
    text += format13(d, binary);
  }
  return writeFileAtomically(path, text, append);
}

std::string writeStl(const ListData& data, const std::string& path) {
  if (!data.lists[3 * kTriangle].count && !data.lists[3 * kTriangle + 1].count &&
      !data.lists[3 * kTriangle + 2].count && !data.lists[3 * kQuadrangle].count &&
      !data.lists[3 * kQuadrangle + 1].count && !data.lists[3 * kQuadrangle + 2].count)
    return "No surface elements to save";
  std::string out = "solid Created by Gmsh\n";
  auto facet = [&](const double* p, int nn, const int(&k)[3], const double n[3]) {
    out += fmt::format("facet normal {:g} {:g} {:g}\n  outer loop\n", n[0], n[1], n[2]);
    for (int i : k)
      out += fmt::format("    vertex {:g} {:g} {:g}\n", p[i], p[nn + i], p[2 * nn + i]);
    out += "  endloop\nendfacet\n";
  };
  for (int list = 3 * kTriangle; list < 3 * kTetrahedron; ++list) {
    const ElementList& l = data.lists[list];
    for (size_t e = 0; e < l.count; ++e) {
      const double* p = l.data.data() + e * size_t(l.stride);
      int nn = l.nodes;
      if (nn != 3 && nn != 4) continue;
      double t1[3], t2[3], n[3];
      for (int k = 0; k < 3; ++k)
        t1[k] = p[k * nn + 1] - p[k * nn], t2[k] = p[k * nn + 2] - p[k * nn];
      n[0] = t1[1] * t2[2] - t1[2] * t2[1];
      n[1] = t1[2] * t2[0] - t1[0] * t2[2];
      n[2] = t1[0] * t2[1] - t1[1] * t2[0];
      double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (len > 0)
        for (double& c : n) c /= len;
      facet(p, nn, {0, 1, 2}, n);
      if (nn == 4) facet(p, nn, {0, 2, 3}, n);
    }
  }
  out += "endsolid Created by Gmsh\n";
  return writeFileAtomically(path, out, false);
}

std::string writeTxt(const ListData& data, const std::string& path) {
  std::string out;
  for (int step = 0; step < data.numTimeSteps; ++step) {
    size_t ele = 0;
    for (int list = 0; list < kNumLists; ++list) {
      const ElementList& l = data.lists[list];
      int nc = listComponents(list), nn = l.nodes;
      for (size_t e = 0; e < l.count; ++e, ++ele) {
        const double* p = l.data.data() + e * size_t(l.stride);
        for (int n = 0; n < nn; ++n) {
          out += fmt::format("{} {:.16g} 0 {} {:.16g} {:.16g} {:.16g} ", step,
                             data.time[size_t(step)], ele, p[n], p[nn + n], p[2 * nn + n]);
          const double* v = p + 3 * nn + (size_t(step) * size_t(nn) + size_t(n)) * size_t(nc);
          for (int c = 0; c < nc; ++c) out += fmt::format("{:.16g} ", v[c]);
        }
        out += "\n";
      }
    }
  }
  return writeFileAtomically(path, out, false);
}

}  // namespace geovm::post
