#include "unison/logio/text_file.hpp"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

namespace unison::logio {

namespace {

constexpr std::size_t kChunk = 256 * 1024;  ///< [bytes] read/decompress granularity

bool is_gzip_magic(const unsigned char* p, std::size_t n) { return n >= 2 && p[0] == 0x1f && p[1] == 0x8b; }

std::string errno_text() { return std::strerror(errno); }

}  // namespace

// ------------------------------------------------------------------ sources

struct LineReader::Source {
  virtual ~Source() = default;
  /// Bytes read into buf (0 = end of input), or -1 with `error` set.
  virtual long read(char* buf, std::size_t n) = 0;
  std::string error;
};

namespace {

/// A file through zlib's gz* interface; it reads plain files transparently as well.
class GzFileSource final : public LineReader::Source {
 public:
  GzFileSource(gzFile f, std::string path) : f_(f), path_(std::move(path)) {}
  ~GzFileSource() override { gzclose(f_); }
  long read(char* buf, std::size_t n) override {
    const int r = gzread(f_, buf, static_cast<unsigned>(n));
    int err = Z_OK;
    const char* msg = gzerror(f_, &err);
    if (r < 0 || (err != Z_OK && err != Z_BUF_ERROR)) {
      error = "corrupt gzip data: " + without_path(msg ? msg : "unknown zlib error");
      return -1;
    }
    // zlib reports a stream that ends before its trailer as Z_BUF_ERROR ("unexpected end of
    // file") and lets gzread return what it decoded, then 0.
    if (r == 0 && err == Z_BUF_ERROR) {
      error = "truncated gzip data (" + without_path(msg ? msg : "unexpected end of file") + ")";
      return -1;
    }
    return r;
  }

 private:
  /// gzerror() prefixes its message with the path; the caller adds "path:line" itself.
  std::string without_path(std::string m) const {
    if (m.rfind(path_ + ": ", 0) == 0) m.erase(0, path_.size() + 2);
    return m;
  }
  gzFile f_;
  std::string path_;
};

/// A std::istream, plain or gzip (inflate, concatenated members allowed).
class IstreamSource final : public LineReader::Source {
 public:
  explicit IstreamSource(std::istream& in) : in_(in), inbuf_(kChunk) {
    fill_input();
    gzip_ = is_gzip_magic(reinterpret_cast<const unsigned char*>(inbuf_.data()), avail_);
    if (gzip_) {
      zs_.zalloc = Z_NULL;
      zs_.zfree = Z_NULL;
      zs_.opaque = Z_NULL;
      ok_ = inflateInit2(&zs_, 16 + MAX_WBITS) == Z_OK;
      zs_.next_in = reinterpret_cast<Bytef*>(inbuf_.data());
      zs_.avail_in = static_cast<uInt>(avail_);
    }
  }
  ~IstreamSource() override {
    if (gzip_ && ok_) inflateEnd(&zs_);
  }
  [[nodiscard]] bool gzip() const { return gzip_; }

  long read(char* buf, std::size_t n) override {
    if (!gzip_) {
      if (avail_ == 0 && !in_eof_) fill_input();
      if (avail_ == 0) return 0;
      const std::size_t k = std::min(n, avail_);
      std::memcpy(buf, inbuf_.data() + used_, k);
      used_ += k;
      avail_ -= k;
      return static_cast<long>(k);
    }
    if (!ok_) {
      error = "cannot initialise zlib";
      return -1;
    }
    for (;;) {
      if (zs_.avail_in == 0 && !in_eof_) {
        fill_input();
        zs_.next_in = reinterpret_cast<Bytef*>(inbuf_.data());
        zs_.avail_in = static_cast<uInt>(avail_);
      }
      if (member_end_) {
        if (zs_.avail_in == 0) return 0;  // clean end after a complete member
        inflateReset(&zs_);               // another gzip member follows
        member_end_ = false;
      }
      if (zs_.avail_in == 0 && in_eof_) {
        error = "truncated gzip data (unexpected end of file)";
        return -1;
      }
      zs_.next_out = reinterpret_cast<Bytef*>(buf);
      zs_.avail_out = static_cast<uInt>(n);
      const int rc = inflate(&zs_, Z_NO_FLUSH);
      if (rc == Z_STREAM_END) {
        member_end_ = true;
      } else if (rc != Z_OK && rc != Z_BUF_ERROR) {
        error = std::string("corrupt gzip data: ") + (zs_.msg ? zs_.msg : "zlib error " + std::to_string(rc));
        return -1;
      }
      const std::size_t produced = n - zs_.avail_out;
      if (produced > 0) return static_cast<long>(produced);
    }
  }

 private:
  void fill_input() {
    in_.read(inbuf_.data(), static_cast<std::streamsize>(inbuf_.size()));
    avail_ = static_cast<std::size_t>(in_.gcount());
    used_ = 0;
    if (avail_ == 0) in_eof_ = true;
  }

  std::istream& in_;
  std::vector<char> inbuf_;
  std::size_t avail_ = 0, used_ = 0;
  bool in_eof_ = false;
  bool gzip_ = false;
  bool ok_ = true;
  bool member_end_ = false;
  z_stream zs_{};
};

}  // namespace

// ------------------------------------------------------------------ LineReader

LineReader::LineReader(std::unique_ptr<Source> src, std::string name, Compression c)
    : src_(std::move(src)), name_(std::move(name)), compression_(c) {}
LineReader::LineReader(LineReader&&) noexcept = default;
LineReader& LineReader::operator=(LineReader&&) noexcept = default;
LineReader::~LineReader() = default;

Expected<LineReader> LineReader::open(const std::string& path) {
  unsigned char magic[2] = {0, 0};
  std::size_t got = 0;
  {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) return unexpected("cannot open '" + path + "': " + errno_text());
    got = std::fread(magic, 1, 2, f);
    std::fclose(f);
  }
  const Compression c = is_gzip_magic(magic, got) ? Compression::Gzip : Compression::None;
  gzFile gz = gzopen(path.c_str(), "rb");
  if (gz == nullptr) return unexpected("cannot open '" + path + "': " + errno_text());
  gzbuffer(gz, kChunk);
  return LineReader(std::make_unique<GzFileSource>(gz, path), path, c);
}

LineReader LineReader::from_stream(std::istream& in, std::string name) {
  auto src = std::make_unique<IstreamSource>(in);
  const Compression c = src->gzip() ? Compression::Gzip : Compression::None;
  return LineReader(std::move(src), std::move(name), c);
}

bool LineReader::fill() {
  if (pos_ > 0) {
    buf_.erase(0, pos_);
    pos_ = 0;
  }
  const std::size_t old = buf_.size();
  buf_.resize(old + kChunk);
  const long r = src_->read(buf_.data() + old, kChunk);
  if (r < 0) {
    buf_.resize(old);
    error_ = Error{src_->error, name_ + ":" + std::to_string(line_ + 1)};
    eof_ = true;
    return false;
  }
  buf_.resize(old + static_cast<std::size_t>(r));
  bytes_ += static_cast<std::size_t>(r);
  if (r == 0) eof_ = true;
  return r > 0;
}

std::optional<std::string_view> LineReader::next() {
  for (;;) {
    if (pos_ < buf_.size()) {
      const char* start = buf_.data() + pos_;
      const void* nl = std::memchr(start, '\n', buf_.size() - pos_);
      if (nl != nullptr) {
        const auto len = static_cast<std::size_t>(static_cast<const char*>(nl) - start);
        pos_ += len + 1;
        ++line_;
        terminated_ = true;
        return std::string_view(start, len);
      }
    }
    if (error_) return std::nullopt;  // a cut last line after a read error is not delivered
    if (eof_) {
      if (pos_ >= buf_.size()) return std::nullopt;
      const std::string_view rest(buf_.data() + pos_, buf_.size() - pos_);
      pos_ = buf_.size();
      ++line_;
      terminated_ = false;
      return rest;
    }
    fill();
  }
}

// ------------------------------------------------------------------ TextWriter

struct TextWriter::Sink {
  virtual ~Sink() = default;
  virtual bool write(std::string_view s) = 0;
  virtual bool flush() = 0;
  virtual bool close() = 0;  ///< idempotent
  [[nodiscard]] virtual bool open() const = 0;
};

namespace {

class PlainSink final : public TextWriter::Sink {
 public:
  explicit PlainSink(std::FILE* f) : f_(f) {}
  ~PlainSink() override { close(); }
  bool write(std::string_view s) override { return f_ && std::fwrite(s.data(), 1, s.size(), f_) == s.size(); }
  bool flush() override { return f_ && std::fflush(f_) == 0; }
  bool close() override {
    if (!f_) return true;
    const bool ok = std::fclose(f_) == 0;
    f_ = nullptr;
    return ok;
  }
  [[nodiscard]] bool open() const override { return f_ != nullptr; }

 private:
  std::FILE* f_;
};

class GzSink final : public TextWriter::Sink {
 public:
  explicit GzSink(gzFile f) : f_(f) {}
  ~GzSink() override { close(); }
  bool write(std::string_view s) override {
    // gzwrite takes an unsigned length: write huge texts in pieces.
    while (f_ && !s.empty()) {
      const auto piece = static_cast<unsigned>(std::min<std::size_t>(s.size(), 1u << 30));
      if (gzwrite(f_, s.data(), piece) != static_cast<int>(piece)) return false;
      s.remove_prefix(piece);
    }
    return f_ != nullptr;
  }
  bool flush() override { return f_ && gzflush(f_, Z_SYNC_FLUSH) == Z_OK; }
  bool close() override {
    if (!f_) return true;
    const bool ok = gzclose(f_) == Z_OK;
    f_ = nullptr;
    return ok;
  }
  [[nodiscard]] bool open() const override { return f_ != nullptr; }

 private:
  gzFile f_;
};

}  // namespace

TextWriter::TextWriter(std::unique_ptr<Sink> sink, std::string path)
    : sink_(std::move(sink)), path_(std::move(path)) {}
TextWriter::TextWriter(TextWriter&&) noexcept = default;
TextWriter& TextWriter::operator=(TextWriter&& other) noexcept {
  if (this != &other) {
    if (sink_) (void)sink_->close();
    sink_ = std::move(other.sink_);
    path_ = std::move(other.path_);
  }
  return *this;
}
TextWriter::~TextWriter() {
  if (sink_) (void)sink_->close();
}

Expected<TextWriter> TextWriter::open(const std::string& path, Compression compression, int level) {
  if (compression == Compression::Gzip) {
    const std::string mode = "wb" + std::to_string(std::clamp(level, 1, 9));
    gzFile f = gzopen(path.c_str(), mode.c_str());
    if (f == nullptr) return unexpected("cannot open '" + path + "' for writing: " + errno_text());
    gzbuffer(f, kChunk);
    return TextWriter(std::make_unique<GzSink>(f), path);
  }
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return unexpected("cannot open '" + path + "' for writing: " + errno_text());
  return TextWriter(std::make_unique<PlainSink>(f), path);
}

Expected<void> TextWriter::write(std::string_view text) {
  if (!is_open()) return unexpected("write to a closed file", path_);
  if (!sink_->write(text)) return unexpected("write failed: " + errno_text(), path_);
  return {};
}

Expected<void> TextWriter::flush() {
  if (!is_open()) return unexpected("flush of a closed file", path_);
  if (!sink_->flush()) return unexpected("flush failed: " + errno_text(), path_);
  return {};
}

Expected<void> TextWriter::close() {
  if (!sink_) return {};
  if (!sink_->close()) return unexpected("close failed: " + errno_text(), path_);
  return {};
}

bool TextWriter::is_open() const { return sink_ && sink_->open(); }

}  // namespace unison::logio
