// Calls a library function the way the interpreter does: looked up by its lower-case name,
// arguments laid out as ArrayRefs, errors collected in a CallContext.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "lib/library.h"
#include "lib/noise.h"

namespace hfvox::lib::testing {

inline const NoiseTables& default_noise() {
  static const NoiseTables tables;
  return tables;
}

class Call {
 public:
  explicit Call(std::string_view name, const NoiseTables& noise = default_noise())
      : name_(name), f_(find_function(name)), ctx_(&noise) {}

  Call& scalar(double v) {
    args_.push_back({v});
    return *this;
  }
  Call& array(std::vector<double> v) {
    args_.push_back(std::move(v));
    return *this;
  }

  // The compile-time size check's verdict (nullptr: accepted).
  const char* check() const {
    if (!f_->check) return nullptr;
    std::vector<int> sizes;
    for (const auto& a : args_) sizes.push_back(static_cast<int>(a.size()));
    return f_->check(sizes.data(), static_cast<int>(sizes.size()));
  }

  // Runs the function on the arguments given so far (they stay, so in/out arrays can be read).
  double run() {
    if (f_ == nullptr) {
      ADD_FAILURE() << "no library function named " << name_;
      return 0.0;
    }
    if (const char* why = check()) ADD_FAILURE() << name_ << " rejected its argument sizes: " << why;
    refs_.clear();
    for (auto& a : args_) refs_.push_back({a.data(), static_cast<int>(a.size())});
    ctx_.clear();
    return f_->fn(refs_.data(), static_cast<int>(refs_.size()), ctx_);
  }

  const std::vector<double>& arg(int i) const { return args_[i]; }
  std::vector<double>& mutable_arg(int i) { return args_[i]; }
  bool raised() const { return ctx_.raised(); }
  ErrorKind error_kind() const { return ctx_.kind(); }
  std::string error() const { return ctx_.raised() ? ctx_.what() : ""; }

 private:
  std::string name_;
  const Function* f_;
  CallContext ctx_;
  std::vector<std::vector<double>> args_;
  std::vector<ArrayRef> refs_;
};

}  // namespace hfvox::lib::testing
