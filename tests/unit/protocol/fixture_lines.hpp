#pragma once
// Reads the recorded transcripts/traces of tests/fixtures line by line (gzip or plain), with
// core/logio's reader.

#include <functional>
#include <string>

#include "unison/logio/text_file.hpp"

namespace unison::protocol::testing {

/// Calls f(line) for every line of a (possibly gzipped) text file, without the trailing newline.
/// Returns false if the file cannot be opened or is corrupt.
inline bool for_each_line(const std::string& path, const std::function<void(const std::string&)>& f) {
  auto reader = logio::LineReader::open(path);
  if (!reader) return false;
  while (auto line = reader->next()) f(std::string(*line));
  return !reader->error();
}

}  // namespace unison::protocol::testing
