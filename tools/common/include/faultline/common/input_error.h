#pragma once
/// @file
/// The one exception type for bad input that the tools libraries throw: a file (trace,
/// parameters, scenario, URDF, record) malformed or missing, named by file and place.
/// The faultline program prints what() on one line and exits 1.

#include <stdexcept>

namespace faultline {

/// Bad input named by file and place (the message says where and what).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace faultline
