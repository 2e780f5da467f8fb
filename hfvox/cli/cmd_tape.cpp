// hfvox tape MODEL.hf: the compiled tape for chosen outputs, and its size with and without
// optimization (constant folding, common-subexpression and dead-code elimination).
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "command.h"
#include "options.h"

namespace hfvox::cli {
namespace {

const char* kHelp =
    "usage: hfvox tape MODEL.hf [--outputs f,s1,s2,...] [options]\n\n"
    "Prints the compiled tape that computes the chosen outputs (default: f and every s[i]),\n"
    "then the instruction counts with and without optimization.\n\n"
    "options:\n"
    "  --outputs LIST    comma-separated: f and/or s1, s2, ... (s[i])\n"
    "  --quiet           print only the counts\n";

Outputs parse_outputs(const std::string& text) {
  Outputs o;
  o.f = false;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item == "f") {
      o.f = true;
    } else if (item.size() > 1 && (item[0] == 's' || item[0] == 'S')) {
      o.s.push_back(static_cast<int>(parse_int(item.substr(1), "--outputs " + item, 1, 1000000)));
    } else {
      throw UsageError("--outputs: '" + item + "' is neither f nor s<i>");
    }
  }
  if (!o.f && o.s.empty()) throw UsageError("--outputs: nothing to compute");
  return o;
}

int run_tape(const std::vector<std::string>& args) {
  ArgReader r(args);
  CompileOptions opt;
  std::string path;
  bool have_outputs = false, quiet = false;
  while (!r.done()) {
    std::string a = r.next();
    if (a == "--help") {
      std::printf("%s%s", kHelp, kModelOptionsHelp);
      return 0;
    }
    if (a == "--outputs") {
      opt.outputs = parse_outputs(r.value(a));
      have_outputs = true;
      continue;
    }
    if (a == "--quiet") {
      quiet = true;
      continue;
    }
    if (model_option(a, r, opt)) continue;
    take_model_path(a, path);
  }
  require_model_path(path);
  std::string source = read_file(path);
  if (!have_outputs) {
    Model probe = Model::compile(source, path, opt);
    for (int i = 1; i <= probe.info().s_dim; ++i) opt.outputs.s.push_back(i);
  }
  Model m = Model::compile(source, path, opt);
  CompileOptions plain = opt;
  plain.optimize = false;
  Model unopt = Model::compile(source, path, plain);
  if (!quiet) std::printf("%s", m.disassemble().c_str());
  std::printf("instructions: %d (%s), %d without optimization; registers: %d\n", m.stats().instructions,
              opt.optimize ? "optimized" : "not optimized", unopt.stats().instructions, m.stats().registers);
  return 0;
}

}  // namespace

HFVOX_COMMAND(tape, "print a model's compiled tape and its instruction counts", run_tape);

}  // namespace hfvox::cli
