// The MathEval expression language of mesh size fields (MathEval, MathEvalAniso, Param):
// arithmetic over x, y, z and the values F0, F1, ... of other fields, with the usual
// functions (Sin, cos, Sqrt, Exp, Atan2, Min, ... names are case-insensitive) and
// constants (Pi, e). An expression is compiled ONCE into a small stack bytecode; an
// evaluation runs that bytecode on a fixed-size stack array: no parsing, no allocation,
// and it is const (several threads may evaluate one expression at once).
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace geovm::mesh {

class FieldExpression {
 public:
  // The deepest stack an expression may need (deeper ones are refused when compiled).
  static constexpr int kMaxStack = 64;
  // The most distinct fields (F<n>) one expression may read.
  static constexpr int kMaxFields = 16;

  // Compiles `source`; on error returns false and sets `error` (what and where).
  // `variables` names extra symbols (the post-processing plugins' v0, w0, Time, ...):
  // symbol i reads vars[i] in eval(); with variables, F<n> is not a field.
  bool compile(std::string_view source, std::string& error,
               std::span<const char* const> variables = {});
  bool valid() const { return !code_.empty(); }

  // The tags of the fields the expression reads (F<n>), distinct, in order of first use.
  const std::vector<int>& fields() const { return fields_; }

  // Evaluates at (x, y, z); fieldValues[i] is the value of field fields()[i].
  double eval(double x, double y, double z, const double* fieldValues,
              const double* vars = nullptr) const;

  // Opcodes (public for the compiler in field_expr.cpp).
  enum class Op : uint8_t {
    Const,
    X,
    Y,
    Z,
    Field,
    Var,  // push
    Neg,
    Not,  // unary
    Add,
    Sub,
    Mul,
    Div,
    Pow,
    Mod,
    Lt,
    Gt,
    Le,
    Ge,
    Eq,
    Ne,
    And,
    Or,  // binary
    Call1,
    Call2,  // functions: `arg` is the function index
  };
  struct Instr {
    Op op;
    int arg = 0;       // field slot or function index
    double value = 0;  // Const
  };

 private:
  std::vector<Instr> code_;
  std::vector<int> fields_;
  std::span<const char* const> variables_;  // during compile() only
  friend class ExprCompiler;
};

}  // namespace geovm::mesh
