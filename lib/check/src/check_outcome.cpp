#include "dcmstress/check/check_outcome.hpp"

#include "dcmstress/io/xml_escape.hpp"

namespace dcmstress::check {

std::string junit_xml(const std::vector<CheckOutcome>& outcomes, const std::string& suite) {
  using io::xml_escape;
  std::size_t failures = 0;
  for (const CheckOutcome& o : outcomes) failures += !o.passed;
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n<testsuite name=\"" + xml_escape(suite) +
                    "\" tests=\"" + std::to_string(outcomes.size()) + "\" failures=\"" + std::to_string(failures) +
                    "\">\n";
  for (const CheckOutcome& o : outcomes) {
    xml += "  <testcase classname=\"" + xml_escape(o.kind) + "\" name=\"" + xml_escape(o.name) + "\"";
    xml += o.passed ? "><system-out>" + xml_escape(o.message) + "</system-out></testcase>\n"
                    : "><failure message=\"" + xml_escape(o.message) + "\"/></testcase>\n";
  }
  return xml + "</testsuite>\n</testsuites>\n";
}

}  // namespace dcmstress::check
