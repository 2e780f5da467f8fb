// hfvox eval MODEL.hf: f and s[1..k] at points read from stdin, one point per line.
#include <array>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "command.h"
#include "hfvox/error_kind.h"
#include "options.h"

namespace hfvox::cli {
namespace {

const char* kHelp =
    "usage: hfvox eval MODEL.hf [options] < points\n\n"
    "Reads points from stdin, one per line: as many numbers as the object's x dimension,\n"
    "separated by spaces or commas ('#' starts a comment). Prints one line per point: f, then\n"
    "s[1] ... s[k], each with 17 significant digits; a point that hits a run-time error prints\n"
    "'error: KIND[,KIND...]' instead. Exit code: 0, or 3 when any point had an error.\n\n"
    "options:\n";

struct Pending {
  std::vector<double> coords;  // SoA once flushed
  std::vector<long> lines;
};

int run_eval(const std::vector<std::string>& args) {
  ArgReader r(args);
  CompileOptions opt;
  std::string path;
  while (!r.done()) {
    std::string a = r.next();
    if (a == "--help") {
      std::printf("%s%s", kHelp, kModelOptionsHelp);
      return 0;
    }
    if (model_option(a, r, opt)) continue;
    take_model_path(a, path);
  }
  require_model_path(path);
  std::string source = read_file(path);
  // Find the object's s dimension first: eval prints all of its attributes.
  Model probe = Model::compile(source, path, opt);
  const int s_dim = probe.info().s_dim;
  for (int i = 1; i <= s_dim; ++i) opt.outputs.s.push_back(i);
  Model model = Model::compile(source, path, opt);
  const int dim = model.info().x_dim;
  const int outs = model.output_count();
  auto ev = model.make_evaluator();

  constexpr int kChunk = 4096;
  std::vector<std::vector<double>> rows;
  std::vector<long> row_lines;
  std::array<long, kErrorKindCount> count{}, first_line{};
  bool any_error = false;
  std::vector<double> coords, out;
  std::vector<std::uint32_t> errs;

  auto flush = [&] {
    const int n = static_cast<int>(rows.size());
    if (n == 0) return;
    coords.assign(static_cast<size_t>(dim) * n, 0.0);
    for (int i = 0; i < n; ++i)
      for (int d = 0; d < dim; ++d) coords[static_cast<size_t>(d) * n + i] = rows[i][d];
    out.assign(static_cast<size_t>(outs) * n, 0.0);
    errs.assign(n, 0);
    ev->evaluate(coords.data(), n, out.data(), errs.data());
    std::string line;
    char buf[40];
    for (int i = 0; i < n; ++i) {
      line.clear();
      if (errs[i]) {
        any_error = true;
        line = "error: ";
        bool first = true;
        for (int k = 0; k < kErrorKindCount; ++k) {
          if (!(errs[i] & (1u << k))) continue;
          if (!first) line += ',';
          first = false;
          line += error_kind_name(static_cast<ErrorKind>(k));
          if (count[k]++ == 0) first_line[k] = row_lines[i];
        }
      } else {
        for (int o = 0; o < outs; ++o) {
          std::snprintf(buf, sizeof buf, "%.17g", out[static_cast<size_t>(o) * n + i]);
          if (o) line += ' ';
          line += buf;
        }
      }
      line += '\n';
      std::fwrite(line.data(), 1, line.size(), stdout);
    }
    rows.clear();
    row_lines.clear();
  };

  std::string text;
  long line_no = 0;
  while (std::getline(std::cin, text)) {
    ++line_no;
    if (auto hash = text.find('#'); hash != std::string::npos) text.erase(hash);
    for (char& c : text)
      if (c == ',' || c == '\t' || c == '\r') c = ' ';
    std::istringstream ss(text);
    std::vector<double> p;
    std::string tok;
    while (ss >> tok) {
      try {
        size_t used = 0;
        double v = std::stod(tok, &used);
        if (used != tok.size()) throw std::invalid_argument(tok);
        p.push_back(v);
      } catch (const std::exception&) {
        flush();
        std::fprintf(stderr, "<stdin>:%ld: error: '%s' is not a number\n", line_no, tok.c_str());
        return 1;
      }
    }
    if (p.empty()) continue;
    if (static_cast<int>(p.size()) != dim) {
      flush();
      std::fprintf(stderr, "<stdin>:%ld: error: expected %d coordinates (x[%d] of '%s'), found %zu\n", line_no, dim,
                   dim, model.info().name.c_str(), p.size());
      return 1;
    }
    rows.push_back(std::move(p));
    row_lines.push_back(line_no);
    if (static_cast<int>(rows.size()) == kChunk) flush();
  }
  flush();
  std::fflush(stdout);
  if (any_error) {
    for (int k = 0; k < kErrorKindCount; ++k)
      if (count[k])
        std::fprintf(stderr, "hfvox eval: %ld point(s) with %s, first at input line %ld\n", count[k],
                     error_kind_name(static_cast<ErrorKind>(k)), first_line[k]);
    return 3;
  }
  return 0;
}

}  // namespace

HFVOX_COMMAND(eval, "evaluate a model at points read from stdin (f, then s[1..k])", run_eval);

}  // namespace hfvox::cli
