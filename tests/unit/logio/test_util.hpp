#pragma once
// Helpers shared by the logio tests: fixture paths, temp files, whole-file reads.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "unison/logio/text_file.hpp"

namespace unison::logio::test {

inline std::string fixture(const std::string& rel) { return std::string(UNISON_FIXTURES_DIR) + "/" + rel; }

inline const std::string kHeliosRcg = "rcssserver-19/logs/20261213053638-HELIOS_A_2-vs-HELIOS_B_2.rcg.gz";
inline const std::string kHeliosRcl = "rcssserver-19/logs/20261213053638-HELIOS_A_2-vs-HELIOS_B_2.rcl.gz";
inline const std::string kCompetitionRcg = "competition/20190314135110-CYRUS_0-vs-HELIOS2018_1.rcg.gz";

/// A fresh per-process temp directory for files a test writes.
inline std::filesystem::path temp_dir() {
  auto d = std::filesystem::temp_directory_path() / ("unison_logio_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// The decompressed content of a plain or gzip file, through LineReader (lines re-joined by '\n').
inline std::string read_text(const std::string& path) {
  auto r = LineReader::open(path);
  if (!r) return "<" + r.error().to_string() + ">";
  std::string all;
  while (auto line = r->next()) {
    all.append(*line);
    if (r->last_line_terminated()) all += '\n';
  }
  if (r->error()) return "<" + r->error()->to_string() + ">";
  return all;
}

/// "" when equal, else where the first difference is, with a little context (keeps failure
/// messages short for multi-megabyte texts).
inline std::string first_difference(const std::string& a, const std::string& b) {
  if (a == b) return "";
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  auto ctx = [&](const std::string& s) {
    const std::size_t from = i < 40 ? 0 : i - 40;
    return "'" + s.substr(from, 80) + "'";
  };
  return "differ at byte " + std::to_string(i) + " (sizes " + std::to_string(a.size()) + " vs " +
         std::to_string(b.size()) + "): " + ctx(a) + " vs " + ctx(b);
}

}  // namespace unison::logio::test
