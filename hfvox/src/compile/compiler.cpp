#include "compile/compiler.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "compile/builder.h"
#include "tape/kernels.h"

namespace hfvox::compile {

using front::BinaryOp;
using front::Expr;
using front::ObjectDef;
using front::SourcePos;
using front::Stmt;
using front::StmtList;
using front::UnaryOp;

namespace {

// A name in a message as the user wrote it (names are matched in lower case).
const std::string& shown(const Expr& e) { return e.written.empty() ? e.name : e.written; }

struct Builtin {
  const char* name;
  Op op;
  int args;
};

constexpr Builtin kBuiltins[] = {
    {"sqrt", Op::Sqrt, 1}, {"exp", Op::Exp, 1},     {"log", Op::Log, 1},     {"logd", Op::Log10, 1},
    {"sin", Op::Sin, 1},   {"cos", Op::Cos, 1},     {"tan", Op::Tan, 1},     {"asin", Op::Asin, 1},
    {"acos", Op::Acos, 1}, {"atan", Op::Atan, 1},   {"atan2", Op::Atan2, 2}, {"abs", Op::Abs, 1},
    {"sinh", Op::Sinh, 1}, {"cosh", Op::Cosh, 1},   {"tanh", Op::Tanh, 1},   {"sign", Op::Sign, 1},
    {"mod", Op::Mod, 2},   {"max", Op::Max, 2},     {"min", Op::Min, 2},     {"ceil", Op::Ceil, 1},
    {"floor", Op::Floor, 1}, {"int", Op::Int, 1},   {"frac", Op::Frac, 1},
};

const Builtin* find_builtin(const std::string& name) {
  for (const Builtin& b : kBuiltins)
    if (name == b.name) return &b;
  return nullptr;
}

// "first argument", ..., "argument 9"
std::string arg_name(int k) {
  static const char* names[] = {"first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth"};
  return k < 8 ? std::string(names[k]) + " argument" : "argument " + std::to_string(k + 1);
}

struct Env {
  std::map<std::string, int> scalars;
  std::map<std::string, std::vector<int>> arrays;  // x, a, s and the declared arrays
};

struct ObjectResult {
  int value;
  std::vector<int> s;
};

// Names that statements may change (conservatively: any array passed to a call).
void collect_assigned(const StmtList& list, std::set<std::string>& scalars, std::set<std::string>& arrays);
void collect_in_expr(const Expr& e, std::set<std::string>& arrays) {
  if (e.kind == Expr::Kind::Call) {
    for (const auto& a : e.args)
      if (a->kind == Expr::Kind::Variable) arrays.insert(a->name);
    // An object called with two arrays works on the caller's s[].
    if (e.args.size() == 2) arrays.insert("s");
  }
  for (const auto& a : e.args) collect_in_expr(*a, arrays);
}
void collect_assigned(const StmtList& list, std::set<std::string>& scalars, std::set<std::string>& arrays) {
  for (const auto& s : list) {
    switch (s->kind) {
      case Stmt::Kind::Assign: scalars.insert(s->name); break;
      case Stmt::Kind::ElementAssign:
      case Stmt::Kind::ArrayAssign: arrays.insert(s->name); break;
      case Stmt::Kind::If:
      case Stmt::Kind::While:
        collect_assigned(s->body, scalars, arrays);
        collect_assigned(s->else_body, scalars, arrays);
        break;
    }
    if (s->value) collect_in_expr(*s->value, arrays);
    if (s->index) collect_in_expr(*s->index, arrays);
    for (const auto& e : s->elements) collect_in_expr(*e, arrays);
  }
}

class Compiler {
 public:
  Compiler(const front::Program& p, Builder& b, std::int64_t max_instructions, std::int64_t max_steps)
      : prog_(p), B_(b), max_instructions_(max_instructions), max_steps_(max_steps) {}

  // Steps (loop iterations) that loops run at compile time took: every point would have spent
  // them, so the run-time step budget is that much smaller.
  std::int64_t steps_at_compile_time() const { return steps_at_compile_time_; }

  ObjectResult object(const ObjectDef& o, const std::vector<int>& x, const std::vector<int>& a,
                      const std::vector<int>& s, int guard) {
    stack_.push_back(&o);
    Env env;
    env.arrays["x"] = x;
    env.arrays["a"] = a;
    env.arrays["s"] = s;
    for (const auto& d : o.arrays) env.arrays[d.name] = std::vector<int>(d.size, B_.constant(0.0));
    statements(o.body, env, guard);
    ObjectResult r;
    r.value = expr(*o.result, env, guard);
    r.s = env.arrays["s"];
    stack_.pop_back();
    return r;
  }

 private:
  [[noreturn]] void fail(SourcePos p, const std::string& msg) const {
    throw CompileError(prog_.file_name, p.line, p.column, msg);
  }
  // A call inlined twice (an object called twice) warns once.
  void warn(SourcePos p, const std::string& msg) {
    const std::string w = prog_.file_name + ":" + std::to_string(p.line) + ":" + std::to_string(p.column) +
                          ": warning: " + msg;
    if (std::find(warnings_.begin(), warnings_.end(), w) == warnings_.end()) warnings_.push_back(w);
  }

 public:
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::vector<std::string> warnings_;
  const ObjectDef& current() const { return *stack_.back(); }

  const ObjectDef* find_object(const std::string& name) const {
    for (const auto& o : prog_.objects)
      if (o.name == name) return &o;
    return nullptr;
  }

  int op1(Op op, int a, int guard = -1) {
    Instr in;
    in.op = op;
    in.a = a;
    in.guard = op_can_fail(op) ? guard : -1;
    return B_.emit(std::move(in));
  }
  int op2(Op op, int a, int b, int guard = -1) {
    Instr in;
    in.op = op;
    in.a = a;
    in.b = b;
    in.guard = op_can_fail(op) ? guard : -1;
    return B_.emit(std::move(in));
  }
  int select(int cond, int t, int e) {
    Instr in;
    in.op = Op::Select;
    in.a = cond;
    in.b = t;
    in.c = e;
    return B_.emit(std::move(in));
  }
  int copy(int a) {
    Instr in;
    in.op = Op::Copy;
    in.a = a;
    in.pure = false;
    return B_.emit(std::move(in));
  }

  const std::vector<int>* array(Env& env, const std::string& name) {
    auto it = env.arrays.find(name);
    return it == env.arrays.end() ? nullptr : &it->second;
  }

  // The constant index of an element, checked against the array size; -1 when not constant.
  int constant_index(const Expr& index, int reg, int size, const std::string& array_name) {
    auto v = B_.constant_value(reg);
    if (!v) return -1;
    double k = tape::hf_round(*v);
    if (!(k >= 1 && k <= size)) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", *v);
      fail(index.pos, "index " + std::string(buf) + " is out of range for " + array_name + "[" +
                          std::to_string(size) + "] (indices run from 1 to " + std::to_string(size) + ")");
    }
    return static_cast<int>(k) - 1;
  }

  // ---- statements ----
  void statements(const StmtList& list, Env& env, int guard) {
    for (const auto& s : list) {
      statement(*s, env, guard);
      if (static_cast<std::int64_t>(B_.code_size()) > max_instructions_)
        fail(s->pos, "the model compiles to more than " + std::to_string(max_instructions_) +
                         " instructions (an array element written at an index known only at run time costs one"
                         " instruction per element of the array)");
    }
  }

  void statement(const Stmt& s, Env& env, int guard) {
    switch (s.kind) {
      case Stmt::Kind::Assign: {
        if (env.arrays.count(s.name))
          fail(s.pos, "'" + s.name + "' is an array: assign its elements (" + s.name + "[i] = ...) or a list (" +
                          s.name + " = [...])");
        if (find_object(s.name) && s.name == current().name)
          fail(s.pos, "the object's value must be the last statement");
        env.scalars[s.name] = expr(*s.value, env, guard);
        return;
      }
      case Stmt::Kind::ElementAssign: {
        check_writable(s);
        std::vector<int>& arr = env.arrays[s.name];
        int idx = expr(*s.index, env, guard);
        int value = expr(*s.value, env, guard);
        int k = constant_index(*s.index, idx, static_cast<int>(arr.size()), s.name);
        if (k >= 0) {
          arr[k] = value;
          return;
        }
        // Index known only at run time: each element takes the value where the index points at it.
        Instr check;
        check.op = Op::IndexCheck;
        check.a = idx;
        check.imm = static_cast<int>(arr.size());
        check.guard = guard;
        std::vector<int> updated;
        for (size_t e = 0; e < arr.size(); ++e) {
          Instr in;
          in.op = Op::PickStore;
          in.a = idx;
          in.b = value;
          in.c = arr[e];
          in.imm = static_cast<int>(e) + 1;
          updated.push_back(B_.emit(std::move(in)));
        }
        check.outs = updated;  // the check lives as long as the store does
        B_.emit_effect(std::move(check));
        arr = updated;
        return;
      }
      case Stmt::Kind::ArrayAssign: {
        check_writable(s);
        std::vector<int>& arr = env.arrays[s.name];
        if (s.elements.size() != arr.size())
          fail(s.pos, "the list has " + std::to_string(s.elements.size()) + " values but '" + s.name + "' holds " +
                          std::to_string(arr.size()));
        std::vector<int> values;
        for (const auto& e : s.elements) values.push_back(expr(*e, env, guard));
        env.arrays[s.name] = values;
        return;
      }
      case Stmt::Kind::If: if_statement(s, env, guard); return;
      case Stmt::Kind::While: while_statement(s, env, guard); return;
    }
  }

  void check_writable(const Stmt& s) {
    if (s.name == "x") fail(s.pos, "cannot assign to x[]: the point coordinates are read-only (copy them to an array)");
    if (s.name == "a") fail(s.pos, "cannot assign to a[]: the parameters are read-only (copy them to an array)");
    bool declared = s.name == "s";
    for (const auto& d : current().arrays) declared = declared || d.name == s.name;
    if (!declared) fail(s.pos, "'" + s.name + "' is not an array: declare it first with 'array " + s.name + "[n];'");
  }

  int mask_and(int guard, int t) { return guard < 0 ? t : op2(Op::MaskAnd, guard, t); }

  void if_statement(const Stmt& s, Env& env, int guard) {
    int c = expr(*s.value, env, guard);
    int t = op1(Op::Truthy, c);
    if (auto k = B_.constant_value(t); k && B_.optimizing()) {
      statements(*k != 0.0 ? s.body : s.else_body, env, guard);
      return;
    }
    int then_mask = mask_and(guard, t);
    int else_mask = guard < 0 ? op1(Op::Not, t) : op2(Op::MaskAndNot, guard, t);
    Env then_env = env, else_env = env;
    branch(s.body, then_env, then_mask);
    if (s.has_else) branch(s.else_body, else_env, else_mask);
    // Merge: each variable takes its then-value where the condition held.
    Env merged;
    std::set<std::string> names;
    for (auto& [n, r] : then_env.scalars) names.insert(n);
    for (auto& [n, r] : else_env.scalars) names.insert(n);
    int zero = B_.constant(0.0);
    for (const auto& n : names) {
      int a = then_env.scalars.count(n) ? then_env.scalars[n] : zero;
      int b = else_env.scalars.count(n) ? else_env.scalars[n] : zero;
      merged.scalars[n] = a == b ? a : select(t, a, b);
    }
    for (auto& [n, arr] : env.arrays) {
      const auto& ta = then_env.arrays[n];
      const auto& ea = else_env.arrays[n];
      std::vector<int> m(arr.size());
      for (size_t e = 0; e < arr.size(); ++e) m[e] = ta[e] == ea[e] ? ta[e] : select(t, ta[e], ea[e]);
      merged.arrays[n] = std::move(m);
    }
    env = std::move(merged);
  }

  void branch(const StmtList& body, Env& env, int mask) {
    if (body.empty()) return;
    int skip = B_.new_label();
    Instr j;
    j.op = Op::JumpIfNone;
    j.a = mask;
    j.imm = skip;
    B_.emit_effect(std::move(j));
    B_.push_scope();
    statements(body, env, mask);
    B_.pop_scope();
    B_.place_label(skip);
  }

  // A loop that reads nothing of the point (control points built in a loop, ...) folds to
  // constants in every iteration: it runs here, once, instead of at every point of every batch
  // and box. Only outside any condition on the point (guard < 0), where every point would run it
  // and spend its steps. Anything that cannot be folded (an instruction left to run time, an
  // error, the step limit, an iteration that changes nothing, the work budget) abandons the
  // attempt and leaves no trace of it.
  bool run_at_compile_time(const Stmt& s, Env& env, int guard) {
    if (guard >= 0 || !B_.optimizing()) return false;
    const Builder::Mark mark = B_.mark();
    const std::int64_t steps = steps_at_compile_time_;
    const std::size_t warnings = warnings_.size(), objects = stack_.size();
    Env run = env;
    bool folded = false;
    B_.push_scope();  // the attempt's common subexpressions, dropped with it
    try {
      folded = fold_loop(s, run, mark);
    } catch (const CompileError&) {
      folded = false;  // e.g. an index out of range: left to run time, where it is counted per point
    }
    if (!folded) {  // as if never tried (an error may have left scopes and inlined objects open)
      B_.rewind(mark);
      stack_.resize(objects);
      steps_at_compile_time_ = steps;
      warnings_.resize(warnings);
      return false;
    }
    B_.pop_scope();
    env = std::move(run);
    return true;
  }

  // Runs the loop on constants; false as soon as anything is not one.
  bool fold_loop(const Stmt& s, Env& env, const Builder::Mark& mark) {
    std::set<std::string> scalars, arrays;
    collect_assigned(s.body, scalars, arrays);
    for (const auto& n : scalars)  // as the loop at run time: a scalar first assigned in it is 0 before
      if (!env.arrays.count(n) && !env.scalars.count(n)) env.scalars[n] = B_.constant(0.0);
    for (;;) {
      const std::optional<double> c = B_.constant_value(op1(Op::Truthy, expr(*s.value, env, -1)));
      if (!c || B_.code_size() != mark.code) return false;
      if (*c == 0.0) return true;
      if (++steps_at_compile_time_ > max_steps_ || fold_work_ > kFoldWork) return false;
      const Env before = env;
      statements(s.body, env, -1);
      if (B_.code_size() != mark.code) return false;
      // Nothing changed: it would run to the step limit; left to run time, which says so.
      if (env.scalars == before.scalars && env.arrays == before.arrays) return false;
    }
  }

  void while_statement(const Stmt& s, Env& env, int guard) {
    if (run_at_compile_time(s, env, guard)) return;
    std::set<std::string> scalars, arrays;
    collect_assigned(s.body, scalars, arrays);
    Builder::LoopInfo loop;
    loop.top_label = B_.new_label();
    loop.exit_label = B_.new_label();
    int active = copy(guard < 0 ? B_.constant(1.0) : guard);
    loop.carried.push_back(active);
    // Every variable the body may change gets a register of its own for the loop.
    std::vector<std::pair<std::string, int>> carried_scalars;
    std::vector<std::pair<std::string, size_t>> carried_elements;
    for (const auto& n : scalars) {
      if (env.arrays.count(n)) continue;
      int init = env.scalars.count(n) ? env.scalars[n] : B_.constant(0.0);
      int r = copy(init);
      env.scalars[n] = r;
      carried_scalars.emplace_back(n, r);
      loop.carried.push_back(r);
    }
    for (const auto& n : arrays) {
      auto it = env.arrays.find(n);
      if (it == env.arrays.end()) continue;
      for (size_t e = 0; e < it->second.size(); ++e) {
        it->second[e] = copy(it->second[e]);
        carried_elements.emplace_back(n, e);
        loop.carried.push_back(it->second[e]);
      }
    }
    B_.place_label(loop.top_label);
    B_.push_scope();
    int cond = expr(*s.value, env, active);
    Instr lc;
    lc.op = Op::LoopCond;
    lc.dst = active;
    lc.a = active;
    lc.b = cond;
    lc.imm = loop.exit_label;
    B_.emit_effect(std::move(lc));
    Env body = env;
    statements(s.body, body, active);
    auto carry = [&](int reg, int value) {
      if (reg == value) return;
      Instr u;
      u.op = Op::CarryUpdate;
      u.dst = reg;
      u.a = active;
      u.b = value;
      B_.emit_effect(std::move(u));
    };
    for (auto& [n, r] : carried_scalars) carry(r, body.scalars[n]);
    for (auto& [n, e] : carried_elements) carry(env.arrays[n][e], body.arrays[n][e]);
    B_.pop_scope();
    Instr back;
    back.op = Op::Jump;
    back.imm = loop.top_label;
    B_.emit_effect(std::move(back));
    B_.place_label(loop.exit_label);
    B_.add_loop(std::move(loop));
    // Scalars first assigned inside the loop: after it they hold their carried registers.
  }

  // ---- expressions ----
  int expr(const Expr& e, Env& env, int guard) {
    ++fold_work_;
    switch (e.kind) {
      case Expr::Kind::Number: return B_.constant(e.number);
      case Expr::Kind::Variable: {
        auto it = env.scalars.find(e.name);
        if (it != env.scalars.end()) return it->second;
        if (env.arrays.count(e.name))
          fail(e.pos, "'" + shown(e) + "' is an array: use one element, " + shown(e) + "[i]");
        if (find_builtin(e.name) || lib::find_function(e.name) || find_object(e.name))
          fail(e.pos, "'" + shown(e) + "' is a function: call it with its arguments, " + shown(e) + "(...)");
        fail(e.pos, "unknown variable '" + shown(e) + "': it is not assigned before this point");
      }
      case Expr::Kind::Element: {
        const std::vector<int>* arr = array(env, e.name);
        if (!arr) {
          if (env.scalars.count(e.name)) fail(e.pos, "'" + shown(e) + "' is a number, not an array");
          fail(e.pos, "unknown array '" + shown(e) + "'");
        }
        std::vector<int> elems = *arr;  // expr() below may change env
        int idx = expr(*e.args[0], env, guard);
        int k = constant_index(*e.args[0], idx, static_cast<int>(elems.size()), e.name);
        if (k >= 0) return elems[k];
        Instr in;
        in.op = Op::ArrayRead;
        in.a = idx;
        in.list = elems;
        in.guard = guard;
        return B_.emit(std::move(in));
      }
      case Expr::Kind::Unary: {
        int a = expr(*e.args[0], env, guard);
        switch (e.unary_op) {
          case UnaryOp::Plus: return a;
          case UnaryOp::Neg:
          case UnaryOp::Complement: return op1(Op::Neg, a);
          case UnaryOp::Not: return op1(Op::Not, a);
        }
        return a;
      }
      case Expr::Kind::Binary: return binary(e, env, guard);
      case Expr::Kind::Call: return call(e, env, guard);
    }
    fail(e.pos, "internal error: unknown expression");
  }

  // Chains such as a + b + c + ... are compiled along their left side without recursion.
  // Operands are evaluated right to left, as the original interpreter runs its postfix code
  // (last operand first): the order is visible when an operand modifies an array in place.
  int binary(const Expr& e, Env& env, int guard) {
    std::vector<const Expr*> spine;
    const Expr* left = &e;
    while (left->kind == Expr::Kind::Binary) {
      spine.push_back(left);
      left = left->args[0].get();
    }
    std::vector<int> rights(spine.size());
    for (size_t i = 0; i < spine.size(); ++i) rights[i] = expr(*spine[i]->args[1], env, guard);
    int acc = expr(*left, env, guard);
    for (size_t i = spine.size(); i-- > 0;) acc = apply(*spine[i], acc, rights[i], guard);
    return acc;
  }

  int apply(const Expr& e, int a, int b, int guard) {
    switch (e.binary_op) {
      case BinaryOp::Add: return op2(Op::Add, a, b);
      case BinaryOp::Sub: return op2(Op::Sub, a, b);
      case BinaryOp::Mul: return op2(Op::Mul, a, b);
      case BinaryOp::Div: return op2(Op::Div, a, b, guard);
      case BinaryOp::Pow: {
        auto k = B_.constant_value(b);
        if (k && B_.optimizing() && *k - std::floor(*k) < tape::kEps && std::fabs(*k) <= 1e6) {
          // Whole exponent known at compile time: repeated multiplication, as the original.
          Instr in;
          in.op = Op::PowInt;
          in.a = a;
          int n = static_cast<int>(tape::hf_round(std::fabs(*k)));
          in.imm = *k < 0 ? -n : n;
          in.guard = guard;
          if (*k < 0 && n == 0) in.imm = 0;
          return B_.emit(std::move(in));
        }
        return op2(Op::Pow, a, b, guard);
      }
      case BinaryOp::Union: return op2(Op::Union, a, b);
      case BinaryOp::Intersection:
      case BinaryOp::Cartesian: return op2(Op::Intersection, a, b);
      case BinaryOp::Subtraction: return op2(Op::Subtraction, a, b);
      case BinaryOp::Lt: return op2(Op::Lt, a, b);
      case BinaryOp::Gt: return op2(Op::Gt, a, b);
      case BinaryOp::Le: return op2(Op::Le, a, b);
      case BinaryOp::Ge: return op2(Op::Ge, a, b);
      case BinaryOp::Eq: return op2(Op::Eq, a, b);
      case BinaryOp::Ne: return op2(Op::Ne, a, b);
      case BinaryOp::And: return op2(Op::And, a, b);
      case BinaryOp::Or: return op2(Op::Or, a, b);
    }
    return a;
  }

  int call(const Expr& e, Env& env, int guard) {
    const int nargs = static_cast<int>(e.args.size());
    if (const Builtin* bi = find_builtin(e.name)) {
      if (nargs != bi->args)
        fail(e.pos, "'" + shown(e) + "' takes " + std::to_string(bi->args) + " argument" + (bi->args > 1 ? "s" : "") +
                        ", found " + std::to_string(nargs));
      for (int k = 0; k < nargs; ++k) scalar_arg(e, k, env);
      if (bi->args == 1) return op1(bi->op, expr(*e.args[0], env, guard), guard);
      int b = expr(*e.args[1], env, guard);  // last argument first, as the original
      int a = expr(*e.args[0], env, guard);
      return op2(bi->op, a, b, guard);
    }
    if (const lib::Function* f = lib::find_function(e.name)) return library_call(e, *f, env, guard);
    if (const ObjectDef* o = find_object(e.name)) return object_call(e, *o, env, guard);
    fail(e.pos, "unknown function '" + shown(e) + "'");
  }

  // A scalar argument must not name an array.
  void scalar_arg(const Expr& call, int k, Env& env) {
    const Expr& a = *call.args[k];
    if (a.kind == Expr::Kind::Variable && env.arrays.count(a.name) && !env.scalars.count(a.name))
      fail(a.pos, "the " + arg_name(k) + " of '" + shown(call) + "' is a number, but '" + shown(a) + "' is an array");
  }

  std::vector<int>& array_arg(const Expr& call, int k, Env& env) {
    const Expr& a = *call.args[k];
    if (a.kind != Expr::Kind::Variable || !env.arrays.count(a.name))
      fail(a.pos, "the " + arg_name(k) + " of '" + shown(call) + "' must be an array name (x, a, s or an array declared with 'array')");
    return env.arrays[a.name];
  }

  int library_call(const Expr& e, const lib::Function& f, Env& env, int guard) {
    const int nargs = static_cast<int>(e.args.size());
    int required = 0;
    for (const lib::Param& p : f.params) required += !p.optional;
    const int total = static_cast<int>(f.params.size());
    if (nargs > 32) fail(e.pos, "'" + shown(e) + "': more than 32 arguments");
    if (nargs < required || nargs > total) {
      std::string want = required == total ? std::to_string(total) : std::to_string(required) + " to " + std::to_string(total);
      fail(e.pos, "'" + shown(e) + "' takes " + want + " arguments, found " + std::to_string(nargs));
    }
    Instr in;
    in.op = Op::LibCall;
    in.fn = &f;
    in.guard = guard;
    std::vector<int> sizes;
    std::vector<std::string> inout_arrays;
    int out_count = 0;
    // Arguments are evaluated last to first, as the original interpreter does: an array argument
    // holds the values it has after the calls in the arguments to its right.
    std::vector<std::vector<int>> arg_regs(nargs);
    for (int k = nargs - 1; k >= 0; --k) {
      if (f.params[k].kind == lib::ParamKind::Scalar) {
        scalar_arg(e, k, env);
        arg_regs[k].push_back(expr(*e.args[k], env, guard));
      } else {
        arg_regs[k] = array_arg(e, k, env);
      }
    }
    for (int k = 0; k < nargs; ++k) {
      const lib::Param& p = f.params[k];
      LibArg arg;
      std::vector<int>& regs = arg_regs[k];
      if (p.kind != lib::ParamKind::Scalar) {
        if (p.min_size > 0 && static_cast<int>(regs.size()) < p.min_size)
          fail(e.args[k]->pos, "the " + arg_name(k) + " of '" + shown(e) + "' needs at least " + std::to_string(p.min_size) +
                                   " values, '" + e.args[k]->name + "' has " + std::to_string(regs.size()));
        if (p.kind == lib::ParamKind::ArrayInOut) {
          arg.in_out = true;
          inout_arrays.push_back(e.args[k]->name);
          out_count += static_cast<int>(regs.size());
        }
      }
      arg.size = static_cast<int>(regs.size());
      sizes.push_back(arg.size);
      bool all_constant = B_.optimizing();
      for (int r : regs) all_constant = all_constant && B_.constant_value(r).has_value();
      if (all_constant) {
        arg.is_constant = true;
        for (int r : regs) arg.constant.push_back(*B_.constant_value(r));
      } else {
        arg.first = static_cast<int>(in.list.size());
        in.list.insert(in.list.end(), regs.begin(), regs.end());
      }
      in.lib_args.push_back(std::move(arg));
    }
    if (f.check) {
      if (const char* msg = f.check(sizes.data(), nargs)) fail(e.pos, "'" + shown(e) + "': " + msg);
    }
    if (f.note) {
      if (const std::string msg = f.note(sizes.data(), nargs); !msg.empty()) warn(e.pos, "'" + shown(e) + "': " + msg);
    }
    std::vector<int> outs;
    int result = B_.emit_call(std::move(in), out_count, outs);
    // The modified arrays take the values the call left in them.
    size_t o = 0;
    for (const auto& name : inout_arrays) {
      std::vector<int>& arr = env.arrays[name];
      for (int& r : arr) r = outs[o++];
    }
    return result;
  }

  int object_call(const Expr& e, const ObjectDef& o, Env& env, int guard) {
    for (const ObjectDef* c : stack_)
      if (c == &o) fail(e.pos, "object '" + o.written_name + "' calls itself (directly or through other objects)");
    const int nargs = static_cast<int>(e.args.size());
    if (nargs != 2 && nargs != 3)
      fail(e.pos, "object '" + o.written_name + "' is called with its arrays: " + o.name + "(x, a) or " + o.name +
                      "(x, a, s), found " + std::to_string(nargs) + " arguments");
    const int s_dim = std::max(o.s_dim, 1);
    const int want[3] = {o.x_dim, o.a_dim, s_dim};
    const char* what[3] = {"x", "a", "s"};
    std::vector<int> arrays[3];
    for (int k = 0; k < nargs; ++k) {
      arrays[k] = array_arg(e, k, env);
      if (static_cast<int>(arrays[k].size()) != want[k])
        fail(e.args[k]->pos, "object '" + o.written_name + "' takes " + what[k] + "[" + std::to_string(want[k]) + "], but '" +
                                 e.args[k]->name + "' has " + std::to_string(arrays[k].size()) + " values");
    }
    // Without a third array the callee works on the caller's own s[] (its first s_dim values),
    // and they come back, as in the original (which allows this only for a callee with s[1]).
    std::vector<int>& caller_s = env.arrays["s"];
    if (nargs == 2) {
      arrays[2].assign(s_dim, B_.constant(0.0));
      for (int k = 0; k < s_dim && k < static_cast<int>(caller_s.size()); ++k) arrays[2][k] = caller_s[k];
    }
    ObjectResult r = object(o, arrays[0], arrays[1], arrays[2], guard);
    if (nargs == 3) {
      env.arrays[e.args[2]->name] = r.s;  // the callee's s[] is copied back
    } else {
      for (int k = 0; k < s_dim && k < static_cast<int>(caller_s.size()); ++k) caller_s[k] = r.s[k];
    }
    return r.value;
  }

  const front::Program& prog_;
  Builder& B_;
  const std::int64_t max_instructions_;
  const std::int64_t max_steps_;
  std::int64_t steps_at_compile_time_ = 0;
  // Expressions compiled so far; loops stop running at compile time past kFoldWork (a bound on
  // the compile's time, whatever the loops; the rest run at run time as usual).
  std::int64_t fold_work_ = 0;
  static constexpr std::int64_t kFoldWork = 50'000;
  std::vector<const ObjectDef*> stack_;
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

ObjectInfo object_info(const ObjectDef& o) {
  return ObjectInfo{o.written_name, o.x_dim, o.a_dim, o.s_dim};
}

const ObjectDef& select_object(const front::Program& p, const std::string& wanted) {
  auto names = [&] {
    std::string s;
    for (const auto& o : p.objects) s += (s.empty() ? "" : ", ") + o.written_name;
    return s;
  };
  if (!wanted.empty()) {
    for (const auto& o : p.objects)
      if (o.name == lower(wanted)) return o;
    throw CompileError(p.file_name, 0, 0, "no object named '" + wanted + "'; the file defines: " + names());
  }
  for (const auto& o : p.objects)
    if (o.name == "my_model") return o;
  if (p.objects.size() == 1) return p.objects.front();
  throw CompileError(p.file_name, 0, 0,
                     "the file defines several objects and none is named my_model; choose one with --object (" + names() + ")");
}

CompiledObject compile_object(const front::Program& program, const CompileOptions& options) {
  const ObjectDef& o = select_object(program, options.object);
  if (static_cast<int>(options.params.size()) > o.a_dim)
    throw CompileError(program.file_name, o.pos.line, o.pos.column,
                       std::to_string(options.params.size()) + " parameters given, but '" + o.written_name + "' has a[" +
                           std::to_string(o.a_dim) + "]");
  Builder b(options.optimize);
  std::vector<int> x, a, s;
  for (int d = 0; d < o.x_dim; ++d) x.push_back(b.input(d));
  for (int k = 0; k < o.a_dim; ++k) a.push_back(b.constant(k < static_cast<int>(options.params.size()) ? options.params[k] : 0.0));
  const int s_dim = std::max(o.s_dim, 1);
  for (int k = 0; k < s_dim; ++k) s.push_back(b.constant(0.0));
  for (int i : options.outputs.s)
    if (i < 1 || i > o.s_dim)
      throw CompileError(program.file_name, o.pos.line, o.pos.column,
                         "s[" + std::to_string(i) + "] was asked for, but '" + o.written_name +
                             (o.s_dim ? "' has s[" + std::to_string(o.s_dim) + "]" : "' has no attributes s[]"));
  Compiler c(program, b, options.max_instructions, options.max_steps);
  ObjectResult r = c.object(o, x, a, s, -1);
  std::vector<int> outputs;
  if (options.outputs.f) outputs.push_back(r.value);
  for (int i : options.outputs.s) outputs.push_back(r.s[i - 1]);
  CompiledObject out;
  out.info = object_info(o);
  out.tape = b.finish(outputs);
  out.warnings = c.warnings();
  out.steps_at_compile_time = c.steps_at_compile_time();
  return out;
}

}  // namespace hfvox::compile
