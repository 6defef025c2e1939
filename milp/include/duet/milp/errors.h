// duet — exception types of the milp engine (DESIGN §4.2: misuse and bad input
// throw; what an algorithm concluded is a Result::status, never an exception).
#pragma once

#include <stdexcept>
#include <string>

namespace duet::milp {

/// An inconsistent model or invalid argument given to a solver.
class ModelError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A file that cannot be read: the message names the file, line and token.
class ParseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace duet::milp
