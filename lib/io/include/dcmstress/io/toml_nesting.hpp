#pragma once
/// @file
/// The nesting depth of a TOML text, measured by a scan of its characters
/// before it is parsed: a table header or a dotted key of k parts is k deep,
/// and every array or inline table that holds a value adds one. toml++
/// recurses (and its tables nest) once per level, so a text of 50,000 levels
/// would overflow the stack; this scan does not recurse.

#include <cstddef>
#include <filesystem>
#include <string_view>

namespace dcmstress::io {

/// Checks that no value of `text` is nested deeper than `max_depth`.
/// Text that is not valid TOML is left to the parser (the scan never fails on it otherwise).
/// @throws dcmstress::InputError "file:line: nesting depth over N ...".
void check_toml_nesting(std::string_view text, const std::filesystem::path& file, std::size_t max_depth);

}  // namespace dcmstress::io
