/**
 * @file
 * @brief "Is this state inside the fitted range?": the continuum side's check of a state against
 *        closure.json's validity ranges. Evaluating outside warns once per variable and is counted.
 */
#pragma once

#include <cstddef>
#include <functional>
#include <map>
#include <string>

#include "bagnold/fitting/closure_file.h"

namespace bagnold::fitting {

class ClosureValidity {
 public:
  /// warn receives one message per variable, the first time a state leaves its range (default:
  /// std::cerr).
  explicit ClosureValidity(const Closure& closure, std::function<void(const std::string&)> warn = {});

  /// Checks one variable (a name of closure.validity; names without a range are always inside).
  /// Returns whether x is inside; counts and warns (once per variable) when not.
  bool check(const std::string& variable, double x);

  /// States found outside, per variable, and in all.
  std::size_t outside(const std::string& variable) const;
  std::size_t outside() const;
  std::size_t checked() const { return checked_; }

 private:
  std::string law_;
  std::map<std::string, ValidityRange> ranges_;
  std::map<std::string, std::size_t> outside_;
  std::function<void(const std::string&)> warn_;
  std::size_t checked_ = 0;
};

}  // namespace bagnold::fitting
