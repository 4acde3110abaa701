#include "dcmstress/maxpush/max_push_journal.hpp"

#include <string_view>

#include "dcmstress/input_error.hpp"
#include "dcmstress/io/csv_fields.hpp"

namespace dcmstress::maxpush {
namespace {

TrialRecord parse_row(std::string_view line, std::size_t searches, const std::string& where) {
  const std::size_t a = line.find(','), b = line.find(',', a + 1), c = line.find(',', b + 1);
  const auto search = io::parse_number<std::size_t>(line.substr(0, a));
  const auto impulse =
      c == std::string_view::npos ? std::nullopt : io::parse_number<double>(line.substr(a + 1, b - a - 1));
  if (!search || *search >= searches || !impulse)
    throw InputError(where + ": not a row of this max-push search's journal");
  const std::string_view outcome_text = line.substr(b + 1, c - b - 1);
  const std::optional<episode::Outcome> outcome = episode::outcome_from_string(outcome_text);
  if (!outcome)
    throw InputError(where + ": outcome '" + std::string(outcome_text) + "' (allowed: recovered, fell, error)");
  return TrialRecord{*search, *impulse, *outcome, std::string(line.substr(c + 1))};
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
