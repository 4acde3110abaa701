#pragma once
/// @file
/// Test helper: a small well-formedness check of the XML documents the
/// project writes (SVG plots, JUnit reports), and a count of substrings.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace dcmstress::test {

/// How often `what` occurs in `text` (not overlapping).
inline std::size_t count_of(std::string_view text, std::string_view what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string_view::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

/// Why `xml` is not well formed, or "" if it is, as far as the project's documents go: an
/// optional `<?xml ...?>` declaration, then one root element whose elements nest and close,
/// attribute values in double quotes without '<', and text and values in which every '&'
/// starts an entity (`&lt;` `&gt;` `&amp;` `&quot;` `&#N;`). Stricter than XML in one way: a
/// raw '>' in text is refused too, so that user text that was not escaped shows up.
inline std::string xml_problem(std::string_view xml) {
  constexpr auto npos = std::string_view::npos;
  const auto at = [](std::size_t i) { return " at offset " + std::to_string(i); };
  const auto entity_ends = [&](std::size_t i) -> std::size_t {  // i: the '&'; npos if no entity starts there
    for (const std::string_view e : {"&lt;", "&gt;", "&amp;", "&quot;"})
      if (xml.substr(i, e.size()) == e) return i + e.size();
    std::size_t j = i + 1;
    if (j >= xml.size() || xml[j] != '#') return npos;
    for (++j; j < xml.size() && xml[j] >= '0' && xml[j] <= '9'; ++j) {
    }
    return j > i + 2 && j < xml.size() && xml[j] == ';' ? j + 1 : npos;
  };
  const auto is_name = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
           c == ':';
  };

  std::size_t i = 0;
  if (xml.starts_with("<?xml")) {
    i = xml.find("?>");
    if (i == npos) return "unterminated XML declaration";
    i += 2;
  }
  std::vector<std::string> open;
  bool root_closed = false;
  while (i < xml.size()) {
    const char c = xml[i];
    if (c == '&') {
      const std::size_t end = entity_ends(i);
      if (end == npos) return "a raw '&'" + at(i);
      i = end;
    } else if (c == '>') {
      return "a raw '>' in text" + at(i);
    } else if (c != '<') {
      if (open.empty() && c != '\n' && c != ' ') return "text outside the root element" + at(i);
      ++i;
    } else {
      if (root_closed) return "a second root element" + at(i);
      const bool closing = i + 1 < xml.size() && xml[i + 1] == '/';
      std::size_t j = i + (closing ? 2 : 1);
      const std::size_t name_start = j;
      while (j < xml.size() && is_name(xml[j])) ++j;
      const std::string name(xml.substr(name_start, j - name_start));
      if (name.empty()) return "a '<' that starts no tag" + at(i);
      bool quoted = false;
      for (; j < xml.size() && (quoted || xml[j] != '>'); ++j) {
        if (xml[j] == '"') quoted = !quoted;
        else if (quoted && xml[j] == '<') return "a '<' in an attribute value" + at(j);
        else if (xml[j] == '&') {
          if (!quoted || entity_ends(j) == npos) return "a raw '&' in a tag" + at(j);
        }
      }
      if (j >= xml.size()) return "an unterminated tag <" + name + at(i);
      const bool empty_element = xml[j - 1] == '/';
      if (closing) {
        if (open.empty() || open.back() != name) return "</" + name + "> closes no open <" + name + ">" + at(i);
        open.pop_back();
        root_closed = open.empty();
      } else if (empty_element) {
        root_closed = open.empty();
      } else {
        open.push_back(name);
      }
      i = j + 1;
    }
  }
  if (!open.empty()) return "<" + open.back() + "> is never closed";
  if (!root_closed) return "no root element";
  return {};
}

}  // namespace dcmstress::test
