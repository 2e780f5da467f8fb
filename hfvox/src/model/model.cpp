// hfvox::Model: parse, compile, and hand out evaluators.
#include <utility>

#include "compile/compiler.h"
#include "eval/batch_evaluator.h"
#include "eval/interval_evaluator.h"
#include "eval/region_tape.h"
#include "front/parser.h"
#include "hfvox/hfvox.h"

namespace hfvox {

namespace {
std::string format_error(const std::string& file, int line, int column, const std::string& message) {
  if (line <= 0) return file + ": error: " + message;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": error: " + message;
}
}  // namespace

CompileError::CompileError(std::string file, int line, int column, const std::string& message)
    : std::runtime_error(format_error(file, line, column, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      message_(message) {}

std::vector<ObjectInfo> list_objects(std::string_view source, const std::string& file_name) {
  front::Program p = front::parse(source, file_name);
  std::vector<ObjectInfo> out;
  for (const auto& o : p.objects) out.push_back(compile::object_info(o));
  return out;
}

struct Model::Impl {
  std::shared_ptr<tape::CompiledModel> compiled;
  std::vector<std::string> warnings;
};

Model::Model(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Model::Model(Model&&) noexcept = default;
Model& Model::operator=(Model&&) noexcept = default;
Model::~Model() = default;

Model Model::compile(std::string_view source, const std::string& file_name, const CompileOptions& options) {
  front::Program p = front::parse(source, file_name);
  for (size_t i = 0; i < p.objects.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (p.objects[i].name == p.objects[j].name)
        throw CompileError(file_name, p.objects[i].pos.line, p.objects[i].pos.column,
                           "object '" + p.objects[i].written_name + "' is defined twice");
  compile::CompiledObject c = compile::compile_object(p, options);
  auto m = std::make_shared<tape::CompiledModel>();
  m->tape = std::move(c.tape);
  m->info = c.info;
  m->max_steps = options.max_steps - c.steps_at_compile_time;
  m->noise = std::make_unique<lib::NoiseTables>(options.noise_seed);
  auto impl = std::make_unique<Impl>();
  impl->compiled = std::move(m);
  impl->warnings = std::move(c.warnings);
  return Model(std::move(impl));
}

const std::vector<std::string>& Model::warnings() const { return impl_->warnings; }

const ObjectInfo& Model::info() const { return impl_->compiled->info; }
int Model::output_count() const { return static_cast<int>(impl_->compiled->tape.outputs.size()); }

namespace {
TapeStats stats_of(const tape::Tape& t) {
  TapeStats s;
  s.instructions = t.instruction_count();
  s.registers = t.register_count;
  int calls = 0;
  for (const auto& in : t.code) calls += in.op == tape::Op::LibCall;
  s.library_calls = calls;
  return s;
}
}  // namespace

TapeStats Model::stats() const { return stats_of(impl_->compiled->tape); }

TapeStats region_stats(const RegionTape& tape) { return stats_of(tape.tape); }

std::string Model::disassemble() const { return impl_->compiled->tape.disassemble(); }

std::unique_ptr<Evaluator> Model::make_evaluator() const {
  return std::make_unique<eval::BatchEvaluator>(impl_->compiled);
}

std::unique_ptr<IntervalEvaluator> Model::make_interval_evaluator() const {
  return std::make_unique<eval::IntervalTapeEvaluator>(impl_->compiled);
}

}  // namespace hfvox
