/// @file
/// libFuzzer target: episode files (`dcmstress episode`).

#include "dcmstress/episode/episode_toml.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dcmstress::fuzz::accept_input_errors(
      [&] { dcmstress::episode::parse_episode_spec(dcmstress::fuzz::text_of(data, size), "fuzz.toml"); });
}
