// The syntax tree of a HyperFun file, as the parser reads it. Names are lower case (HyperFun
// is case-insensitive); every node keeps its source position for error messages.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace hfvox::front {

struct SourcePos {
  int line = 0;
  int column = 0;
};

enum class UnaryOp { Neg, Plus, Complement /* ~ : set-theoretic negation */, Not };

enum class BinaryOp {
  Add, Sub, Mul, Div, Pow,
  Union,         // |  f1 + f2 + sqrt(f1² + f2²)
  Intersection,  // &  f1 + f2 - sqrt(f1² + f2²)
  Subtraction,   // \  f1 & ~f2
  Cartesian,     // @  the original computes it as an intersection
  Lt, Gt, Le, Ge, Eq, Ne,  // relations: 1 or 0
  And, Or,                 // logic on |v| >= EPS
};

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

struct Expr {
  Expr() = default;
  Expr(const Expr&) = delete;
  Expr& operator=(const Expr&) = delete;
  ~Expr();  // iterative: a chain of a million additions must not exhaust the stack

  enum class Kind { Number, Variable, Element, Call, Unary, Binary };
  Kind kind;
  SourcePos pos;
  double number = 0;         // Number
  std::string name;          // Variable, Element (array), Call (function or object); lower case
  std::string written;       // the same name as written in the file (for messages)
  UnaryOp unary_op{};        // Unary
  BinaryOp binary_op{};      // Binary
  std::vector<ExprPtr> args; // Element: {index}; Call: arguments; Unary: {operand}; Binary: {lhs, rhs}
  // Recursion the compiler needs for this subtree (the parser bounds it): chains of binary
  // operators are compiled iteratively along their left side, so a + b + c + ... counts 2.
  int depth = 1;
};

inline Expr::~Expr() {
  std::vector<ExprPtr> pending;
  for (auto& a : args)
    if (a) pending.push_back(std::move(a));
  while (!pending.empty()) {
    ExprPtr e = std::move(pending.back());
    pending.pop_back();
    for (auto& a : e->args)
      if (a) pending.push_back(std::move(a));
  }  // each e is destroyed with no children left
}

struct Stmt;
using StmtPtr = std::unique_ptr<Stmt>;
using StmtList = std::vector<StmtPtr>;

struct Stmt {
  enum class Kind { Assign, ElementAssign, ArrayAssign, If, While };
  Kind kind;
  SourcePos pos;
  std::string name;               // Assign, ElementAssign, ArrayAssign: the target
  ExprPtr index;                  // ElementAssign
  ExprPtr value;                  // Assign, ElementAssign; If/While: the condition
  std::vector<ExprPtr> elements;  // ArrayAssign: [e1, e2, ...]
  StmtList body;                  // If: then-branch; While: loop body
  StmtList else_body;             // If
  bool has_else = false;
};

struct ArrayDecl {
  std::string name;
  int size = 0;
  SourcePos pos;
};

struct ObjectDef {
  std::string name;          // lower case
  std::string written_name;  // as written in the file
  SourcePos pos;
  int x_dim = 0, a_dim = 0;
  int s_dim = 0;  // 0: no s array in the header (the original then acts as if s[1] were given)
  std::vector<ArrayDecl> arrays;
  StmtList body;
  ExprPtr result;  // `name = expr;`, the last statement
  SourcePos result_pos;
};

struct Program {
  std::string file_name;
  std::vector<ObjectDef> objects;
};

}  // namespace hfvox::front
