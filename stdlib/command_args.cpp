// Decoding of module-command arguments (see command_args.h and the descriptor tokens
// documented beside NativeReg in vm/native.h).
#include "stdlib/command_args.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "common/source_loc.h"
#include "vm/vm.h"

namespace geovm::stdlib {

bool Part::empty() const {
  if (all) return false;
  for (const auto& v : values)
    if (!(v.isNumList() && v.numList().empty()) && !(v.isStrList() && v.strList().empty()))
      return false;
  return true;
}

int toInt(double d, const char* what) {
  if (!(std::abs(d) <= double(std::numeric_limits<int>::max())))
    throw ScriptError(fmt::format("{}: {} is not a valid tag or count (at most {})", what,
                                  std::isnan(d) ? "NaN" : fmt::format("{:g}", d),
                                  std::numeric_limits<int>::max()));
  return int(d);  // truncated, as Gmsh's (int) casts: Point(2.7) is point 2
}

std::vector<double> Part::nums(const char* what) const { return vm::flattenNumbers(values, what); }

std::vector<int> Part::ints(const char* what) const {
  std::vector<double> d = nums(what);
  std::vector<int> out(d.size());
  for (size_t i = 0; i < d.size(); ++i) out[i] = toInt(d[i], what);
  return out;
}

const ClausePart* CommandArgs::clause(std::string_view name) const {
  for (const auto& c : clauses)
    if (c.name == name) return &c;
  return nullptr;
}

namespace {

struct Decoder {
  std::span<const vm::Value> vals;
  size_t next = 0;
  std::string_view d;
  size_t pos = 0;

  [[noreturn]] void bad() const {
    throw ScriptError(fmt::format("Internal error: bad command descriptor '{}'", d));
  }
  bool more() const { return pos < d.size(); }
  std::string_view token() {
    size_t e = d.find('|', pos);
    if (e == std::string_view::npos) e = d.size();
    std::string_view t = d.substr(pos, e - pos);
    pos = e + 1;
    return t;
  }
  std::string_view peek() const {
    size_t e = d.find('|', pos);
    return d.substr(pos, (e == std::string_view::npos ? d.size() : e) - pos);
  }
  // A size suffix ('=', '*', '-' or a count) at the end of `t`; returns the name before it.
  std::string_view sized(std::string_view t, Part& p) {
    p.present = true;
    if (t.empty()) bad();
    char last = t.back();
    if (last == '=') {
      p.flat = true;
      p.values = take(1);
      return t.substr(0, t.size() - 1);
    }
    if (last == '*') {
      p.all = true;
      return t.substr(0, t.size() - 1);
    }
    if (last == '-') return t.substr(0, t.size() - 1);
    size_t i = t.size();
    while (i > 0 && t[i - 1] >= '0' && t[i - 1] <= '9') --i;
    if (i == t.size()) bad();
    size_t n = std::stoul(std::string(t.substr(i)));
    p.values = take(n);
    return t.substr(0, i);
  }
  std::span<const vm::Value> take(size_t n) {
    if (next + n > vals.size()) bad();
    auto s = vals.subspan(next, n);
    next += n;
    return s;
  }
  ItemBlock block() {
    ItemBlock items;
    while (more()) {
      std::string_view t = token();
      if (t == "]") return items;
      Item it;
      if (t == "D") {
        if (token() != "[") bad();
        it.kind = "Duplicata";
        it.duplicata = true;
        it.nested = block();
      } else if (t[0] == 'X') {
        it.kind = t.substr(1);
        it.result = &take(1)[0];
      } else if (t[0] == 'I') {
        it.kind = sized(t.substr(1), it.list);
        if (peek().size() && peek()[0] == 'w') it.word = token().substr(1);
      } else {
        bad();
      }
      items.push_back(std::move(it));
    }
    bad();
  }
};

}  // namespace

CommandArgs decodeCommand(std::span<const vm::Value> args) {
  if (args.empty() || !args.back().isStr())
    throw ScriptError("Internal error: command without descriptor");
  Decoder dec{args.first(args.size() - 1), 0, args.back().str(), 0};
  CommandArgs c;
  while (dec.more()) {
    std::string_view t = dec.token();
    if (t.empty()) dec.bad();
    std::string_view rest = t.substr(1);
    switch (t[0]) {
      case 'P': c.phrase = rest; break;
      case 'M': c.mode = rest.empty() ? 0 : rest[0] - '0'; break;
      case 'T': dec.sized(t, c.tags); break;
      case 'A': dec.sized(t, c.args); break;
      case 'R': dec.sized(t, c.rhs); break;
      case 'N': dec.sized(t, c.operands); break;
      case 'L': dec.sized(t, c.lists); break;
      case 'O': c.op = rest.empty() ? 0 : rest[0] - '0'; break;
      case 'W': c.word = rest; break;
      case '[': c.blocks.push_back(dec.block()); break;
      case 'K': {
        ClausePart k;
        k.name = dec.sized(rest, k.args);
        c.clauses.push_back(k);
        break;
      }
      default: dec.bad();
    }
  }
  if (dec.next != dec.vals.size()) dec.bad();
  return c;
}

int dimOfWord(std::string_view w) {
  if (w.starts_with("Physical ")) w.remove_prefix(9);
  if (w == "Point") return 0;
  if (w == "Curve" || w == "Line") return 1;
  if (w == "Surface") return 2;
  if (w == "Volume") return 3;
  return -1;
}

}  // namespace geovm::stdlib
