/// @file
/// libFuzzer target: max-push files (`dcmstress max-push`).

#include "dcmstress/maxpush/max_push_toml.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dcmstress::fuzz::accept_input_errors(
      [&] { dcmstress::maxpush::parse_max_push_spec(dcmstress::fuzz::text_of(data, size), "fuzz.toml"); });
}
