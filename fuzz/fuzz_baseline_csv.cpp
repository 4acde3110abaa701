/// @file
/// libFuzzer target: the baselines of `dcmstress check` (recovery.csv and
/// max_push.csv, told apart by their header as check does), read from a file.

#include <string>

#include "dcmstress/check/push_check.hpp"
#include "dcmstress/check/rate_check.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = dcmstress::fuzz::as_file(dcmstress::fuzz::text_of(data, size), "baseline.csv");
  return dcmstress::fuzz::accept_input_errors([&] {
    if (dcmstress::check::is_max_push_csv(file)) {
      dcmstress::check::read_max_push_csv(file);
    } else {
      std::string header;
      dcmstress::check::read_recovery_csv(file, header);
    }
  });
}
