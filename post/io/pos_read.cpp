// Reading POS 1.x files (see pos_read.h). A $View section is a header line (name with
// '^' for blanks, number of steps, element counts per list, text counts), then the
// time values, every list's doubles in list order (SP ... TY, then the second-order
// lists in 1.4), the 2D and the 3D text: the layout ListData keeps, so the doubles go
// straight into its arrays.
#include "post/io/pos_read.h"

#include <fmt/format.h>

#include <algorithm>

#include "post/io/data_cursor.h"

namespace geovm::post {

namespace {

// Appends `n` doubles to `out` (checking first that they can fit in the rest of the file).
void appendDoubles(DataCursor& r, std::vector<double>& out, size_t n) {
  if (n == 0) return;
  if (n > r.left() / (r.binary_ ? sizeof(double) : 2))
    r.fail(r.binary_ ? std::string("unexpected end of file")
                     : fmt::format("{} values do not fit in the file", n));
  size_t at = out.size();
  out.resize(at + n);
  r.readDoubles(out.data() + at, n);
}

void readChars(DataCursor& r, std::vector<char>& out, size_t n) {
  if (n > r.left()) r.fail("unexpected end of file in the text strings");
  out.assign(r.t_.data() + r.pos_, r.t_.data() + r.pos_ + n);
  r.pos_ += n;
}

// One $View section (the cursor after its "$View" line).
std::shared_ptr<ListData> readView(DataCursor& r, double version) {
  auto d = std::make_shared<ListData>();
  std::string name(r.word());
  for (char& c : name)
    if (c == '^') c = ' ';
  d->name = name;
  long steps = r.text<long>("the number of time steps");
  bool v14 = version > 1.35;
  long counts[2 * kNumLists] = {};
  if (version < 1.15) {  // 1.0 and 1.1: points, lines, triangles and tetrahedra only
    for (int shape : {kPoint, kLine, kTriangle, kTetrahedron})
      for (int f = 0; f < 3; ++f) counts[3 * shape + f] = r.text<long>("an element count");
  } else {
    for (int i = 0; i < kNumLists; ++i) counts[i] = r.text<long>("an element count");
  }
  if (v14)
    for (int i = kNumLists + 3; i < 2 * kNumLists; ++i)  // no second-order points
      counts[i] = r.text<long>("an element count");
  long nt2 = 0, c2 = 0, nt3 = 0, c3 = 0;
  if (version > 1.05) {  // 1.0 has no text
    nt2 = r.text<long>("the number of 2D texts");
    c2 = r.text<long>("the 2D text size");
    nt3 = r.text<long>("the number of 3D texts");
    c3 = r.text<long>("the 3D text size");
  }
  r.endLine();
  for (long c : counts)
    if (c < 0) r.fail("negative element count");
  if (steps < 0 || nt2 < 0 || c2 < 0 || nt3 < 0 || c3 < 0) r.fail("negative count");
  if (r.binary_ && r.number<int>("the byte order mark") != 1)
    r.fail("byte-swapped binary POS files are not supported");
  appendDoubles(r, d->time, size_t(steps));
  for (int i = 0; i < 2 * kNumLists; ++i) {
    if (!counts[i]) continue;
    int list = i % kNumLists;
    bool order2 = i >= kNumLists;
    ElementList& l = d->lists[size_t(list)];
    l.data.clear();  // as Gmsh: second-order data replaces first-order data
    l.order2 = order2;
    l.nodes = shapeNodes(listShape(list), order2);
    l.stride = 3 * l.nodes + int(steps) * l.nodes * listComponents(list);
    l.count = size_t(counts[i]);
    appendDoubles(r, l.data, l.count * size_t(l.stride));
  }
  appendDoubles(r, d->text2d.data, size_t(nt2) * 4);
  d->text2d.count = size_t(nt2);
  readChars(r, d->text2d.chars, size_t(c2));
  appendDoubles(r, d->text3d.data, size_t(nt3) * 5);
  d->text3d.count = size_t(nt3);
  readChars(r, d->text3d.chars, size_t(c3));
  if (version < 1.25 && !r.binary_)  // 1.2 wrote '^' for the strings' ends
    for (std::vector<char>* c : {&d->text2d.chars, &d->text3d.chars})
      std::replace(c->begin(), c->end(), '^', '\0');
  try {
    d->finalize();
  } catch (const DataError& e) {
    r.fail(e.what());
  }
  return d;
}

}  // namespace

bool isPos1File(std::string_view text) {
  size_t b = text.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return false;
  std::string_view t = text.substr(b);
  return t.substr(0, 11) == "$PostFormat" || t.substr(0, 5) == "$View";
}

std::vector<std::shared_ptr<ListData>> readPos1(const std::string& path, std::string_view text) {
  std::vector<std::shared_ptr<ListData>> out;
  DataCursor r(path, text);
  double version = -1;
  while (!r.atEnd()) {
    size_t at = r.pos_;
    std::string_view l = r.line();
    if (l.empty() || l[0] != '$') continue;
    if (l.substr(0, 11) == "$PostFormat") {
      version = r.text<double>("the POS version");
      int format = r.text<int>("the file type (0 ASCII, 1 binary)");
      int size = r.text<int>("the data size");
      r.endLine();
      if (version < 1.0 || version > 1.4) {
        r.pos_ = at;
        r.fail(fmt::format("POS version {} is not supported (1.0 to 1.4)", version));
      }
      if (size != int(sizeof(double)))
        r.fail(fmt::format("Unknown data size ({}) in post-processing file", size));
      r.binary_ = format != 0;
    } else if (l.substr(0, 5) == "$View") {
      if (version < 0) {
        r.pos_ = at;
        r.fail("$View before $PostFormat");
      }
      out.push_back(readView(r, version));  // the $EndView line follows the data
    }
  }
  return out;
}

}  // namespace geovm::post
