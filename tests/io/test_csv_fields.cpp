// The CSV fields: a line splits at every comma (empty fields kept), a field
// is cleaned of commas, quotes and line breaks, doubles are written in the
// shortest form that std::from_chars reads back exactly, and parse_number
// takes the whole text or nothing.

#include <catch2/catch.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "dcmstress/io/csv_fields.hpp"

using dcmstress::io::clean_field;
using dcmstress::io::parse_number;
using dcmstress::io::round_trip_text;
using dcmstress::io::split_fields;
using Fields = std::vector<std::string_view>;

namespace {

/// The double std::from_chars reads from all of `text`; fails the test otherwise.
double from_chars_exactly(const std::string& text) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  REQUIRE(ec == std::errc());
  REQUIRE(end == text.data() + text.size());
  return value;
}

/// The significant digits of a decimal text ("0.0125" has 3, "-1e-300" has 1).
int significant_digits(const std::string& text) {
  int digits = 0;
  bool leading = true;
  for (const char c : text) {
    if (c == 'e') break;
    if (c < '0' || c > '9') continue;
    if (leading && c == '0') continue;
    leading = false;
    ++digits;
  }
  return digits;
}

}  // namespace

TEST_CASE("split_fields keeps empty fields, a trailing one too", "[csv_fields]") {
  CHECK(split_fields("a,b,c") == Fields{"a", "b", "c"});
  CHECK(split_fields("a,,b") == Fields{"a", "", "b"});
  CHECK(split_fields("a,") == Fields{"a", ""});
  CHECK(split_fields(",") == Fields{"", ""});
  CHECK(split_fields("no comma") == Fields{"no comma"});
  CHECK(split_fields("") == Fields{""});
  const std::string line = "x,yz";
  const Fields fields = split_fields(line);
  REQUIRE(fields.size() == 2);
  CHECK(fields[1].data() == line.data() + 2);  // views into the line, not copies
}

TEST_CASE("clean_field turns commas, quotes and line breaks into spaces, and nothing else", "[csv_fields]") {
  CHECK(clean_field("a,b\"c\nd\re") == "a b c d e");
  CHECK(clean_field("ankle; 0.5 m/s (ok)") == "ankle; 0.5 m/s (ok)");
  CHECK(clean_field("") == "");
  CHECK(split_fields(clean_field("one, two, three")).size() == 1);
}

TEST_CASE("round_trip_text reads back exactly with from_chars, in the shortest form", "[csv_fields]") {
  CHECK(round_trip_text(0.1) == "0.1");
  CHECK(round_trip_text(1e-300) == "1e-300");
  CHECK(round_trip_text(-0.0) == "-0");
  CHECK(round_trip_text(0.013873174427871015) == "0.013873174427871015");
  CHECK(round_trip_text(2.0) == "2");
  const std::vector<double> awkward{0.1,
                                    1e-300,
                                    -0.0,
                                    0.013873174427871015,
                                    1.0 / 3.0,
                                    -2.5e17,
                                    std::numeric_limits<double>::denorm_min(),
                                    std::numeric_limits<double>::min(),
                                    std::numeric_limits<double>::max(),
                                    std::nextafter(1.0, 2.0)};
  for (const double value : awkward) {
    const std::string text = round_trip_text(value);
    INFO(text);
    const double back = from_chars_exactly(text);
    CHECK(back == value);
    CHECK(std::signbit(back) == std::signbit(value));
    // Shortest: one significant digit fewer no longer reads back as the value.
    const int digits = significant_digits(text);
    if (digits > 1) {
      char shorter[64];
      const auto end = std::to_chars(shorter, shorter + sizeof shorter, value, std::chars_format::general, digits - 1);
      double back_shorter = 0.0;
      const auto read = std::from_chars(shorter, end.ptr, back_shorter);
      CHECK_FALSE((read.ec == std::errc() && back_shorter == value));  // out of range (DBL_MAX) differs too
    }
  }
}

TEST_CASE("parse_number takes the whole text or nothing", "[csv_fields]") {
  CHECK(parse_number<std::size_t>("42") == std::size_t{42});
  CHECK(parse_number<int>("-1") == -1);
  CHECK(parse_number<double>("0.5") == 0.5);
  CHECK(parse_number<double>("1e-300") == 1e-300);
  for (const std::string_view bad : {"", " 1", "1 ", "1x", "x", "+1", "1,5"}) {
    INFO("'" << bad << "'");
    CHECK_FALSE(parse_number<int>(bad));
    CHECK_FALSE(parse_number<double>(bad));
  }
  CHECK_FALSE(parse_number<std::size_t>("-1"));
  CHECK_FALSE(parse_number<unsigned>("-0"));
  CHECK_FALSE(parse_number<std::size_t>("0.5"));
}

TEST_CASE("parse_number refuses numbers out of the type's range", "[csv_fields]") {
  CHECK(parse_number<std::uint8_t>("255") == std::uint8_t{255});
  CHECK_FALSE(parse_number<std::uint8_t>("256"));
  CHECK_FALSE(parse_number<std::uint64_t>("18446744073709551616"));
  CHECK_FALSE(parse_number<int>("2147483648"));
  CHECK_FALSE(parse_number<double>("1e400"));
  CHECK_FALSE(parse_number<double>("-1e400"));
}
