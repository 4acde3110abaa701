#pragma once
/// @file
/// An external merge sort of text lines in bounded memory: lines are kept in
/// a buffer of a fixed size; a full buffer is sorted and written as a run,
/// a temporary file `<prefix><k>.tmp` in a given folder; at the end the runs
/// are merged, at most kMaxFanIn at a time (a read buffer each), and every
/// run is removed, also when a step throws. Input that arrives in order is
/// appended to one run without sorting, so it is read back in one pass, and
/// input that fits the buffer never touches the disk. The sort is stable:
/// lines that compare equal come out in the order they were added.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace dcmstress::io {

class ExternalSort {
 public:
  /// Whether line a goes before line b.
  using Less = std::function<bool(std::string_view a, std::string_view b)>;
  /// Called with each line in order (valid during the call).
  using Emit = std::function<void(std::string_view line)>;
  /// Runs merged at once.
  static constexpr std::size_t kMaxFanIn = 64;

  /// Sorts by `less` with at most `buffer_bytes` of lines (and 16 bytes per
  /// line of bookkeeping) in memory; runs go to `folder`/`prefix`<k>.tmp.
  ExternalSort(std::filesystem::path folder, std::string prefix, std::size_t buffer_bytes, Less less);
  /// Removes every run still on disk.
  ~ExternalSort();
  ExternalSort(const ExternalSort&) = delete;
  ExternalSort& operator=(const ExternalSort&) = delete;

  /// Adds a line (without a line break; it must contain none).
  /// @throws std::system_error if a run cannot be written.
  void add(std::string_view line);
  /// Emits every line added, in order, then removes the runs; the sort is empty after it.
  /// @throws what `emit` throws, std::system_error or dcmstress::InputError if a run cannot be written or read.
  void merge(const Emit& emit);

  /// Temporary files written so far (0 while everything fits the buffer; 1 for input in order).
  std::size_t files_written() const { return files_written_; }

 private:
  struct Entry {
    std::size_t begin, length;  ///< in arena_
  };
  std::string_view line(const Entry& e) const { return {arena_.data() + e.begin, e.length}; }
  std::filesystem::path new_file();
  std::filesystem::path new_run();
  void remove_files();
  void sort_buffer();
  /// Writes the buffer out as a run (appended to the last run if the input is still in order) and empties it.
  void spill();
  /// Merges `runs` (each sorted) in order of `less`, ties by position in `runs`.
  void merge_runs(const std::vector<std::filesystem::path>& runs, const Emit& emit) const;

  std::filesystem::path folder_;
  std::string prefix_;
  std::size_t buffer_bytes_;
  Less less_;
  std::string arena_;
  std::vector<Entry> entries_;
  std::vector<std::filesystem::path> runs_;     ///< sorted runs on disk, in input order
  std::vector<std::filesystem::path> created_;  ///< temporary files not yet removed
  std::size_t files_written_ = 0;
  bool in_order_ = true;    ///< every line so far came in order
  std::string last_added_;  ///< the last line added while in_order_
};

}  // namespace dcmstress::io
