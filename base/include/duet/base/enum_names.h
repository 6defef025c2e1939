// duet — one way to print and parse an enum (DESIGN §4.9).
//
// An enum that is printed (JSON, CSV, log lines) or parsed (CLI option values, file
// fields) declares, next to its definition and in its own namespace, one function
//
//     constexpr auto enumNames(MyEnum) {
//       return duet::EnumNames<MyEnum, 2>{{{MyEnum::kFirst, "first"}, {MyEnum::kSecond, "second"}}};
//     }
//
// that returns its table of {value, name} pairs. The argument is only a tag: the
// table is found by argument-dependent lookup, so duet::toString and duet::parseEnum
// work for every enum of every module without one function per enum:
//
//     duet::toString(MyEnum::kFirst)          -> "first"   (std::string_view)
//     duet::parseEnum<MyEnum>("second")       -> MyEnum::kSecond
//     duet::parseEnum<MyEnum>("third")        -> std::nullopt
//
// The names are the external spelling (snake_case, as written in files and on the
// command line) and are part of the file formats: renaming an enumerator never changes
// them. Every name is a string literal, so toString(e).data() is NUL-terminated
// (printf's %s may take it). Each table lists every enumerator exactly once (tests/base/enum_names_test.cpp
// checks this for every table). A linear scan is used: the tables have a handful of
// entries.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace duet {

/// One row of an enum's name table.
template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

/// The table type an enum's enumNames() returns: N rows, one per enumerator.
template <class E, std::size_t N>
using EnumNames = std::array<EnumName<E>, N>;

/// E has a name table (an enumNames(E) found by argument-dependent lookup).
template <class E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) {
  { enumNames(e)[0].name } -> std::convertible_to<std::string_view>;
};

/// The table of E (all {value, name} rows, in declaration order).
template <NamedEnum E>
constexpr auto enumTable() {
  return enumNames(E{});
}

/// The name of `value`; "unknown" for a value outside the table (a cast integer).
template <NamedEnum E>
constexpr std::string_view toString(E value) {
  for (const auto& row : enumNames(value)) {
    if (row.value == value) return row.name;
  }
  return "unknown";
}

/// The enumerator whose name is `name` (exact, case-sensitive), or nullopt.
template <NamedEnum E>
constexpr std::optional<E> parseEnum(std::string_view name) {
  for (const auto& row : enumNames(E{})) {
    if (row.name == name) return row.value;
  }
  return std::nullopt;
}

/// All names of E in table order, e.g. for a CLI option's allowed values.
template <NamedEnum E>
std::vector<std::string> enumNameList() {
  std::vector<std::string> names;
  for (const auto& row : enumNames(E{})) names.emplace_back(row.name);
  return names;
}

/// "a, b, c": the names of E for an error message.
template <NamedEnum E>
std::string enumNameJoined(std::string_view separator = ", ") {
  std::string out;
  for (const auto& row : enumNames(E{})) {
    if (!out.empty()) out += separator;
    out += row.name;
  }
  return out;
}

}  // namespace duet
