#include "dcmstress/executor/manifest.hpp"

#include <unistd.h>

#include <chrono>
#include <ctime>

#include "dcmstress/executor/build_info.hpp"

namespace dcmstress::executor {

nlohmann::json manifest_base(std::string_view tool) {
  const BuildInfo build = build_info();
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  return {{"tool", std::string(tool)},
          {"version", build.version},
          {"git_commit", build.git_commit},
          {"build_type", build.build_type},
          {"cxx_flags", build.cxx_flags},
          {"compiler", build.compiler},
          {"bullet_version", build.bullet_version},
          {"mujoco_version", build.mujoco_version},
          {"host", host}};
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

}  // namespace dcmstress::executor
