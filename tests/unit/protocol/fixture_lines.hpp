#pragma once
// Reads the recorded transcripts/traces of ../shared/fixtures line by line (gzip or plain).

#include <zlib.h>

#include <functional>
#include <string>

namespace unison::protocol::testing {

/// Calls f(line) for every line of a (possibly gzipped) text file, without the trailing newline.
/// Returns false if the file cannot be opened.
inline bool for_each_line(const std::string& path, const std::function<void(const std::string&)>& f) {
  gzFile g = gzopen(path.c_str(), "rb");
  if (g == nullptr) return false;
  std::string line;
  char buf[65536];
  while (gzgets(g, buf, sizeof buf) != nullptr) {
    line += buf;
    if (!line.empty() && line.back() == '\n') {
      line.pop_back();
      f(line);
      line.clear();
    }
  }
  if (!line.empty()) f(line);
  gzclose(g);
  return true;
}

}  // namespace unison::protocol::testing
