#include "dcmstress/maxpush/curve_journal.hpp"

#include <string_view>

#include "dcmstress/input_error.hpp"
#include "dcmstress/io/csv_fields.hpp"

namespace dcmstress::maxpush {
namespace {

/// The header without its line break.
std::string columns(const std::vector<std::string>& nuisances) {
  std::string text = "search,trial,impulse,offset";
  for (const std::string& name : nuisances) text += "," + name;
  return text + ",outcome,reason";
}

CurveRecord parse_row(std::string_view line, std::size_t searches, std::size_t nuisances, const std::string& where) {
  const std::vector<std::string_view> f = io::split_fields(line);
  const bool complete = f.size() >= 6 + nuisances;
  const auto search = io::parse_number<std::size_t>(f[0]);
  const auto trial = complete ? io::parse_number<std::size_t>(f[1]) : std::nullopt;
  const auto impulse = complete ? io::parse_number<double>(f[2]) : std::nullopt;
  const auto offset = complete ? io::parse_number<double>(f[3]) : std::nullopt;
  if (!search || *search >= searches || !trial || !impulse || !offset)
    throw InputError(where + ": not a row of this recovery-curve search's journal");
  CurveRecord record{*search, *trial, *impulse, *offset, episode::Outcome::Error, {}, {}};
  for (std::size_t k = 0; k < nuisances; ++k) {
    const auto value = io::parse_number<double>(f[4 + k]);
    if (!value) throw InputError(where + ": '" + std::string(f[4 + k]) + "' is not a drawn value (a number)");
    record.nuisance.push_back(*value);
  }
  const std::string_view outcome_field = f[4 + nuisances];
  const std::optional<episode::Outcome> outcome = episode::outcome_from_string(outcome_field);
  if (!outcome)
    throw InputError(where + ": outcome '" + std::string(outcome_field) + "' (allowed: recovered, fell, error)");
  record.outcome = *outcome;
  const auto reason = static_cast<std::size_t>(f[5 + nuisances].data() - line.data());  // the rest of the row
  record.reason = std::string(line.substr(reason));
  return record;
}

}  // namespace

CurveJournal::CurveJournal(std::filesystem::path file, std::size_t searches, const std::vector<std::string>& nuisances)
    : journal_(std::move(file), columns(nuisances) + "\n",
               "not a recovery-curve journal with the columns " + columns(nuisances)) {
  const std::vector<std::string>& rows = journal_.previous();
  for (std::size_t k = 0; k < rows.size(); ++k)
    previous_.push_back(parse_row(rows[k], searches, nuisances.size(), journal_.where(k)));
}

void CurveJournal::append(CurveRecord record) {
  std::string row = std::to_string(record.search) + "," + std::to_string(record.trial) + "," +
                    io::round_trip_text(record.impulse) + "," + io::round_trip_text(record.offset) + ",";
  for (const double value : record.nuisance) row += io::round_trip_text(value) + ",";
  journal_.append(row + std::string(episode::to_string(record.outcome)) + "," +
                  io::clean_field(std::move(record.reason)) + "\n");
}

}  // namespace dcmstress::maxpush
