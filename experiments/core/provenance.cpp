#include "experiments/core/provenance.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "qsddre_git_revision.h"  // generated at build time (experiments/core/git_revision.cmake)
#include "solvers/common/plugin_loader.hpp"
#ifndef QSDDRE_BUILD_TYPE
#define QSDDRE_BUILD_TYPE "unknown"
#endif
#ifndef QSDDRE_CXX_FLAGS
#define QSDDRE_CXX_FLAGS ""
#endif

namespace qsddre::experiments {
namespace {
std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    switch (ch) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", ch);
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}
}  // namespace

std::string provenance_json(const Provenance& p) {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  std::ostringstream os;
  os << "{\n  \"experiment\": " << json_string(p.experiment) << ",\n"
     << "  \"git_revision\": " << json_string(QSDDRE_GIT_REVISION) << ",\n"
     << "  \"build_type\": " << json_string(QSDDRE_BUILD_TYPE) << ",\n"
     << "  \"compiler\": " << json_string(std::string("g++ ") + __VERSION__) << ",\n"
     << "  \"cxx_flags\": " << json_string(QSDDRE_CXX_FLAGS) << ",\n"
     << "  \"command_line\": [";
  for (size_t i = 0; i < p.command_line.size(); ++i) os << (i ? ", " : "") << json_string(p.command_line[i]);
  os << "],\n  \"plugins\": [";
  const auto& plugins = loaded_plugins();
  for (size_t i = 0; i < plugins.size(); ++i)
    os << (i ? ",\n    " : "\n    ") << "{\"name\": " << json_string(plugins[i].name)
       << ", \"file\": " << json_string(plugins[i].file) << ", \"build_id\": " << json_string(plugins[i].build_id)
       << "}";
  os << (plugins.empty() ? "" : "\n  ") << "],\n  \"seed\": " << p.seed << ",\n  \"date_utc\": " << json_string(date)
     << ",\n"
     << "  \"scenario_file\": " << json_string(p.scenario_file) << ",\n"
     << "  \"scenario_fnv1a64\": " << json_string(p.scenario_fnv1a64) << ",\n  \"files\": [";
  for (size_t i = 0; i < p.files.size(); ++i) os << (i ? ", " : "") << json_string(p.files[i]);
  os << "]\n}\n";
  return os.str();
}

std::string file_fnv1a64(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a 64 offset basis
  char ch;
  while (in.get(ch)) {
    hash ^= static_cast<unsigned char>(ch);
    hash *= 1099511628211ull;  // FNV-1a 64 prime
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

std::optional<PreviousRun> read_previous_run(const std::filesystem::path& directory) {
  std::ifstream in(directory / "provenance.json");
  if (!in) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  PreviousRun run;
  if (j.contains("experiment") && j["experiment"].is_string()) run.experiment = j["experiment"].get<std::string>();
  if (j.contains("files") && j["files"].is_array()) {
    run.has_manifest = true;
    for (const auto& f : j["files"])
      if (f.is_string()) run.files.push_back(f.get<std::string>());
  }
  return run;
}

}  // namespace qsddre::experiments
