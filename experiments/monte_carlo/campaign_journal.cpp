#include "experiments/monte_carlo/campaign_journal.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "experiments/core/output_files.hpp"

namespace qsddre::experiments {
namespace {

struct ReadBack {
  std::vector<RunRecord> records;
  bool truncated = false;
};

ReadBack read_back(const std::filesystem::path& path, bool tolerate_truncation) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("runs file " + path.string() + ": cannot be read");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  ReadBack out;
  std::size_t start = 0;
  for (long line = 1; start < text.size(); ++line) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {  // no newline: the writer died mid-line
      if (!tolerate_truncation)
        throw InputError("runs file " + path.string() + ": line " + std::to_string(line) + " is truncated");
      out.truncated = true;
      break;
    }
    const std::string_view content(text.data() + start, end - start);
    if (line == 1) {
      if (content != run_csv_header())
        throw InputError("runs file " + path.string() + ": line 1 is not the runs.csv header \"" + run_csv_header() +
                         "\"");
    } else if (auto record = parse_run(content)) {
      out.records.push_back(std::move(*record));
    } else {
      throw InputError("runs file " + path.string() + ": line " + std::to_string(line) + " is not a run record");
    }
    start = end + 1;
  }
  if (text.empty() && !tolerate_truncation) throw InputError("runs file " + path.string() + ": empty");
  return out;
}

}  // namespace

CampaignJournal::CampaignJournal(std::filesystem::path path, bool resume) : path_(std::move(path)) {
  std::string kept = run_csv_header() + "\n";
  if (resume && std::filesystem::exists(path_)) {
    ReadBack back = read_back(path_, true);
    resumed_ = std::move(back.records);
    dropped_truncated_ = back.truncated;
    for (const auto& r : resumed_) kept += format_run(r) + "\n";
  }
  write_file_atomically(path_, kept);
  file_ = std::fopen(path_.c_str(), "ab");
  if (!file_) throw std::runtime_error("runs file " + path_.string() + ": cannot be opened for appending");
}

CampaignJournal::~CampaignJournal() {
  if (file_) std::fclose(file_);
}

void CampaignJournal::append(const RunRecord& record) {
  const std::string line = format_run(record) + "\n";
  const std::lock_guard<std::mutex> lock(mutex_);
  if (std::fputs(line.c_str(), file_) < 0 || std::fflush(file_) != 0)
    throw std::runtime_error("runs file " + path_.string() + ": write failed");
}

std::vector<RunRecord> read_resumable_runs(const std::filesystem::path& path) {
  return read_back(path, true).records;
}

std::vector<RunRecord> read_runs_file(const std::filesystem::path& path) {
  return read_back(path, false).records;
}

}  // namespace qsddre::experiments
