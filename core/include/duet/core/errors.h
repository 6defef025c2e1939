// duet — exception types of the core (DESIGN §4.2). Misuse and bad input throw;
// what an algorithm concluded is a Result::status value, never an exception.
#pragma once

#include <string>

#include "duet/base/error.h"

namespace duet::core {

/// A problem or solution file (or in-memory document) that cannot be accepted.
///
/// The message has the form `FILE: POINTER: what is wrong (value V)` where POINTER
/// is an RFC 6901 JSON pointer such as `/objects/3/radius` ("" for the whole
/// document). The parts are also available separately for programmatic use.
class InputError : public duet::InputError {
 public:
  InputError(std::string file, std::string pointer, std::string what, std::string value = {});

  const std::string& file() const noexcept { return file_; }
  /// JSON pointer of the offending field, or "" for the whole document.
  const std::string& pointer() const noexcept { return pointer_; }
  /// What is wrong, without file and pointer.
  const std::string& reason() const noexcept { return reason_; }
  /// The offending value as text (a JSON rendering), or "" when there is none.
  const std::string& value() const noexcept { return value_; }

 private:
  std::string file_;
  std::string pointer_;
  std::string reason_;
  std::string value_;
};

/// A model that violates an invariant of the core API (e.g. an object index out of
/// range in a Plan given to planCost).
class ModelError : public duet::InputError {
 public:
  using duet::InputError::InputError;
};

}  // namespace duet::core
