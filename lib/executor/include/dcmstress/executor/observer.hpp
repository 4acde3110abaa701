#pragma once
/// @file
/// The interface by which a run tells its caller of every finished result
/// (an episode of `run`, a search of `max-push`), one at a time.

#include <cstddef>

namespace dcmstress::executor {

template <typename Result>
class Observer {
 public:
  virtual ~Observer() = default;
  /// `done` of `total` results are finished now, `result` the last of them.
  virtual void on_result(const Result& result, std::size_t done, std::size_t total) = 0;
};

}  // namespace dcmstress::executor
