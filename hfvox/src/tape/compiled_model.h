// A compiled model as every evaluator reads it: the tape, the object's shape, the loop bound and
// the noise tables. Built once by hfvox::Model (model/model.cpp), shared and immutable; each
// evaluator (eval/) keeps its own scratch memory beside it.
#pragma once

#include <cstdint>
#include <memory>

#include "hfvox/hfvox.h"
#include "lib/noise.h"
#include "tape/tape.h"

namespace hfvox::tape {

struct CompiledModel {
  Tape tape;
  ObjectInfo info;
  std::int64_t max_steps = 0;
  std::unique_ptr<lib::NoiseTables> noise;
};

}  // namespace hfvox::tape
