#pragma once
// Line-oriented text files, plain or gzip, for the log readers and writers.
//
// Compression is detected from the first two bytes (gzip magic 1f 8b), never from the file name:
// rcssserver names compressed logs .rcg.gz, but renamed or hand-made files exist. Reading and
// writing go through zlib (gzopen/gzread/gzwrite for files, inflate for std::istream).

#include <cstddef>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "unison/base/expected.hpp"

namespace unison::logio {

enum class Compression { None, Gzip };

/// Reads a text file line by line. Errors (unreadable, corrupt or truncated gzip data) end the
/// input and are kept in error(), naming "file:line" of the line where reading stopped.
class LineReader {
 public:
  static Expected<LineReader> open(const std::string& path);
  /// Reads from `in` (plain or gzip, detected); `name` is used in error messages. `in` must
  /// outlive the reader.
  static LineReader from_stream(std::istream& in, std::string name);

  LineReader(LineReader&&) noexcept;
  LineReader& operator=(LineReader&&) noexcept;
  ~LineReader();

  /// The next line without its '\n' (a '\r' before it is kept: the logs are byte data), valid
  /// until the next call; nullopt at the end of the input or after an error.
  std::optional<std::string_view> next();
  /// 1-based number of the line last returned by next().
  [[nodiscard]] std::size_t line_number() const { return line_; }
  /// False when the last line returned had no '\n' after it (a file cut while being written).
  [[nodiscard]] bool last_line_terminated() const { return terminated_; }
  [[nodiscard]] const std::optional<Error>& error() const { return error_; }
  [[nodiscard]] Compression compression() const { return compression_; }
  [[nodiscard]] const std::string& name() const { return name_; }
  /// Decompressed bytes consumed so far.
  [[nodiscard]] std::size_t bytes() const { return bytes_; }

  struct Source;  ///< plain/gzip byte source (implementation detail)

 private:
  LineReader(std::unique_ptr<Source> src, std::string name, Compression c);
  bool fill();

  std::unique_ptr<Source> src_;
  std::string name_;
  Compression compression_ = Compression::None;
  std::string buf_;
  std::size_t pos_ = 0;  ///< start of the unread part of buf_
  std::size_t line_ = 0;
  std::size_t bytes_ = 0;
  bool eof_ = false;
  bool terminated_ = true;
  std::optional<Error> error_;
};

/// Writes a text file, plain or gzip. close() (also run by the destructor) flushes everything and
/// writes the gzip trailer, so a finished writer never leaves a cut file behind.
class TextWriter {
 public:
  /// `level` 1..9 for gzip. Error: "cannot open 'x' for writing: No such file or directory".
  static Expected<TextWriter> open(const std::string& path, Compression compression = Compression::None,
                                   int level = 6);
  TextWriter(TextWriter&&) noexcept;
  TextWriter& operator=(TextWriter&&) noexcept;
  ~TextWriter();

  Expected<void> write(std::string_view text);
  /// Pushes buffered data to the file (gzip: a sync flush, so a reader sees every complete line).
  Expected<void> flush();
  /// Flushes and closes; later writes fail. Calling it twice is harmless.
  Expected<void> close();
  [[nodiscard]] bool is_open() const;
  [[nodiscard]] const std::string& path() const { return path_; }

  struct Sink;

 private:
  TextWriter(std::unique_ptr<Sink> sink, std::string path);
  std::unique_ptr<Sink> sink_;
  std::string path_;
};

}  // namespace unison::logio
