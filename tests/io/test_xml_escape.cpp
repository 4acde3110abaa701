// XML escaping: <, >, & and " become entities and nothing else changes, so
// the text is safe in element text and in attribute values; and the
// well-formedness check the SVG and JUnit tests use (tests/xml_well_formed.hpp)
// does refuse unescaped text.

#include <catch2/catch.hpp>

#include <string>

#include "../xml_well_formed.hpp"
#include "dcmstress/io/xml_escape.hpp"

using dcmstress::io::xml_escape;
using dcmstress::test::xml_problem;

TEST_CASE("xml_escape replaces <, >, & and \" by their entities", "[xml_escape]") {
  CHECK(xml_escape(R"(a<b & "c">)") == "a&lt;b &amp; &quot;c&quot;&gt;");
  CHECK(xml_escape("&amp;") == "&amp;amp;");  // escaped again, not taken for an entity
  CHECK(xml_escape("plain text, 0.5 m/s; 'quoted' \xC2\xB0") == "plain text, 0.5 m/s; 'quoted' \xC2\xB0");
  CHECK(xml_escape("") == "");
  CHECK(xml_escape(std::string("a\0b", 3)) == std::string("a\0b", 3));
}

TEST_CASE("escaped text is well formed in element text and attribute values", "[xml_escape]") {
  const std::string nasty = R"(</text><script>alert("x & y")</script>)";
  const std::string doc = "<svg a=\"" + xml_escape(nasty) + "\">\n<text>" + xml_escape(nasty) + "</text>\n</svg>\n";
  CHECK(xml_problem(doc).empty());
  CHECK(doc.find("<script") == std::string::npos);
}

TEST_CASE("the well-formedness check refuses raw text, unclosed and crossed elements", "[xml_escape]") {
  CHECK(xml_problem("<?xml version=\"1.0\"?>\n<a><b x=\"1\"/>&#176; &lt;</a>\n").empty());
  CHECK_FALSE(xml_problem("<a>x < y</a>").empty());
  CHECK_FALSE(xml_problem("<a>x > y</a>").empty());
  CHECK_FALSE(xml_problem("<a>x & y</a>").empty());
  CHECK_FALSE(xml_problem("<a t=\"<\"/>").empty());
  CHECK_FALSE(xml_problem("<a t=\"\"\"/>").empty());
  CHECK_FALSE(xml_problem("<a><b></a></b>").empty());
  CHECK_FALSE(xml_problem("<a>").empty());
  CHECK_FALSE(xml_problem("<a/><b/>").empty());
  CHECK_FALSE(xml_problem("").empty());
}
