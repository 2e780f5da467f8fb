#include "compile/builder.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "tape/kernels.h"

namespace hfvox::compile {

namespace {

std::uint64_t bits_of(double v) {
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

}  // namespace

int Builder::new_vreg(bool boolean) {
  const_of_.emplace_back();
  boolean_.push_back(boolean);
  input_of_.push_back(-1);
  return vreg_count_++;
}

int Builder::constant(double v) {
  auto it = constants_.find(bits_of(v));
  if (it != constants_.end()) return it->second;
  int r = new_vreg(v == 0.0 || v == 1.0);
  const_of_[r] = v;
  constants_.emplace(bits_of(v), r);
  return r;
}

int Builder::input(int d) {
  while (static_cast<int>(inputs_.size()) <= d) {
    int r = new_vreg();
    input_of_[r] = static_cast<int>(inputs_.size());
    inputs_.push_back(r);
  }
  return inputs_[d];
}

std::optional<double> Builder::constant_value(int vreg) const {
  if (vreg < 0 || vreg >= vreg_count_) return std::nullopt;
  return const_of_[vreg];
}

bool Builder::is_boolean(int vreg) const { return vreg >= 0 && vreg < vreg_count_ && boolean_[vreg]; }

std::optional<int> Builder::fold(const Instr& in) {
  if (!optimize_ || !in.pure) return std::nullopt;
  switch (in.op) {
    case Op::LibCall: case Op::ArrayRead: case Op::IndexCheck: case Op::PickStore:
      return std::nullopt;
    default: break;
  }
  // Algebra that holds exactly: selections with a known condition, masks with a known side.
  auto cv = [&](int r) { return constant_value(r); };
  if (in.op == Op::Select) {
    if (auto k = cv(in.a)) return *k != 0.0 ? in.b : in.c;
    if (in.b == in.c) return in.b;
  }
  if (in.op == Op::MaskAnd) {
    if (auto k = cv(in.a)) return *k != 0.0 ? in.b : constant(0.0);
    if (auto k = cv(in.b)) return *k != 0.0 ? in.a : constant(0.0);
  }
  if (in.op == Op::Truthy && is_boolean(in.a)) return in.a;
  // Everything else: when every operand is a constant, run the instruction itself on one point.
  int regs[3] = {in.a, in.b, in.c};
  double vals[4][tape::kLaneMultiple] = {};
  Instr t = in;
  t.guard = -1;
  for (int k = 0; k < 3; ++k) {
    if (regs[k] < 0) continue;
    auto v = cv(regs[k]);
    if (!v) return std::nullopt;
    for (double& x : vals[k]) x = *v;
  }
  t.a = in.a >= 0 ? 0 : -1;
  t.b = in.b >= 0 ? 1 : -1;
  t.c = in.c >= 0 ? 2 : -1;
  t.dst = 3;
  std::uint32_t err[tape::kLaneMultiple] = {};
  lib::CallContext ctx(nullptr);
  tape::run_instruction(t, &vals[0][0], tape::kLaneMultiple, tape::kLaneMultiple, 1, err, ctx, nullptr);
  if (err[0] != 0) return std::nullopt;  // left for run time, where it is counted per point
  return constant(vals[3][0]);
}

std::string Builder::cse_key(const Instr& in) const {
  std::string k;
  auto put = [&](const void* p, size_t n) { k.append(static_cast<const char*>(p), n); };
  put(&in.op, sizeof in.op);
  put(&in.a, sizeof in.a);
  put(&in.b, sizeof in.b);
  put(&in.c, sizeof in.c);
  put(&in.imm, sizeof in.imm);
  for (int r : in.list) put(&r, sizeof r);
  if (in.op == Op::LibCall) {
    put(&in.fn, sizeof in.fn);
    for (const LibArg& a : in.lib_args) {
      put(&a.first, sizeof a.first);
      put(&a.size, sizeof a.size);
      for (double v : a.constant) put(&v, sizeof v);
    }
  }
  return k;
}

int Builder::emit(Instr in) {
  if (auto f = fold(in)) return *f;
  std::string key;
  if (optimize_ && in.pure) {
    key = cse_key(in);
    for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s) {
      auto it = s->find(key);
      if (it != s->end()) return it->second;
    }
  }
  in.dst = new_vreg(tape::op_is_boolean(in.op));
  if (optimize_ && in.pure) scopes_.back().emplace(std::move(key), in.dst);
  code_.push_back(std::move(in));
  return code_.back().dst;
}

int Builder::emit_call(Instr in, int out_count, std::vector<int>& outs) {
  if (out_count == 0) {
    outs.clear();
    return emit(std::move(in));
  }
  in.pure = false;
  in.dst = new_vreg();
  in.outs.clear();
  for (int k = 0; k < out_count; ++k) in.outs.push_back(new_vreg());
  outs = in.outs;
  code_.push_back(std::move(in));
  return code_.back().dst;
}

void Builder::emit_effect(Instr in) {
  in.pure = false;
  code_.push_back(std::move(in));
}

void Builder::place_label(int label) {
  Instr in;
  in.op = Op::Label;
  in.imm = label;
  in.pure = false;
  code_.push_back(in);
}

int Builder::emitted_count() const {
  int n = 0;
  for (const Instr& in : code_) n += in.op != Op::Label;
  return n;
}

// The loop each loop label, LoopCond and Jump belongs to (an index into loops_), by position
// between the loop's labels; -1 for every other instruction.
std::vector<int> Builder::loop_of_instructions() const {
  std::map<int, size_t> loop_of_label;  // top and exit labels -> loop index
  for (size_t l = 0; l < loops_.size(); ++l) {
    loop_of_label[loops_[l].top_label] = l;
    loop_of_label[loops_[l].exit_label] = l;
  }
  std::vector<int> loop_index(code_.size(), -1);
  std::vector<int> stack;
  for (size_t i = 0; i < code_.size(); ++i) {
    const Instr& in = code_[i];
    if (in.op == Op::Label) {
      auto it = loop_of_label.find(in.imm);
      if (it != loop_of_label.end()) {
        int l = static_cast<int>(it->second);
        loop_index[i] = l;
        if (loops_[l].top_label == in.imm) stack.push_back(l);
        else stack.pop_back();
      }
    } else if ((in.op == Op::LoopCond || in.op == Op::Jump) && !stack.empty()) {
      loop_index[i] = stack.back();
    }
  }
  return loop_index;
}

void Builder::eliminate_dead_code(const std::vector<int>& outputs) {
  // Least fixed point: an instruction is live when it produces a live register; loop control
  // is live when a register the loop carries is live; if-regions stay (dropped below when empty).
  std::vector<char> live_reg(vreg_count_, 0), live(code_.size(), 0);
  for (int r : outputs) live_reg[r] = 1;
  const std::vector<int> loop_index = loop_of_instructions();
  auto loop_live = [&](int l) {
    for (int r : loops_[l].carried)
      if (live_reg[r]) return true;
    return false;
  };
  bool changed = true;
  while (changed) {
    changed = false;
    for (size_t j = code_.size(); j-- > 0;) {
      if (live[j]) continue;
      const Instr& in = code_[j];
      bool is_live = false;
      switch (in.op) {
        case Op::Label:
          is_live = loop_index[j] < 0 || loop_live(loop_index[j]);
          break;
        case Op::JumpIfNone:
          is_live = true;
          break;
        case Op::LoopCond:
        case Op::Jump:
          is_live = loop_index[j] >= 0 && loop_live(loop_index[j]);
          break;
        case Op::CarryUpdate:
          is_live = live_reg[in.dst] != 0;
          break;
        case Op::IndexCheck:
          for (int r : in.outs) is_live = is_live || live_reg[r];
          break;
        default:
          is_live = in.dst >= 0 && live_reg[in.dst];
          for (int r : in.outs) is_live = is_live || live_reg[r];
          break;
      }
      if (!is_live) continue;
      live[j] = 1;
      changed = true;
      for_each_read(in, [&](int r) { live_reg[r] = 1; });
    }
  }
  std::vector<Instr> kept;
  for (size_t j = 0; j < code_.size(); ++j)
    if (live[j]) kept.push_back(std::move(code_[j]));
  // Drop if-regions left empty: JumpIfNone L immediately followed by Label L.
  std::vector<Instr> out;
  for (size_t j = 0; j < kept.size(); ++j) {
    if (kept[j].op == Op::JumpIfNone && j + 1 < kept.size() && kept[j + 1].op == Op::Label &&
        kept[j + 1].imm == kept[j].imm) {
      ++j;
      continue;
    }
    out.push_back(std::move(kept[j]));
  }
  code_ = std::move(out);
}

Tape Builder::finish(const std::vector<int>& outputs) {
  if (optimize_) optimize(outputs);
  const LiveRanges live = live_ranges(outputs);
  Tape tape;
  const std::vector<int> phys = assign_registers(live, tape);
  lay_out(phys, tape);
  for (int r : outputs) tape.outputs.push_back(phys[r]);
  code_.clear();
  return tape;
}

void Builder::optimize(const std::vector<int>& outputs) {
  // Removing an empty region can make its mask dead: repeat until nothing changes.
  size_t before;
  do {
    before = code_.size();
    eliminate_dead_code(outputs);
  } while (code_.size() != before);
}

// Live ranges over the final order; a register read inside a loop but defined before it stays
// alive to the end of the loop (the loop body reads it again on every iteration).
Builder::LiveRanges Builder::live_ranges(const std::vector<int>& outputs) const {
  const int n = static_cast<int>(code_.size());
  LiveRanges live;
  live.def.assign(vreg_count_, -1);
  live.last.assign(vreg_count_, -1);
  std::vector<int>& def = live.def;
  std::vector<int>& last = live.last;
  std::map<int, int> label_pos;
  for (int i = 0; i < n; ++i) {
    const Instr& in = code_[i];
    if (in.op == Op::Label) label_pos[in.imm] = i;
    for_each_read(in, [&](int r) { last[r] = std::max(last[r], i); });
    if (in.dst >= 0 && in.op != Op::CarryUpdate && def[in.dst] < 0) def[in.dst] = i;
    for (int r : in.outs)
      if (def[r] < 0) def[r] = i;
  }
  // Every register read is a constant, an input or written somewhere: a tape that reads one
  // nothing writes is the builder's own bug, refused here rather than run on garbage.
  auto defined = [&](int r) { return def[r] >= 0 || const_of_[r].has_value() || input_of_[r] >= 0; };
  for (const Instr& in : code_)
    for_each_read(in, [&](int r) {
      if (!defined(r)) throw std::logic_error("compile: internal error: register " + std::to_string(r) + " is read but never written");
    });
  for (int r : outputs)
    if (!defined(r)) throw std::logic_error("compile: internal error: output register " + std::to_string(r) + " is never written");
  for (int r : outputs) last[r] = LiveRanges::kForever;
  for (const LoopInfo& l : loops_) {
    auto t = label_pos.find(l.top_label), e = label_pos.find(l.exit_label);
    if (t == label_pos.end() || e == label_pos.end()) continue;
    for (int i = t->second; i <= e->second; ++i)
      for_each_read(code_[i], [&](int r) {
        if (def[r] < t->second) last[r] = std::max(last[r], e->second);
      });
  }
  return live;
}

// Physical registers by linear scan: constants that something reads, then the inputs, then the
// temporaries, each reusing a register whose value is no longer read. Fills the tape's constants,
// inputs and register count; returns the physical register of every virtual one (-1: none).
std::vector<int> Builder::assign_registers(const LiveRanges& live, Tape& tape) const {
  const int n = static_cast<int>(code_.size());
  const std::vector<int>& def = live.def;
  const std::vector<int>& last = live.last;
  std::vector<int> phys(vreg_count_, -1);
  int next = 0;
  for (int r = 0; r < vreg_count_; ++r)
    if (const_of_[r] && last[r] >= 0) {
      phys[r] = next++;
      tape.constants.emplace_back(phys[r], *const_of_[r]);
    }
  for (int r : inputs_) {
    phys[r] = next++;
    tape.inputs.push_back(phys[r]);
  }
  std::vector<int> free_regs;
  std::vector<std::vector<int>> release_at(n);
  for (int r = 0; r < vreg_count_; ++r)
    if (phys[r] < 0 && def[r] >= 0 && last[r] != LiveRanges::kForever)
      release_at[std::max(def[r], last[r])].push_back(r);
  auto allocate = [&](int r) {
    if (phys[r] >= 0) return;
    if (!free_regs.empty()) {
      phys[r] = free_regs.back();
      free_regs.pop_back();
    } else {
      phys[r] = next++;
    }
  };
  for (int i = 0; i < n; ++i) {
    const Instr& in = code_[i];
    if (in.dst >= 0 && in.op != Op::CarryUpdate && def[in.dst] == i) allocate(in.dst);
    for (int r : in.outs)
      if (def[r] == i) allocate(r);
    for (int r : release_at[i]) free_regs.push_back(phys[r]);
  }
  tape.register_count = next;
  return phys;
}

// Moves the instructions onto the tape: registers become physical ones, labels become the
// indices of the instructions that follow them, and the library calls' scratch is sized.
void Builder::lay_out(const std::vector<int>& phys, Tape& tape) {
  auto map = [&](int& r) {
    if (r >= 0) r = phys[r];
  };
  std::map<int, int> target;
  int index = 0;
  for (const Instr& in : code_) {
    if (in.op == Op::Label) target[in.imm] = index;
    else ++index;
  }
  for (Instr& in : code_) {
    if (in.op == Op::Label) continue;
    map(in.dst);
    map(in.a);
    map(in.b);
    map(in.c);
    map(in.guard);
    for (int& r : in.list) map(r);
    for (int& r : in.outs) map(r);
    if (in.op == Op::IndexCheck) in.outs.clear();
    if (in.op == Op::JumpIfNone || in.op == Op::LoopCond || in.op == Op::Jump) in.imm = target.at(in.imm);
    if (in.op == Op::LibCall) {
      int gathered = 0;
      for (const LibArg& a : in.lib_args)
        if (!a.is_constant || a.in_out) gathered += a.size;
      tape.lib_scratch = std::max(tape.lib_scratch, gathered);
    }
    tape.code.push_back(std::move(in));
  }
}

}  // namespace hfvox::compile
