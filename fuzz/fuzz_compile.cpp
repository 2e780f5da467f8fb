// Fuzz target: the HyperFun front end and compiler on arbitrary bytes.
//
// Property: for any source text, list_objects and Model::compile either succeed or throw
// hfvox::CompileError (a message naming file:line:column); nothing else escapes, nothing
// crashes, and ASan/UBSan see no undefined behaviour. A compiled model must also disassemble.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "hfvox/hfvox.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view source(reinterpret_cast<const char*>(data), size);
  try {
    hfvox::list_objects(source, "fuzz.hf");
  } catch (const hfvox::CompileError&) {
  }
  for (bool optimize : {true, false}) {
    hfvox::CompileOptions options;
    options.optimize = optimize;
    options.outputs.s = {1};  // also compile s[1] when the object has it (else a CompileError)
    try {
      const hfvox::Model model = hfvox::Model::compile(source, "fuzz.hf", options);
      (void)model.disassemble();
    } catch (const hfvox::CompileError&) {
    }
    options.outputs.s.clear();
    try {
      const hfvox::Model model = hfvox::Model::compile(source, "fuzz.hf", options);
      (void)model.stats();
    } catch (const hfvox::CompileError&) {
    }
  }
  return 0;
}
