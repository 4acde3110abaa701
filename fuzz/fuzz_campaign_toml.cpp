/// @file
/// libFuzzer target: campaign files (`dcmstress run`), parsed and resolved.

#include "dcmstress/campaign/campaign_toml.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dcmstress::fuzz::accept_input_errors(
      [&] { dcmstress::campaign::parse_campaign_spec(dcmstress::fuzz::text_of(data, size), "fuzz.toml"); });
}
