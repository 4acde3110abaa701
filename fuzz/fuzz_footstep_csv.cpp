/// @file
/// libFuzzer target: footstep files (`dcmstress plan`, `step-adjust`), read from a file.

#include "dcmstress/episode/footstep_csv.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = dcmstress::fuzz::as_file(dcmstress::fuzz::text_of(data, size), "footsteps.csv");
  return dcmstress::fuzz::accept_input_errors([&] { dcmstress::episode::read_footstep_csv(file); });
}
