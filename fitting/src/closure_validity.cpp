#include "bagnold/fitting/closure_validity.h"

#include <iostream>
#include <sstream>

namespace bagnold::fitting {

ClosureValidity::ClosureValidity(const Closure& closure, std::function<void(const std::string&)> warn)
    : law_(closure.law), ranges_(closure.validity), warn_(std::move(warn)) {
  if (!warn_) warn_ = [](const std::string& m) { std::cerr << "bagnold: warning: " << m << "\n"; };
}

bool ClosureValidity::check(const std::string& variable, double x) {
  ++checked_;
  const auto it = ranges_.find(variable);
  if (it == ranges_.end() || it->second.contains(x)) return true;
  if (outside_[variable]++ == 0) {
    std::ostringstream m;
    m << "closure " << law_ << " evaluated at " << variable << " = " << x << ", outside the fitted range ["
      << it->second.min << ", " << it->second.max << "] (warned once; further cases are counted)";
    warn_(m.str());
  }
  return false;
}

std::size_t ClosureValidity::outside(const std::string& variable) const {
  const auto it = outside_.find(variable);
  return it == outside_.end() ? 0 : it->second;
}

std::size_t ClosureValidity::outside() const {
  std::size_t n = 0;
  for (const auto& [name, count] : outside_) n += count;
  return n;
}

}  // namespace bagnold::fitting
