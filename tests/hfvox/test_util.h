// Helpers for the interpreter tests: compile a small model and evaluate it at a few points.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hfvox/error_kind.h"
#include "hfvox/hfvox.h"

namespace hfvox::test {

struct Point {
  std::vector<double> values;  // f, then the asked s[i]
  std::uint32_t errors = 0;
  bool has(ErrorKind k) const { return (errors >> static_cast<unsigned>(k)) & 1u; }
};

// Evaluates a whole model source at the given points (each as x[1..dim]).
inline std::vector<Point> run(const std::string& source, const std::vector<std::vector<double>>& points,
                              CompileOptions opt = {}) {
  Model m = Model::compile(source, "test.hf", opt);
  const int n = static_cast<int>(points.size());
  const int dim = m.info().x_dim;
  std::vector<double> coords(static_cast<size_t>(dim) * n);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d) coords[static_cast<size_t>(d) * n + i] = points[i][d];
  std::vector<double> out(static_cast<size_t>(m.output_count()) * n);
  std::vector<std::uint32_t> err(n);
  m.make_evaluator()->evaluate(coords.data(), n, out.data(), err.data());
  std::vector<Point> res(n);
  for (int i = 0; i < n; ++i) {
    for (int o = 0; o < m.output_count(); ++o) res[i].values.push_back(out[static_cast<size_t>(o) * n + i]);
    res[i].errors = err[i];
  }
  return res;
}

// A model of x[3] whose value is `body` (statements, then `my_model = ...;`).
inline std::string model_with(const std::string& body) {
  return "my_model(x[3], a[2], s[2]) {\n" + body + "\n}\n";
}

// The value of one expression of x[1..3] at one point.
inline Point at(const std::string& expr, std::array<double, 3> x = {0, 0, 0}) {
  return run(model_with("my_model = " + expr + ";"), {{x[0], x[1], x[2]}}).front();
}
inline double value(const std::string& expr, std::array<double, 3> x = {0, 0, 0}) { return at(expr, x).values[0]; }

// The message of the CompileError that compiling `source` throws ("" when it compiles).
inline std::string compile_error(const std::string& source, CompileOptions opt = {}) {
  try {
    Model::compile(source, "bad.hf", opt);
  } catch (const CompileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace hfvox::test
