#include "dcmstress/campaign/prefix_trunk.hpp"

#include <memory>

#include "dcmstress/episode/episode_run.hpp"

namespace dcmstress::campaign {

std::string PrefixTrunk::call(const episode::EpisodeSpec& prefix, long steps, std::string_view request) {
  if (!server_ || !(prefix == prefix_) || steps < steps_) {
    server_.reset();
    server_.emplace([this, prefix]() -> executor::ForkServer::Serve {
      auto run = std::make_shared<episode::EpisodeRun>(robot_, prefix);
      return [this, run](std::string_view text) {
        const std::size_t space = text.find(' ');
        run->advance_to(std::stol(std::string(text.substr(0, space))));
        return executor::run_in_fork([&] {
          return answer_(text.substr(space + 1), [&](const episode::EpisodeSpec& member) {
            run->branch(member);
            return run->finish();
          });
        });
      };
    });
    prefix_ = prefix;
  }
  steps_ = steps;
  return server_->call(std::to_string(steps) + " " + std::string(request));
}

}  // namespace dcmstress::campaign
