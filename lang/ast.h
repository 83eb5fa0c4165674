// The syntax tree of a .geo/.pos script, as built by the lemon grammar (lang/grammar.y)
// and consumed by the bytecode compiler. It keeps every construct of the language and
// the source span of every node; nothing in it is evaluated.
//
// Layout rules (read these first):
//  - Every node derives from Node { kind, loc }. Downcast with `n->as<T>()` after
//    checking `n->kind` (each struct has `static constexpr Kind K`).
//  - Expressions derive from Expr, statements from Stmt. Statement lists are
//    `List<Stmt*>`; Command (the generic geometry/mesh/view/field/plugin command) is a
//    Stmt and, wrapped in a CommandExpr, also an expression (`out[] = Extrude{..}{..}`).
//  - All nodes and lists live in the Program's arena; they are trivially destructible
//    and die with the Program. Nothing else owns them; never delete a node.
//  - Every std::string_view points into the Program's source buffer (identifiers,
//    number spellings, string contents) or into static storage (canonical phrases,
//    keyword spellings). They stay valid as long as the Program lives.
//  - String literals are kept exactly as written between the quotes: escapes are NOT
//    decoded (Gmsh prints "\n" as a backslash and an n); a backslash only keeps the next
//    character (a quote) from closing the string.
//  - Predefined names (Pi, newp, newl, newc, newcl, newll, news, newsl, newv, newf, newreg,
//    Today, Cpu, Memory, TotalMemory, MPI_Size, MPI_Rank, GMSH_MAJOR_VERSION, ...,
//    CurrentDirectory, CurrentDir, CurrentFileName, GmshExecutableName, OnelabAction)
//    come as plain VarRef nodes: the compiler resolves them.
//  - Built-in functions (Sin, Sqrt, StrCat, Sprintf, Find, Exists, Unique, List, ...)
//    come as Call nodes with the function's name as written (aliases such as ArcCos or
//    N2S are not renamed; see lang/AST.md).
// The per-command layout of Command (which field holds what for each phrase) is listed
// in lang/AST.md.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "common/source_loc.h"
#include "lang/source.h"

namespace geovm::lang {

// ---------------------------------------------------------------------------------------
// Memory: a bump arena. Blocks grow geometrically (64 KiB up to 8 MiB; large blocks are
// backed by transparent huge pages where available) and are freed all at once when the
// arena dies. Nodes and the item arrays of lists are bumped in two separate regions:
// the list being built is then usually the last array of its region and grows in place
// (extendArray), so most lists take exactly the room of their items.
class Arena {
 public:
  Arena() = default;
  Arena(const Arena&) = delete;
  Arena& operator=(const Arena&) = delete;
  ~Arena();
  void* alloc(size_t n, size_t align = alignof(std::max_align_t)) {
    return nodes_.alloc(*this, n, align);
  }
  void* allocArray(size_t n, size_t align) { return arrays_.alloc(*this, n, align); }
  // Grows the array at `p` from `oldBytes` to `newBytes` where it lies, if it is the
  // last one allocated and its block has room.
  bool extendArray(const void* p, size_t oldBytes, size_t newBytes) {
    if (static_cast<const char*>(p) + oldBytes != arrays_.cur + arrays_.used) return false;
    if (arrays_.used + (newBytes - oldBytes) > arrays_.cap) return false;
    arrays_.used += newBytes - oldBytes;
    return true;
  }
  template <class T, class... A>
  T* make(A&&... a) {
    static_assert(std::is_trivially_destructible_v<T>, "arena objects are never destroyed");
    return new (alloc(sizeof(T), alignof(T))) T(std::forward<A>(a)...);
  }
  size_t blockCount() const { return blocks_.size(); }
  // Sizes the first blocks for a tree of about `bytes` (a large file's tree then starts
  // in huge pages instead of many small blocks and their page faults).
  void expect(size_t bytes);

 private:
  struct Region {
    char* cur = nullptr;
    size_t used = 0, cap = 0, lastBlock = 0;
    void* alloc(Arena& a, size_t n, size_t align) {
      size_t p = (used + align - 1) & ~(align - 1);
      if (p + n > cap) return a.grow(*this, n, align);
      used = p + n;
      return cur + p;
    }
  };
  void* grow(Region& r, size_t n, size_t align);  // starts a new block (lang/ast.cpp)
  struct BlockInfo {
    char* p;
    size_t size;
  };
  std::vector<BlockInfo> blocks_;
  Region nodes_, arrays_;
  size_t firstBlock_ = 64 * 1024;
};

// A growable array in the arena (old storage is simply abandoned on growth).
template <class T>
struct List {
  T* data = nullptr;
  uint32_t size = 0, cap = 0;

  void push(Arena& a, const T& v) {
    if (size == cap) {
      if (cap && a.extendArray(data, sizeof(T) * cap, sizeof(T) * (cap + 1))) {
        ++cap;  // the last array of its region: one more slot in place
      } else {
        uint32_t nc = cap ? cap * 2 : 1;
        T* nd = static_cast<T*>(a.allocArray(sizeof(T) * nc, alignof(T)));
        if (size) std::memcpy(static_cast<void*>(nd), data, sizeof(T) * size);
        data = nd;
        cap = nc;
      }
    }
    data[size++] = v;
  }
  T* begin() const { return data; }
  T* end() const { return data + size; }
  T& operator[](size_t i) const { return data[i]; }
  bool empty() const { return size == 0; }
  T& back() const { return data[size - 1]; }
};

// ---------------------------------------------------------------------------------------
// Source spans. `begin`/`end` are byte offsets in the source buffer ([begin, end)).
// The line and column of `begin` come from the Program's line table (Program::lineCol,
// locOf), so a span costs 8 bytes. A default Loc is "nowhere" (line and column 0).
struct Loc {
  uint32_t begin = kNoOffset, end = kNoOffset;
};

// ---------------------------------------------------------------------------------------
// Node kinds. Expressions first, then statements.
// clang-format off
#define GEOVM_AST_KINDS(X)                                                                 \
  /* expressions */                                                                        \
  X(Number)      /* 1, 1., .5, 2.5E+3 */                                                   \
  X(String)      /* "text" or 'text' */                                                    \
  X(VarRef)      /* x, l[], l(), l[i], l(i), l[{1,2}], l~{i}~{j}[2] */                     \
  X(ListSize)    /* #l[], #l(), #s.member() */                                             \
  X(Unary)       /* -x, !x, +x */                                                          \
  X(Binary)      /* a + b, a && b, a ^ b ... */                                            \
  X(Ternary)     /* c ? a : b */                                                           \
  X(Call)        /* Sin(x), StrCat("a", s), Sprintf["%g", x], Unique(l[]), List[{1,2}] */  \
  X(ListLit)     /* {1, 2, 3:5, l[]} */                                                    \
  X(Range)       /* a:b or a:b:c (also `...` for `:`) */                                   \
  X(OptionRef)   /* Mesh.Algorithm, View[0].Name, General.Color.Background, s.m, NS::s.m */ \
  X(EntityQuery) /* Point{1}, Physical Surface{:}, BoundingBox Curve{2}, Mass Volume{1} */ \
  X(OnelabDefine) /* DefineNumber[1, Min 0, Name "a"], DefineString["x", Name "b"] */      \
  X(CommandExpr) /* a Command used as a value: Extrude, Boolean*, Translate, Boundary... */ \
  /* statements */                                                                         \
  X(Assign)      /* x = e; l[] = {..}; l[] += ..; l[{1,2}] = {..}; l[2] = e; s[] = Str(..) */ \
  X(IncDec)      /* x++; x--; l[2]++; Mesh.Smoothing++; */                                 \
  X(OptionAssign) /* Mesh.Algorithm = 6; View[0].Name = "x"; Mesh.Color.Points = Red; */   \
  X(If)          /* If (c) .. ElseIf (c) .. Else .. EndIf */                               \
  X(For)         /* For (a:b:c) .. EndFor, For i In {a:b:c} .. EndFor */                   \
  X(MacroDef)    /* Macro name .. Return, Function name .. Return */                       \
  X(CallMacro)   /* Call name; Call "name"; Call Str; */                                   \
  X(Include)     /* Include "file"; */                                                     \
  X(Return)      /* not produced by the parser: Return closes its MacroDef */               \
  X(Exit)        /* Exit; Exit 2; */                                                       \
  X(Abort)       /* Abort; */                                                              \
  X(DefineConstant) /* DefineConstant[..]; UndefineConstant[..]; */                        \
  X(Print)       /* Printf(..) <> file>; Warning(..); Error(..); */                        \
  X(ViewDef)     /* View "name" { ST(..){..}; T2(..){".."}; TIME{..}; }; */               \
  X(ViewItemStmt) /* an item of a For or If inside a view body: ST(i,..){..}; */          \
  X(Command)     /* every other command: geometry, mesh, field, plugin, view, general */
// clang-format on

enum class Kind : uint8_t {
#define GEOVM_AST_ENUM(k) k,
  GEOVM_AST_KINDS(GEOVM_AST_ENUM)
#undef GEOVM_AST_ENUM
};

// The name of a kind ("Number", "Command", ...), as -dump_ast prints it.
const char* kindName(Kind k);

// `loc` first: the small fields of a node (flags, operators) go into the tail padding
// after `kind`, so a Number is 12 bytes.
struct Node {
  Loc loc;
  Kind kind;
  explicit Node(Kind k) : kind(k) {}
  template <class T>
  T* as() {
    return kind == T::K ? static_cast<T*>(this) : nullptr;
  }
  template <class T>
  const T* as() const {
    return kind == T::K ? static_cast<const T*>(this) : nullptr;
  }
  bool isExpr() const { return kind < Kind::Assign; }
};

struct Expr : Node {
  using Node::Node;
};
struct Stmt : Node {
  using Node::Node;
};
using ExprList = List<Expr*>;
using StmtList = List<Stmt*>;

// Operators of Unary/Binary and of assignments.
// PostInc/PostDec: `x++` / `x--` used as values (`Point(p++) = ..`): the old value, then x changes.
enum class UnOp : uint8_t { Neg, Not, Plus, PostInc, PostDec };
// BitOr .. Shr: Gmsh's `|`, `&`, `<<`, `>>` on the operands truncated to int.
enum class BinOp : uint8_t {
  Add,
  Sub,
  Mul,
  Div,
  Mod,
  Pow,
  Lt,
  Gt,
  Le,
  Ge,
  Eq,
  Ne,
  And,
  Or,
  BitOr,
  BitAnd,
  Shl,
  Shr
};
// `=`, `+=`, `-=`, `*=`, `/=`. (Commands use Assign, Add, Sub only: `Physical Curve(1) += {..}`.)
enum class AssignOp : uint8_t { None, Assign, Add, Sub, Mul, Div };
const char* unOpName(UnOp);          // "-", "!", "+", "++", "--"
const char* binOpName(BinOp);        // "+", "&&", "^", ...
const char* assignOpName(AssignOp);  // "", "=", "+=", ...

// ---------------------------------------------------------------------------------------
// Expressions

// A number literal: its spelling is the text of its span (Program::textOf(loc), a
// folded minus included), its value() the double that spelling denotes (converted when
// asked: a 200,000-line script holds a million of these; see lang/ast.cpp).
// `negated` for an odd number of folded minus signs, `literalAt` the offset of the
// literal itself in the span ("-1": 1).
struct Program;
struct Number : Expr {
  static constexpr Kind K = Kind::Number;
  Number() : Expr(K) {}
  bool negated = false;
  uint16_t literalAt = 0;
  double value(const Program& p) const;
};

// A string literal; `text` is what lies between the quotes, undecoded.
// `singleQuoted` for 'text' (Gmsh accepts both quote characters).
struct String : Expr {
  static constexpr Kind K = Kind::String;
  String() : Expr(K) {}
  std::string_view text;
  bool singleQuoted = false;
};

// An identifier with its `~{expr}` suffixes: `l~{i}~{j}` is base "l", tildes() [i, j]
// (at run time: "l_<i>_<j>"). ns() is a `NS::` namespace prefix (Struct), empty if
// none. Both are rare: they live out of line, in `more` (null without them).
struct NameMore {
  std::string_view ns;
  ExprList tildes;
};
inline constexpr NameMore kNoNameMore{};
struct Name {
  std::string_view base;
  NameMore* more = nullptr;
  Loc loc;
  std::string_view ns() const { return more ? more->ns : std::string_view(); }
  const ExprList& tildes() const { return more ? more->tildes : kNoNameMore.tildes; }
};

// How a variable reference is subscripted.
enum class Subscript : uint8_t {
  None,     // x
  All,      // x[]  or x()      : the whole list
  Index,    // x[e] or x(e)     : one element (`index`)
  Indices,  // x[{e,..}] or x({e,..}) : the elements at the listed indices (`indices`)
};

// A variable (number, string, list or string list) read or, as an Assign target, written.
// `paren` is true when parentheses were used instead of brackets.
struct VarRef : Expr {
  static constexpr Kind K = Kind::VarRef;
  VarRef() : Expr(K) {}
  Subscript sub = Subscript::None;
  bool paren = false;
  Name name;
  Expr* index = nullptr;  // Subscript::Index: the index; Subscript::Indices: a ListLit
  // Subscript::Indices: the listed indices.
  const ExprList& indices() const;
};

// `#l[]` / `#l()`: the size of list `name` (or of a Struct list member when `member` is
// set: `#s.m()`).
struct ListSize : Expr {
  static constexpr Kind K = Kind::ListSize;
  ListSize() : Expr(K) {}
  Name name;
  struct OptionRef* member = nullptr;  // `#s.m()` (then `name` is unused)
};

struct Unary : Expr {
  static constexpr Kind K = Kind::Unary;
  Unary() : Expr(K) {}
  UnOp op = UnOp::Neg;
  Expr* operand = nullptr;
};

struct Binary : Expr {
  static constexpr Kind K = Kind::Binary;
  Binary() : Expr(K) {}
  BinOp op = BinOp::Add;
  Expr* lhs = nullptr;
  Expr* rhs = nullptr;
};

struct Ternary : Expr {
  static constexpr Kind K = Kind::Ternary;
  Ternary() : Expr(K) {}
  Expr* cond = nullptr;
  Expr* then = nullptr;
  Expr* otherwise = nullptr;
};

// A call of a built-in function by name: `Sin(x)`, `Sprintf["%g", x]`, `StrCat(a, b)`,
// `Find(l1(), l2())`, `Exists(x)`, `GetValue("q", 1)`, `Unique(l())`, `List[{1,2}]`,
// `LinSpace[0:1:10]` (args: one Range), `TextAttributes(..)`, `StrChoice(c, a, b)`,
// `Abs(l())`, `Str(a, b)`, `ShapeFromFile` is a Command, not a Call. `square` when
// brackets were used. `name` is the spelling, e.g. "ArcTan" (an alias of "Atan").
struct Call : Expr {
  static constexpr Kind K = Kind::Call;
  Call() : Expr(K) {}
  std::string_view name;
  ExprList args;
  bool square = false;
};

// A braced list literal `{a, b:c, l[]}`. Items are expressions (a Range item expands to
// several numbers; a list-valued item is spliced in). `{}` is empty.
struct ListLit : Expr {
  static constexpr Kind K = Kind::ListLit;
  ListLit() : Expr(K) {}
  ExprList items;
};

inline const ExprList& VarRef::indices() const { return static_cast<const ListLit*>(index)->items; }

// `from : to` or `from : to : step` (step null when absent).
struct Range : Expr {
  static constexpr Kind K = Kind::Range;
  Range() : Expr(K) {}
  Expr* from = nullptr;
  Expr* to = nullptr;
  Expr* step = nullptr;
};

// A dotted reference: an option (`Mesh.Algorithm`, `General.Color.Background`,
// `View[0].Name`, `View[1].Color.Points`, `Field[2].Size`, `Plugin(Cut).A`,
// `PostProcessing.NbViews`) or a Struct member (`St.Type`, `NS::St.Tag`, `s.list(1)`).
//  - `category`: the word before the first dot ("Mesh", "View", "Field", "Plugin", or a
//    struct name); `ns` its `NS::` prefix (struct only).
//  - `categoryExpr`: set instead of category for `S2N[expr].m` / `NS::S2N[e].m`.
//  - `index`: `[e]` after the category (`View[0]`), null if none.
//  - `arg`: the parenthesised word of `Plugin(Name)`, empty otherwise.
//  - `path`: the words after the category: Mesh.Color.Points → ["Color", "Points"].
//  - `sub`/`subIndex`: a trailing `()`/`(e)`/`[e]` (struct list members), `paren` as VarRef.
struct OptionRef : Expr {
  static constexpr Kind K = Kind::OptionRef;
  OptionRef() : Expr(K) {}
  std::string_view ns;
  std::string_view category;
  Expr* categoryExpr = nullptr;
  Expr* index = nullptr;
  std::string_view arg;
  List<std::string_view> path;
  Subscript sub = Subscript::None;
  bool paren = false;
  Expr* subIndex = nullptr;
};

// An entity query used as a value (`name` set for `Surface "*"`: entities by name pattern).
// `phrase` is canonical:
//   "Point" "Curve" "Surface" "Volume"                  Point{1}: coordinates; Curve{1}: name
//   "Physical Point" .. "Physical Volume"               entities of a physical group / name
//   "Point In BoundingBox" .. "Volume In BoundingBox"   entities in a box
//   "BoundingBox Point" .. "BoundingBox Volume"         the box of entities
//   "Mass Curve"/"CenterOfMass Surface"/"MatrixOfInertia Volume" ...
//   "Color Volume" ...                                  the color of entities
//   "Parent Surface" ...                                parent entities (partitioning)
// `all` for `{:}`; otherwise `args` holds the braced list. Old spellings are canonical
// ("Line"→"Curve", "Physical Line"→"Physical Curve").
struct EntityQuery : Expr {
  static constexpr Kind K = Kind::EntityQuery;
  EntityQuery() : Expr(K) {}
  std::string_view phrase;
  bool all = false;
  ExprList args;
  Expr* name = nullptr;  // `Surface "*"`, `Physical Volume "a"`: a String, args empty
};

// A ONELAB option inside DefineConstant / DefineNumber / DefineString:
//   `Min 0` (name "Min", value 0), `Name "a/b"`, `Choices {0, 1}` (value: ListLit),
//   `Choices {0="X", 1="Y"}` (choiceKeys [0,1], choiceValues ["X","Y"], value null),
//   `ReadOnly` alone (value null), `GmshOption "Geometry.Curves"`.
struct OnelabOption {
  std::string_view name;
  Expr* value = nullptr;
  ExprList choiceKeys, choiceValues;
  Loc loc;
};
using OnelabOptions = List<OnelabOption>;

// `DefineNumber[value, options..]` (isString false) or `DefineString[value, options..]`.
struct OnelabDefine : Expr {
  static constexpr Kind K = Kind::OnelabDefine;
  OnelabDefine() : Expr(K) {}
  bool isString = false;
  Expr* value = nullptr;
  OnelabOptions options;
};

struct Command;
// A Command used as a value (its result is a list of tags or numbers):
// `Extrude {..} {..}`, `BooleanUnion{..}{..}`, `Translate{..}{..}`, `Boundary{..}`,
// `CombinedBoundary{..}`, `PointsOf{..}`, `Intersect Curve{..} Surface{..}`,
// `Split Curve{..} Point{..}`, `ShapeFromFile("f")`, `Struct S [..]`, `Fillet{..}{..}{..}`,
// `ThruSections{..}`, `Ruled ThruSections{..}`, ...
struct CommandExpr : Expr {
  static constexpr Kind K = Kind::CommandExpr;
  CommandExpr() : Expr(K) {}
  Command* command = nullptr;
};

// ---------------------------------------------------------------------------------------
// Statements

// `target op value;`. `target` is a VarRef (its Subscript says which form:
// `x = ..` None, `l[] = ..` All, `l[2] = ..` Index, `l[{1,2}] = ..` Indices).
// `value` is any expression: a ListLit for `{..}`, a Call "Str" for `s[] = Str(..)`.
struct Assign : Stmt {
  static constexpr Kind K = Kind::Assign;
  Assign() : Stmt(K) {}
  VarRef* target = nullptr;
  AssignOp op = AssignOp::Assign;
  Expr* value = nullptr;
};

// `x++;` / `x--;` (target a VarRef or an OptionRef).
struct IncDec : Stmt {
  static constexpr Kind K = Kind::IncDec;
  IncDec() : Stmt(K) {}
  Expr* target = nullptr;
  bool increment = true;
};

// `option op value;`: number, string or color options. A color value is a ListLit
// `{r,g,b}` / `{r,g,b,a}`, a VarRef naming the color (`Red`), or a string/option.
struct OptionAssign : Stmt {
  static constexpr Kind K = Kind::OptionAssign;
  OptionAssign() : Stmt(K) {}
  OptionRef* target = nullptr;
  AssignOp op = AssignOp::Assign;
  Expr* value = nullptr;
};

// If/ElseIf/Else/EndIf. `branches[0]` is the If; the others are the ElseIfs in order.
// `hasElse` and `elseBody` for the Else part; `elseLoc` locates the Else keyword.
struct IfBranch {
  Expr* cond = nullptr;
  StmtList body;
  Loc loc;  // of the If/ElseIf keyword
};
struct If : Stmt {
  static constexpr Kind K = Kind::If;
  If() : Stmt(K) {}
  List<IfBranch> branches;
  bool hasElse = false;
  StmtList elseBody;
  Loc elseLoc;
};

// For loops. `For (from:to:step)` has no variable (var null). `For i In {from:to:step}`
// sets `var`. `For i In {list}` / `For i In l()` (any other list expression) sets
// `list` instead of from/to. `step` is null when absent.
struct For : Stmt {
  static constexpr Kind K = Kind::For;
  For() : Stmt(K) {}
  Name* var = nullptr;
  Expr* from = nullptr;
  Expr* to = nullptr;
  Expr* step = nullptr;
  Expr* list = nullptr;
  StmtList body;
};

// `Macro name .. Return` or `Function name .. Return`. `name` is a VarRef (identifier)
// or a String (`Macro "name"`). The body does not contain the closing Return.
struct MacroDef : Stmt {
  static constexpr Kind K = Kind::MacroDef;
  MacroDef() : Stmt(K) {}
  Expr* name = nullptr;
  bool isFunction = false;  // spelt "Function"
  StmtList body;
};

// `Call name;` (name a VarRef) or `Call <string expression>;` (String, Call "Str", ...).
struct CallMacro : Stmt {
  static constexpr Kind K = Kind::CallMacro;
  CallMacro() : Stmt(K) {}
  Expr* name = nullptr;
};

// `Include "file";` (any string expression).
struct Include : Stmt {
  static constexpr Kind K = Kind::Include;
  Include() : Stmt(K) {}
  Expr* path = nullptr;
};

struct Return : Stmt {
  static constexpr Kind K = Kind::Return;
  Return() : Stmt(K) {}
};

// `Exit;` (code null) or `Exit expr;`.
struct Exit : Stmt {
  static constexpr Kind K = Kind::Exit;
  Exit() : Stmt(K) {}
  Expr* code = nullptr;
};

struct Abort : Stmt {
  static constexpr Kind K = Kind::Abort;
  Abort() : Stmt(K) {}
};

// One entry of DefineConstant[..]: `x = 1`, `s = "a"`, `x = {1, Min 0, Name "p"}`
// (value 1 + options), `l[] = {1, 2}` / `l() = {..}` (isList; value a ListLit),
// or a bare `x` (UndefineConstant; value null).
struct ConstItem {
  Name name;
  struct String* onelabName = nullptr;  // UndefineConstant["Parameters/x"]: a ONELAB name
  bool isList = false;
  Expr* value = nullptr;
  OnelabOptions options;
  Loc loc;
};
struct DefineConstant : Stmt {
  static constexpr Kind K = Kind::DefineConstant;
  DefineConstant() : Stmt(K) {}
  bool undefine = false;  // UndefineConstant[..]
  List<ConstItem> items;
};

// Printf-like commands: `Printf(fmt, args..)`, `Warning(..)`, `Error(..)`, with an
// optional redirection `> file` (Redirect::Write) or `>> file` (Redirect::Append).
// `command` is "Printf", "Warning" or "Error".
enum class Redirect : uint8_t { None, Write, Append };
struct Print : Stmt {
  static constexpr Kind K = Kind::Print;
  Print() : Stmt(K) {}
  std::string_view command;
  Expr* format = nullptr;
  ExprList args;
  Redirect redirect = Redirect::None;
  Expr* file = nullptr;
};

// A parsed post-processing view: `View "name" { items };` (also `View(tag) "name" {..}`
// is not Gmsh syntax; `tag` is always null for now).
//  - element items: `type` is the primitive's name as written ("SP", "VL", "ST", "SQ2",
//    "T2", "T3", ...), `coords` the parenthesised list, `values` the braced list (numbers,
//    or strings for T2/T3).
//  - `TIME {t0, t1, ..};` has type "TIME", coords empty, values the times.
//  - `INTERPOLATION_SCHEME {{..},{..}} ..;` has type "INTERPOLATION_SCHEME" and values
//    the braced lists in order (each a ListLit).
//  - `For ... EndFor` and `If ... EndIf` around items (Gmsh's Loop in Views): `control`
//    is that For or If statement, whose bodies hold ViewItemStmt statements.
struct ViewItem {
  std::string_view type;  // empty for a plain body or a control
  Stmt* control = nullptr;
  std::string_view data;  // a plain body's text (lang/view_body.h), decoded by post/
  ExprList coords;
  ExprList values;
  Loc loc;
};
struct ViewDef : Stmt {
  static constexpr Kind K = Kind::ViewDef;
  ViewDef() : Stmt(K) {}
  Expr* name = nullptr;
  List<ViewItem> items;
};
struct ViewItemStmt : Stmt {
  static constexpr Kind K = Kind::ViewItemStmt;
  ViewItemStmt() : Stmt(K) {}
  ViewItem item;
};

// ---------------------------------------------------------------------------------------
// The generic command.
//
// Every geometry, mesh, field, plugin, view and "other general" command is one Command
// node; the compiler maps `phrase` to a native with a table. The fields, in source order:
//
//   phrase  [tags]  [args]  [op rhs]  [operands]  {blocks}  clauses  ;
//
// Examples (see lang/AST.md for every phrase):
//   Point(1) = {0, 0, 0, lc};       phrase "Point", tags [1], op =, rhs [0,0,0,lc] (rhsBraced)
//   Physical Surface("top", 2) += {1};  phrase "Physical Surface", tags ["top", 2], op +=, rhs [1]
//   Field[1] = Distance;            phrase "Field", tagBracket Square, tags [1], op =, word
//   "Distance" Transfinite Curve{1,2} = 10 Using Progression 1.2;
//                                   args [1,2], op =, rhs [10], clause "Using Progression" [1.2]
//   Transfinite Surface{1} = {1,2,3,4} Left;  args [1], rhs [1,2,3,4], clause "Left"
//   Point{1} In Surface{2};         phrase "Point In Surface", args [1], rhs [2]
//   Extrude {0,0,1} { Surface{1}; Layers{10}; Recombine; }
//                                   args [0,0,1], blocks [ [Surface [1], Layers [10], Recombine] ]
//   BooleanUnion{ Volume{1}; Delete; }{ Volume{2}; Delete; }   blocks [[..], [..]]
//   Translate {1,0,0} { Duplicata { Point{1}; } }   args, blocks [[Duplicata(nested [Point [1]])]]
//   Delete { Point{1}; }            blocks [[Point [1]]];   Hide {:} : args all
//   Mesh 2;                         phrase "Mesh", operands [2]
//   Merge "a.msh";                  phrase "Merge", operands ["a.msh"]
//   Color Red { Surface{1}; }       phrase "Color", operands [Red], blocks [[Surface [1]]]
//   Plugin(Smooth).Run;             phrase "Plugin Run", tags [] , word "Smooth"
//   Delete Physicals;               phrase "Delete Physicals"
//   SetFactory("OpenCASCADE");      phrase "SetFactory", tagBracket Paren, tags ["OpenCASCADE"]
enum class Bracket : uint8_t { None, Paren, Square };

// One item of a braced block, in order of appearance:
//  - an entity selection: kind "Point"/"Curve"/"Surface"/"Volume"/"Physical Surface"...,
//    `all` for `{:}` else `list`;
//  - "Duplicata" with `nested` (its own items);
//  - a nested transform/command (`command`; kind is its phrase): Translate{..}{ Rotate{..}{..} }
//  - extrusion layers: kind "Layers" (list: `{10}` → [10], `{{1,2},{0.5,1}}` → two ListLits),
//    "Recombine" (list: optional angle), "QuadTriNoNewVerts"/"QuadTriAddVerts"
//    (flag "RecombLaterals" in `word`), "Using Index"/"Using View" (list [e]),
//    "ScaleLastLayer", "Delete" (boolean operands), "Hole" etc.
struct BlockItem;
using Block = List<BlockItem>;
struct BlockItem {
  std::string_view kind;
  bool all = false;
  bool hasList = false;
  ExprList list;
  Block* nested = nullptr;
  Command* command = nullptr;
  std::string_view word;
  Loc loc;
};

// A named trailing clause: "Using Progression" [e], "Using Bump" [e], "Using Beta" [e],
// "Using Sewing", "Using Point" [..], "Using" [e] (Compound Spline), "Using Wire" [..],
// "In Sphere" [e], "Left", "Right", "Alternate", "AlternateRight", "AlternateLeft",
// "Affine" [16 numbers], "Translate" [x,y,z], "Rotate" [ListLit, ListLit, angle]
// (Periodic). `braced` when the args were in braces.
struct Clause {
  std::string_view name;
  ExprList args;
  bool braced = false;
  Loc loc;
};

// The parts of a Command that most commands lack, kept out of line (a definition such
// as `Point(1) = {..};` has none: its Command stays small).
struct CommandMore {
  std::string_view spelling;  // the keywords as written when they differ from the phrase
  ExprList args;              // a braced list right after phrase/tags (see hasArgs)
  ExprList operands;          // unbraced operands of simple commands (Mesh 2; Merge "f";)
  List<Block*> blocks;        // braced groups of items, in order
  List<Clause> clauses;       // trailing clauses, in order
  std::string_view word;      // an identifier argument (Field type, Plugin name, Delete x,
                              // Struct name with its NS:: prefix)
  List<ListLit*> lists;       // further braced expression lists after `args`:
                              // Fillet{v..}{c..}{r..} → args [v..], lists [{c..}, {r..}]
  OnelabOptions options;      // Struct members: Struct S [ Type 1, Name "x", Enum, A ];
};
inline constexpr CommandMore kNoCommandMore{};

// Read the out-of-line parts through spelling(), args(), operands(), blocks(),
// clauses(), word(), lists() and options() (empty when absent); the parser fills them
// through `more` (AstBuilder::more, setPhrase, setSpelling).
struct Command : Stmt {
  static constexpr Kind K = Kind::Command;
  Command() : Stmt(K) {}
  Bracket tagBracket = Bracket::None;
  bool hasArgs = false;          // a braced list right after phrase/tags: {..} or {:}
  bool argsAll = false;          // it was {:}
  AssignOp op = AssignOp::None;  // = += -= after phrase/tags/args
  bool rhsBraced = false;        // the right-hand side was one braced list (its items in rhs)
  std::string_view phrase;       // canonical keyword phrase ("Curve Loop" for "Line Loop")
  ExprList tags;                 // (..) or [..] right after the phrase
  ExprList rhs;                  // right-hand side expressions
  CommandMore* more = nullptr;

  const CommandMore& rest() const { return more ? *more : kNoCommandMore; }
  // The keywords as written, single-spaced ("Line Loop").
  std::string_view spelling() const {
    return more && more->spelling.data() ? more->spelling : phrase;
  }
  const ExprList& args() const { return rest().args; }
  const ExprList& operands() const { return rest().operands; }
  const List<Block*>& blocks() const { return rest().blocks; }
  const List<Clause>& clauses() const { return rest().clauses; }
  std::string_view word() const { return rest().word; }
  const List<ListLit*>& lists() const { return rest().lists; }
  const OnelabOptions& options() const { return rest().options; }
};

// ---------------------------------------------------------------------------------------
// A parsed file. Owns the source text and the arena that holds every node.
struct Program {
  std::string file;   // as named by the caller ("<string>" for parseString)
  SourceText source;  // the text, NUL-terminated; string_views point into it
  // Read from the file `file` (parseFile), of this size: the compiler refers plain view
  // bodies to their byte range there, for post/ to decode from the file mapped again.
  bool onDisk = false;
  uint64_t fileSize = 0;
  LineTable lines;  // where each line starts (filled by the lexer)
  Arena arena;
  StmtList body;

  // Line and column (1-based) where a span begins.
  void lineCol(const Loc& l, uint32_t& line, uint32_t& col) const {
    lines.locate(l.begin, line, col);
  }
  // The location of a node as a SourceLoc (file, line, column).
  SourceLoc locOf(const Node& n) const { return locOf(n.loc); }
  SourceLoc locOf(const Loc& l) const {
    uint32_t line, col;
    lineCol(l, line, col);
    return SourceLoc{file, int(line), int(col)};
  }
  // The source text of a span.
  std::string_view textOf(const Loc& l) const {
    if (l.begin == kNoOffset) return {};
    return std::string_view(source.data() + l.begin, l.end - l.begin);
  }
};

}  // namespace geovm::lang
