// Inputs are bounded before they are parsed: a TOML text nested deeper than
// kTomlLimits (a table header, a dotted key, inline tables or arrays of
// 50,000 levels) and an XML text of 100,000 nested elements are located
// InputErrors, not a stack overflow; so are too long lines, too large texts
// and malformed XML tags; every file committed in campaigns/ and robots/ is
// within the limits.

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "../input_error_message.hpp"
#include "dcmstress/io/input_limits.hpp"
#include "dcmstress/io/strict_toml_table.hpp"
#include "dcmstress/io/text_file.hpp"
#include "dcmstress/io/toml_nesting.hpp"
#include "dcmstress/io/xml_outline.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using dcmstress::io::check_toml_nesting;
using dcmstress::io::check_xml_outline;
using dcmstress::io::kTomlLimits;
using dcmstress::io::kUrdfLimits;
using dcmstress::io::parse_toml;
using dcmstress::test::input_error_message;

namespace {

std::string repeated(const std::string& part, std::size_t n) {
  std::string text;
  for (std::size_t k = 0; k < n; ++k) text += part;
  return text;
}

std::string dotted(std::size_t parts) {
  std::string key = "a";
  for (std::size_t k = 1; k < parts; ++k) key += ".a";
  return key;
}

}  // namespace

TEST_CASE("a TOML text nested 50,000 deep is an error naming its line, not a crash", "[input_limits]") {
  // 50,000 key parts make a line too long for parse_toml; the nesting scan alone finds the depth.
  const std::string header = "x = 1\n[" + dotted(50000) + "]\n";
  CHECK_THAT(input_error_message([&] { parse_toml(header, "deep.toml"); }),
             StartsWith("deep.toml:2: the line has 100001 characters (allowed: at most 10000)"));
  CHECK_THAT(input_error_message([&] { check_toml_nesting(header, "deep.toml", 32); }),
             StartsWith("deep.toml:2: nesting depth over 32"));
  const std::string key = "x = 1\ny = 2\n" + dotted(50000) + " = 1\n";
  CHECK_THAT(input_error_message([&] { check_toml_nesting(key, "deep.toml", 32); }),
             StartsWith("deep.toml:3: nesting depth"));
  const std::string inline_tables = "x = " + repeated("{a = ", 50000) + "1" + repeated("}", 50000) + "\n";
  CHECK_THAT(input_error_message([&] { check_toml_nesting(inline_tables, "deep.toml", 32); }),
             StartsWith("deep.toml:1: nesting depth"));
  // Within the line length: 4,000 key parts, and 50,000 arrays one a line.
  const std::string short_header = "x = 1\n[" + dotted(4000) + "]\n";
  CHECK_THAT(input_error_message([&] { parse_toml(short_header, "deep.toml"); }),
             StartsWith("deep.toml:2: nesting depth over 32 (tables, dotted key parts, arrays and inline tables; "
                        "allowed: at most 32 levels)"));
  const std::string short_key = "[a]\n" + dotted(4000) + " = 1\n";
  CHECK_THAT(input_error_message([&] { parse_toml(short_key, "deep.toml"); }),
             StartsWith("deep.toml:2: nesting depth"));
  const std::string arrays = "x = [\n" + repeated("[\n", 50000) + repeated("]\n", 50000) + "]\n";
  CHECK_THAT(input_error_message([&] { parse_toml(arrays, "deep.toml"); }), StartsWith("deep.toml:32: nesting depth"));
  const std::string inline_short = "x = " + repeated("{a = ", 1000) + "1" + repeated("}", 1000) + "\n";
  CHECK_THAT(input_error_message([&] { parse_toml(inline_short, "deep.toml"); }),
             StartsWith("deep.toml:1: nesting depth"));
  const std::string array_tables = "[[" + dotted(40) + "]]\n";
  CHECK_THAT(input_error_message([&] { parse_toml(array_tables, "deep.toml"); }),
             StartsWith("deep.toml:1: nesting depth"));
}

TEST_CASE("the nesting scan counts keys, not the dots of numbers or strings", "[input_limits]") {
  const std::string floats = "[push]\nx = [" + repeated("0.5, ", 1000) + "1.5]\ns = \"" + repeated("a.", 500) +
                             "\"\n'q.u.o.t.e.d' = 1\n" + "m = '''\n" + repeated("[{", 100) + "\n'''\n" +
                             "p = [[0.1, 0.2], [0.3, 0.4]] # " + repeated("[", 100) + "\n" + dotted(31) + " = 1\n";
  CHECK_NOTHROW(check_toml_nesting(floats, "ok.toml", kTomlLimits.max_depth));
  CHECK_NOTHROW(check_toml_nesting("[" + dotted(32) + "]\n", "ok.toml", kTomlLimits.max_depth));
  CHECK_THROWS(check_toml_nesting("[" + dotted(33) + "]\n", "ok.toml", kTomlLimits.max_depth));
  CHECK_THROWS(check_toml_nesting("[" + dotted(30) + "]\nb.c.d = 1\n", "ok.toml", kTomlLimits.max_depth));
  CHECK_THROWS(check_toml_nesting("[" + dotted(30) + "]\nb = {c = {d = 1}}\n", "ok.toml", kTomlLimits.max_depth));
  // Unterminated strings and brackets are left to the parser.
  CHECK_NOTHROW(check_toml_nesting("a = \"x\nb = [1,\nc = '''", "bad.toml", kTomlLimits.max_depth));
  CHECK_THAT(input_error_message([] { parse_toml("a = [1,\n", "bad.toml"); }), Contains("TOML syntax error"));
}

TEST_CASE("a too long line or a too large TOML text is an error naming the limit", "[input_limits]") {
  const std::string long_line = "a = 1\nb = \"" + std::string(20000, 'x') + "\"\n";
  CHECK_THAT(input_error_message([&] { parse_toml(long_line, "long.toml"); }),
             StartsWith("long.toml:2: the line has 20006 characters (allowed: at most 10000)"));
  const std::string large = repeated("a" + std::string(100, ' ') + "\n", 20000);
  CHECK_THAT(input_error_message([&] { parse_toml(large, "large.toml"); }),
             StartsWith("large.toml: 2040000 bytes is too large (allowed: at most 1048576 bytes)"));
}

TEST_CASE("read_text_file reads no further than its limit", "[input_limits]") {
  const auto file = std::filesystem::temp_directory_path() / "dcmstress-limits-test.txt";
  dcmstress::io::write_file_atomically(file, std::string(5000, 'x'));
  CHECK(dcmstress::io::read_text_file(file, 5000).size() == 5000);
  CHECK_THAT(input_error_message([&] { dcmstress::io::read_text_file(file, 4999); }),
             Contains("too large (allowed: at most 4999 bytes)"));
  std::filesystem::remove(file);
  CHECK_THAT(input_error_message([&] { dcmstress::io::read_text_file(file); }),
             Contains("cannot open this file: No such file or directory"));
}

TEST_CASE("an XML text of 100,000 nested elements is an error naming its line, not a crash", "[input_limits]") {
  const std::string deep = "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n" + repeated("<a>", 100000) +
                           repeated("</a>", 100000) + "\n</robot>\n";
  CHECK_THAT(input_error_message([&] { check_xml_outline(deep, "deep.urdf", kUrdfLimits); }),
             StartsWith("deep.urdf:3: XML: elements nested 65 deep (allowed: at most 64)"));
  const std::string many = "<robot>\n" + repeated("<link name=\"x\"/>\n", 100000) + "</robot>\n";
  CHECK_THAT(input_error_message([&] { check_xml_outline(many, "many.urdf", kUrdfLimits); }),
             StartsWith("many.urdf:100001: XML: more than 100000 elements"));
}

TEST_CASE("malformed XML tags are errors naming their line", "[input_limits]") {
  struct Case {
    std::string xml, message;
  };
  const Case c =
      GENERATE(Case{"<robot>\n<link>\n</joint>\n</robot>", "x.urdf:3: XML: </joint> closes <link> opened on line 2"},
               Case{"<robot>\n<link name=\"a\">\n</robot>", "x.urdf:3: XML: </robot> closes <link> opened on line 2"},
               Case{"<robot>\n  <link name=\"a\"/>\n", "x.urdf:1: XML: <robot> is never closed"},
               Case{"<robot>\n</robot>\n</robot>", "x.urdf:3: XML: </robot> closes no open element"},
               Case{"<robot>\n<link name=\"a/>\n<joint/>\n</robot>",
                    "x.urdf:3: XML: '<' inside an attribute value of <link> opened on line 2"},
               Case{"<robot>\n<link name=\"a\"\n<joint/>\n</robot>",
                    "x.urdf:3: XML: '<' inside the tag <link> opened on line 2"},
               Case{"<robot>\n<!-- open\n</robot>", "x.urdf:2: XML: a comment '<!--' is not closed"},
               Case{"<!DOCTYPE r [<!ENTITY a \"b\">]>\n<robot/>", "x.urdf:1: XML: '<!' declarations"},
               Case{"<robot>\n< link/>\n</robot>", "x.urdf:2: XML: '<' is not followed by an element name"});
  CAPTURE(c.xml);
  CHECK_THAT(input_error_message([&] { check_xml_outline(c.xml, "x.urdf", kUrdfLimits); }), StartsWith(c.message));
}

TEST_CASE("every committed campaign, episode, max-push and robot file is within the limits", "[input_limits]") {
  std::size_t files = 0;
  for (const char* folder : {"campaigns", "robots"}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(folder)) {
      const std::filesystem::path& file = entry.path();
      CAPTURE(file);
      if (file.extension() == ".toml") {
        CHECK_NOTHROW(parse_toml(dcmstress::io::read_text_file(file), file));
        ++files;
      } else if (file.extension() == ".urdf") {
        CHECK_NOTHROW(check_xml_outline(dcmstress::io::read_text_file(file), file, kUrdfLimits));
        ++files;
      }
    }
  }
  CHECK(files >= 10);
}
