/// @file
/// libFuzzer target: the URDF of a robot folder, as lib/robot reads it: the
/// element outline and limits first, then urdfdom and the controller's model.

#include "dcmstress/io/input_limits.hpp"
#include "dcmstress/io/xml_outline.hpp"
#include "dcmstress/model/urdf_loader.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml = dcmstress::fuzz::text_of(data, size);
  return dcmstress::fuzz::accept_input_errors([&] {
    dcmstress::io::check_xml_outline(xml, "fuzz.urdf", dcmstress::io::kUrdfLimits);
    dcmstress::model::build_model_from_xml(xml, "fuzz.urdf");
  });
}
