#pragma once
/// @file
/// The element structure of an XML text, checked by a scan that does not
/// recurse before an XML parser sees it (urdfdom's TinyXML recurses once per
/// nested element and reports no line): every tag closed by its own name,
/// the nesting depth and the element count bounded, comments, CDATA and
/// processing instructions closed, no DOCTYPE (no entity definitions). Each
/// violation is an error naming its line.

#include <filesystem>
#include <string_view>

#include "dcmstress/io/input_limits.hpp"

namespace dcmstress::io {

/// Checks the size, lines and element structure of `text` against `limits`.
/// @throws dcmstress::InputError "file:line: what (allowed: ...)".
void check_xml_outline(std::string_view text, const std::filesystem::path& file, const InputLimits& limits);

}  // namespace dcmstress::io
