// Turns the syntax tree of one object (and the objects it calls, inlined) into a tape.
#pragma once

#include "tape/tape.h"
#include "front/ast.h"
#include "hfvox/hfvox.h"

namespace hfvox::compile {

using tape::Tape;  // the layer below the compiler (tape/tape.h): what it writes

struct CompiledObject {
  Tape tape;
  ObjectInfo info;
  // "file:line:column: warning: ..." for calls that are valid but probably not what was meant
  // (each once, in source order).
  std::vector<std::string> warnings;
  // Iterations of the loops that ran at compile time (they read nothing of the point): spent
  // by every point before it starts, so they count against its step limit.
  std::int64_t steps_at_compile_time = 0;
};

// Throws CompileError: unknown names, wrong argument counts or types, constant indices out of
// range, assignments to x[] or a[], an object that calls itself, outputs the object lacks.
CompiledObject compile_object(const front::Program& program, const CompileOptions& options);

// The object compile_object would pick (options.object, else my_model, else the only one).
const front::ObjectDef& select_object(const front::Program& program, const std::string& wanted);

ObjectInfo object_info(const front::ObjectDef& o);

}  // namespace hfvox::compile
