// Builds a tape over virtual registers, folding constants and merging equal instructions as it
// goes (common-subexpression elimination, scoped to the branch or loop being built), then
// removes what the wanted outputs do not need (dead-code elimination) and assigns physical
// registers (linear scan, so a batch's working set stays small).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "tape/tape.h"

namespace hfvox::compile {

// The tape is the layer below the compiler (tape/tape.h): the compiler writes it.
using tape::Instr;
using tape::LibArg;
using tape::Op;
using tape::Tape;

class Builder {
 public:
  explicit Builder(bool optimize) : optimize_(optimize) { scopes_.emplace_back(); }

  bool optimizing() const { return optimize_; }

  int constant(double v);
  int input(int d);  // x[d+1]
  std::optional<double> constant_value(int vreg) const;
  bool is_boolean(int vreg) const;  // known to hold exactly 0 or 1

  // Appends an instruction (its dst is assigned here) and returns its result register; may
  // instead return a constant or an earlier equal result.
  int emit(Instr in);
  // A library call whose in-out arrays get fresh registers, returned in `outs`.
  int emit_call(Instr in, int out_count, std::vector<int>& outs);
  // Instructions without a result: IndexCheck, control flow.
  void emit_effect(Instr in);

  int new_label() { return label_count_++; }
  void place_label(int label);

  void push_scope() { scopes_.emplace_back(); }
  void pop_scope() { scopes_.pop_back(); }

  struct LoopInfo {
    int top_label, exit_label;
    std::vector<int> carried;  // carried registers and the loop's active mask
  };
  void add_loop(LoopInfo loop) { loops_.push_back(std::move(loop)); }

  // Optimizes for these outputs and lays out the tape.
  Tape finish(const std::vector<int>& outputs);

  // Where the tape is now, and a way back to it: what was emitted after the mark is dropped
  // (with the loops it added). For an attempt that may fail (a loop run at compile time), whose
  // instructions must be emitted in a scope opened after the mark.
  struct Mark {
    std::size_t code, loops, scopes;
  };
  Mark mark() const { return {code_.size(), loops_.size(), scopes_.size()}; }
  // Also drops the scopes opened since the mark (an error may have left some open), and with
  // them every common subexpression of the dropped instructions.
  void rewind(const Mark& m) {
    code_.resize(m.code);
    loops_.resize(m.loops);
    scopes_.resize(m.scopes);
  }

  int emitted_count() const;  // instructions so far, without labels
  std::size_t code_size() const { return code_.size(); }  // the same with labels, at no cost

 private:
  int new_vreg(bool boolean = false);
  std::optional<int> fold(const Instr& in);
  std::string cse_key(const Instr& in) const;
  void eliminate_dead_code(const std::vector<int>& outputs);
  std::vector<int> loop_of_instructions() const;

  // finish()'s phases, in order.
  struct LiveRanges {
    static constexpr int kForever = 1 << 30;  // an output: read after the last instruction
    std::vector<int> def, last;               // per virtual register: instruction indices
  };
  void optimize(const std::vector<int>& outputs);
  LiveRanges live_ranges(const std::vector<int>& outputs) const;
  std::vector<int> assign_registers(const LiveRanges& live, Tape& tape) const;
  void lay_out(const std::vector<int>& phys, Tape& tape);

  bool optimize_;
  std::vector<Instr> code_;
  int vreg_count_ = 0;
  int label_count_ = 0;
  std::vector<std::optional<double>> const_of_;
  std::vector<bool> boolean_;
  std::vector<int> input_of_;  // vreg -> input dimension or -1
  std::unordered_map<std::uint64_t, int> constants_;
  std::vector<int> inputs_;
  std::vector<std::unordered_map<std::string, int>> scopes_;
  std::vector<LoopInfo> loops_;
};

}  // namespace hfvox::compile
