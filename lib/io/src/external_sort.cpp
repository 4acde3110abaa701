#include "dcmstress/io/external_sort.hpp"

#include <algorithm>
#include <memory>
#include <optional>
#include <queue>
#include <system_error>

#include "dcmstress/io/file_writer.hpp"
#include "dcmstress/io/line_reader.hpp"

namespace dcmstress::io {

ExternalSort::ExternalSort(std::filesystem::path folder, std::string prefix, std::size_t buffer_bytes, Less less)
    : folder_(std::move(folder)), prefix_(std::move(prefix)), buffer_bytes_(buffer_bytes), less_(std::move(less)) {}

ExternalSort::~ExternalSort() { remove_files(); }

void ExternalSort::remove_files() {
  std::error_code ec;
  for (const std::filesystem::path& file : created_) std::filesystem::remove(file, ec);
  created_.clear();
}

std::filesystem::path ExternalSort::new_file() {
  created_.push_back(folder_ / (prefix_ + std::to_string(files_written_++) + ".tmp"));
  return created_.back();
}

std::filesystem::path ExternalSort::new_run() {
  runs_.push_back(new_file());
  return runs_.back();
}

void ExternalSort::add(std::string_view line) {
  if (!entries_.empty() && arena_.size() + line.size() + (entries_.size() + 1) * sizeof(Entry) > buffer_bytes_) spill();
  if (in_order_ && (runs_.empty() && entries_.empty() ? false : less_(line, last_added_))) in_order_ = false;
  if (in_order_) last_added_.assign(line);
  if (arena_.capacity() == 0) arena_.reserve(buffer_bytes_);
  entries_.push_back({arena_.size(), line.size()});
  arena_ += line;
}

void ExternalSort::spill() {
  // In order so far: the buffer continues the one run; otherwise it is sorted into a new run.
  const bool append = in_order_ && !runs_.empty();
  if (!in_order_) sort_buffer();
  FileWriter out(append ? runs_.back() : new_run(), append ? FileWriter::Mode::Append : FileWriter::Mode::Direct);
  for (const Entry& e : entries_) {
    out.write(line(e));
    out.write("\n");
  }
  out.commit();
  arena_.clear();
  entries_.clear();
}

void ExternalSort::sort_buffer() {
  std::stable_sort(entries_.begin(), entries_.end(),
                   [this](const Entry& a, const Entry& b) { return less_(line(a), line(b)); });
}

void ExternalSort::merge_runs(const std::vector<std::filesystem::path>& runs, const Emit& emit) const {
  std::vector<std::unique_ptr<LineReader>> readers;
  for (const std::filesystem::path& run : runs) readers.push_back(std::make_unique<LineReader>(run));
  std::vector<std::optional<std::string_view>> heads;
  // A heap of run numbers by their current line; ties by run number, which keeps the sort stable.
  const auto later = [&](std::size_t a, std::size_t b) {
    if (less_(*heads[b], *heads[a])) return true;
    return !less_(*heads[a], *heads[b]) && a > b;
  };
  std::priority_queue<std::size_t, std::vector<std::size_t>, decltype(later)> heap(later);
  for (std::size_t k = 0; k < readers.size(); ++k) {
    heads.push_back(readers[k]->next());
    if (heads[k]) heap.push(k);
  }
  while (!heap.empty()) {
    const std::size_t k = heap.top();
    heap.pop();
    emit(*heads[k]);
    heads[k] = readers[k]->next();
    if (heads[k]) heap.push(k);
  }
}

void ExternalSort::merge(const Emit& emit) {
  if (runs_.empty()) {
    if (!in_order_) sort_buffer();
    for (const Entry& e : entries_) emit(line(e));
  } else {
    if (!entries_.empty()) spill();
    std::string().swap(arena_);  // the merge needs only its read buffers
    std::vector<Entry>().swap(entries_);
    while (runs_.size() > kMaxFanIn) {  // merge groups of runs in place until one merge is left
      std::vector<std::filesystem::path> merged;
      for (std::size_t first = 0; first < runs_.size(); first += kMaxFanIn) {
        const std::vector<std::filesystem::path> group(runs_.begin() + static_cast<std::ptrdiff_t>(first),
                                                       runs_.begin() + static_cast<std::ptrdiff_t>(
                                                                           std::min(runs_.size(), first + kMaxFanIn)));
        merged.push_back(new_file());
        FileWriter out(merged.back(), FileWriter::Mode::Direct);
        merge_runs(group, [&out](std::string_view l) {
          out.write(l);
          out.write("\n");
        });
        out.commit();
      }
      std::error_code ec;
      for (const std::filesystem::path& run : runs_) std::filesystem::remove(run, ec);
      runs_ = std::move(merged);
    }
    merge_runs(runs_, emit);
  }
  remove_files();
  runs_.clear();
  arena_.clear();
  entries_.clear();
  in_order_ = true;
  last_added_.clear();
}

}  // namespace dcmstress::io
