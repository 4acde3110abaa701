/// @file
/// libFuzzer target: robot.toml of a robot folder (its URDF resolved in robots/toro).

#include "dcmstress/robot/robot_config.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return dcmstress::fuzz::accept_input_errors([&] {
    dcmstress::robot::parse_robot_config(dcmstress::fuzz::text_of(data, size), "robot.toml",
                                         DCMSTRESS_SOURCE_DIR "/robots/toro");
  });
}
