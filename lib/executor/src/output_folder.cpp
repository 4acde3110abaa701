#include "dcmstress/executor/output_folder.hpp"

#include <algorithm>

#include "dcmstress/input_error.hpp"
#include "dcmstress/io/text_file.hpp"

namespace dcmstress::executor {

namespace fs = std::filesystem;

namespace {

// Whether the folder holds anything but its lock file.
bool holds_entries(const fs::path& folder) {
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().filename() != io::OutputLock::kFileName) return true;
  return false;
}

}  // namespace

bool ResultFiles::contains(const fs::path& file) const {
  const std::string name = file.filename().string();
  if (std::find(names.begin(), names.end(), name) != names.end()) return true;
  return file.extension() == ".svg" && std::any_of(svg_prefixes.begin(), svg_prefixes.end(),
                                                   [&](const std::string& p) { return name.starts_with(p); });
}

io::OutputLock prepare_output_folder(const fs::path& out, const std::string& identity, const fs::path& input_file,
                                     ExistingResults mode, const ResultFiles& files) {
  const std::string input = io::read_text_file(input_file);
  if (fs::exists(out) && !fs::is_directory(out))
    throw InputError("--out " + out.string() + ": exists and is not a folder");
  io::OutputLock lock(out);
  if (holds_entries(out)) {
    const fs::path identity_file = out / "campaign.json";
    const bool ours = fs::exists(identity_file);
    const bool same = ours && io::read_text_file(identity_file) == identity;
    if (mode == ExistingResults::Replace) {
      for (const auto& entry : fs::directory_iterator(out))
        if (entry.is_regular_file() && files.contains(entry.path())) fs::remove(entry.path());
    } else if (!ours) {
      throw InputError("--out " + out.string() +
                       ": the folder is not empty and holds no campaign (use another folder, or --force)");
    } else if (!same) {
      throw InputError("--out " + out.string() +
                       ": holds the results of another campaign (use another folder, or --force to replace them)");
    } else if (mode == ExistingResults::Refuse) {
      throw InputError("--out " + out.string() +
                       ": holds results of this campaign (--resume to continue them, --force to start over)");
    }
  }
  io::write_file_atomically(out / "campaign.json", identity);
  io::write_file_atomically(out / "campaign.toml", input);
  return lock;
}

}  // namespace dcmstress::executor
