#include "manifest_json.hpp"

#include <unistd.h>

#include <string>

#include "dcmstress/campaign/build_info.hpp"

namespace dcmstress::campaign {

nlohmann::json build_manifest(std::string_view tool) {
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
          {"host", host}};
}

}  // namespace dcmstress::campaign
