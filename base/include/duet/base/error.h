// duet — the exception base every duet error derives from (DESIGN §4.2).
//
//   duet::Error            catch this to catch anything duet throws on purpose
//   ├─ duet::InputError    what the caller gave cannot be accepted: a file (its name,
//   │                      field and value are in the message), an option value, an
//   │                      argument that breaks a documented precondition
//   └─ duet::InternalError an invariant inside duet broke: a bug, please report it
//
// Module errors derive from one of these (core::InputError, core::ModelError,
// milp::ModelError, milp::ParseError, geometry::GeometryError, ...), so a user can catch
// the module's type, the kind, or duet::Error. What an algorithm concluded (optimal,
// infeasible, time limit, no path) is never an exception: it is a Result::status value.
#pragma once

#include <stdexcept>
#include <string>

namespace duet {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input: a file, a field, a value or an argument the caller gave.
class InputError : public Error {
 public:
  using Error::Error;
};

/// A broken internal invariant (a bug in duet).
class InternalError : public Error {
 public:
  using Error::Error;
};

}  // namespace duet
