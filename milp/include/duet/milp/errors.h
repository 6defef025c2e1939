// duet — exception types of the milp engine (DESIGN §4.2: misuse and bad input
// throw; what an algorithm concluded is a Result::status, never an exception).
#pragma once

#include <string>

#include "duet/base/error.h"

namespace duet::milp {

/// An inconsistent model or invalid argument given to a solver.
class ModelError : public duet::InputError {
 public:
  using duet::InputError::InputError;
};

/// A file that cannot be read: the message names the file, line and token.
class ParseError : public duet::InputError {
 public:
  using duet::InputError::InputError;
};

}  // namespace duet::milp
