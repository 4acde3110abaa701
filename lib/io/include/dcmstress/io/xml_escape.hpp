#pragma once
/// @file
/// Escaping of text for XML documents (SVG plots, JUnit reports).

#include <string>
#include <string_view>

namespace dcmstress::io {

/// `text` with <, >, & and " replaced by their entities, safe in element text and in attribute values.
std::string xml_escape(std::string_view text);

}  // namespace dcmstress::io
