#include "dcmstress/executor/shard.hpp"

#include "dcmstress/input_error.hpp"
#include "dcmstress/io/csv_fields.hpp"

namespace dcmstress::executor {

Shard parse_shard(const std::string& text, const std::string& where) {
  const std::size_t slash = text.find('/');
  const std::string_view view(text);
  const auto index = io::parse_number<std::size_t>(view.substr(0, slash));
  const auto count = slash == std::string::npos ? std::nullopt : io::parse_number<std::size_t>(view.substr(slash + 1));
  if (!index || !count || *count == 0 || *index >= *count)
    throw InputError(where + ": '" + text + "' is not a shard (expected K/N with 0 <= K < N, e.g. 0/4)");
  return Shard{*index, *count};
}

PendingTasks pending_tasks(std::size_t total, const Shard& shard, const std::function<bool(std::size_t)>& done) {
  PendingTasks pending;
  for (std::size_t i = shard.index; i < total; i += shard.count) {
    ++pending.report.total;
    if (done(i)) ++pending.report.done;
    else pending.todo.push_back(i);
  }
  return pending;
}

}  // namespace dcmstress::executor
