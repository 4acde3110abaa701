// The JUnit report of dcmstress check: one testsuite counting the tests and
// failures, one testcase per outcome (classname = kind, a <failure> for a
// failed one), and the suite, kinds, names and messages escaped, so that
// the document stays well formed whatever the bins are called.

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "../xml_well_formed.hpp"
#include "dcmstress/check/check_outcome.hpp"

using Catch::Matchers::Contains;
using dcmstress::check::CheckOutcome;
using dcmstress::check::junit_xml;
using dcmstress::test::count_of;
using dcmstress::test::xml_problem;

TEST_CASE("junit_xml counts the tests and the failures, one testcase per outcome", "[check_outcome]") {
  const std::vector<CheckOutcome> outcomes{{"recovery", "ankle,0,0,10,10", true, "rate 1.000"},
                                           {"recovery", "ankle,90,90,10,10", false, "rate 0.250"},
                                           {"max_push", "ankle,0,3,SS,0.05", false, "max recovered 10 N s"},
                                           {"max_push", "ankle,90,3,SS,0.05", true, "max recovered 22 N s"}};
  const std::string xml = junit_xml(outcomes, "nightly");
  CHECK(xml.starts_with("<?xml"));
  CHECK(xml_problem(xml) == "");
  CHECK_THAT(xml, Contains("<testsuite name=\"nightly\" tests=\"4\" failures=\"2\">"));
  CHECK(count_of(xml, "<testsuite ") == 1);
  CHECK(count_of(xml, "<testcase ") == 4);
  CHECK(count_of(xml, "<failure ") == 2);
  CHECK(count_of(xml, "classname=\"max_push\"") == 2);
  CHECK_THAT(xml, Contains("<testcase classname=\"recovery\" name=\"ankle,0,0,10,10\"><system-out>rate 1.000"));
  CHECK_THAT(xml, Contains("name=\"ankle,0,3,SS,0.05\"><failure message=\"max recovered 10 N s\"/>"));
}

TEST_CASE("junit_xml escapes the suite, kinds, names and messages", "[check_outcome]") {
  const std::string nasty = R"(a<b & "c">)", escaped = "a&lt;b &amp; &quot;c&quot;&gt;";
  const std::vector<CheckOutcome> outcomes{{nasty, nasty, false, nasty}, {"recovery", nasty, true, nasty}};
  const std::string xml = junit_xml(outcomes, "dcmstress check " + nasty);
  CHECK(xml_problem(xml) == "");
  CHECK(xml.find("<b") == std::string::npos);
  CHECK_THAT(xml, Contains("<testsuite name=\"dcmstress check " + escaped + "\" tests=\"2\" failures=\"1\">"));
  CHECK_THAT(xml, Contains("<testcase classname=\"" + escaped + "\" name=\"" + escaped + "\"><failure message=\"" +
                           escaped + "\"/></testcase>"));
  CHECK_THAT(xml, Contains("<system-out>" + escaped + "</system-out>"));
}

TEST_CASE("junit_xml of no outcomes is an empty, well-formed suite", "[check_outcome]") {
  const std::string xml = junit_xml({}, "empty");
  CHECK(xml_problem(xml) == "");
  CHECK_THAT(xml, Contains("<testsuite name=\"empty\" tests=\"0\" failures=\"0\">"));
  CHECK(count_of(xml, "<testcase") == 0);
}
