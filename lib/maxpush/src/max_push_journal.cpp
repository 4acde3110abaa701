#include "dcmstress/maxpush/max_push_journal.hpp"

#include <string_view>

#include "dcmstress/input_error.hpp"
#include "dcmstress/io/csv_fields.hpp"

namespace dcmstress::maxpush {
namespace {

TrialRecord parse_row(std::string_view line, std::size_t searches, const std::string& where) {
  const std::vector<std::string_view> f = io::split_fields(line);
  const auto search = io::parse_number<std::size_t>(f[0]);
  const auto impulse = f.size() >= 4 ? io::parse_number<double>(f[1]) : std::nullopt;
  if (!search || *search >= searches || !impulse)
    throw InputError(where + ": not a row of this max-push search's journal");
  const std::optional<episode::Outcome> outcome = episode::outcome_from_string(f[2]);
  if (!outcome) throw InputError(where + ": outcome '" + std::string(f[2]) + "' (allowed: recovered, fell, error)");
  const auto reason = static_cast<std::size_t>(f[3].data() - line.data());  // the rest of the row
  return TrialRecord{*search, *impulse, *outcome, std::string(line.substr(reason))};
}

}  // namespace

MaxPushJournal::MaxPushJournal(std::filesystem::path file, std::size_t searches)
    : journal_(std::move(file), "search,impulse,outcome,reason\n", "not a max-push journal") {
  const std::vector<std::string>& rows = journal_.previous();
  for (std::size_t k = 0; k < rows.size(); ++k) previous_.push_back(parse_row(rows[k], searches, journal_.where(k)));
}

void MaxPushJournal::append(TrialRecord record) {
  journal_.append(std::to_string(record.search) + "," + io::round_trip_text(record.impulse) + "," +
                  std::string(episode::to_string(record.outcome)) + "," + io::clean_field(std::move(record.reason)) +
                  "\n");
}

}  // namespace dcmstress::maxpush
