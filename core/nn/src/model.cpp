#include "unison/nn/model.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

namespace unison {
namespace {

constexpr std::string_view kMagic = "unison-mlp";
constexpr int kFormatVersion = 1;

void append_numbers(std::string& out, const double* v, Eigen::Index n) {
  for (Eigen::Index i = 0; i < n; ++i) fmt::format_to(std::back_inserter(out), " {}", v[i]);
}

// The lines of the text, comments and blank lines skipped, each with its 1-based line number.
struct Line {
  int number = 0;
  std::vector<std::string_view> tokens;
};

std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> lines;
  int number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(pos, end - pos);
    ++number;
    pos = end + 1;
    Line line{number, {}};
    std::size_t i = 0;
    while (i < l.size()) {
      while (i < l.size() && (l[i] == ' ' || l[i] == '\t' || l[i] == '\r')) ++i;
      if (i >= l.size() || l[i] == '#') break;
      std::size_t j = i;
      while (j < l.size() && l[j] != ' ' && l[j] != '\t' && l[j] != '\r') ++j;
      line.tokens.push_back(l.substr(i, j - i));
      i = j;
    }
    if (!line.tokens.empty()) lines.push_back(std::move(line));
    if (end == text.size()) break;
  }
  return lines;
}

class Reader {
 public:
  Reader(std::string_view text, std::string_view source) : lines_(split_lines(text)), source_(source) {}

  Unexpected error(const std::string& msg) const {
    const int n = idx_ < lines_.size() ? lines_[idx_].number : (lines_.empty() ? 1 : lines_.back().number);
    return unexpected(msg, std::string(source_) + ":" + std::to_string(n));
  }
  Unexpected error_at(int line, const std::string& msg) const {
    return unexpected(msg, std::string(source_) + ":" + std::to_string(line));
  }
  bool done() const { return idx_ >= lines_.size(); }
  const Line& peek() const { return lines_[idx_]; }
  void next() { ++idx_; }

  /// The next line, which must start with `key`; returns its tokens after the key.
  Expected<Line> expect(std::string_view key) {
    if (done()) return error("unexpected end of file, expected '" + std::string(key) + "'");
    Line l = lines_[idx_];
    if (l.tokens[0] != key) {
      return error("expected '" + std::string(key) + "', got '" + std::string(l.tokens[0]) + "'");
    }
    l.tokens.erase(l.tokens.begin());
    ++idx_;
    return l;
  }

 private:
  std::vector<Line> lines_;
  std::size_t idx_ = 0;
  std::string_view source_;
};

Expected<double> to_double(std::string_view tok) {
  double v = 0.0;
  const auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (ec != std::errc{} || p != tok.data() + tok.size() || !std::isfinite(v)) {
    return unexpected("bad number '" + std::string(tok) + "'");
  }
  return v;
}

Expected<int> to_int(std::string_view tok) {
  int v = 0;
  const auto [p, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (ec != std::errc{} || p != tok.data() + tok.size())
    return unexpected("bad integer '" + std::string(tok) + "'");
  return v;
}

// Reads exactly n numbers from the tokens [first, end) of line l into out.
Expected<void> read_numbers(const Reader& r, const Line& l, std::size_t first, Eigen::Index n, double* out) {
  const std::size_t have = l.tokens.size() - first;
  if (static_cast<Eigen::Index>(have) != n) {
    return r.error_at(l.number, "expected " + std::to_string(n) + " numbers, got " + std::to_string(have));
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    auto v = to_double(l.tokens[first + static_cast<std::size_t>(i)]);
    if (!v) return r.error_at(l.number, v.error().message);
    out[i] = *v;
  }
  return {};
}

Expected<Eigen::VectorXd> read_vector(Reader& r, std::string_view key, Eigen::Index n) {
  auto l = r.expect(key);
  if (!l) return unexpected(l.error());
  Eigen::VectorXd v(n);
  if (auto ok = read_numbers(r, *l, 0, n, v.data()); !ok) return unexpected(ok.error());
  return v;
}

}  // namespace

MlpModel MlpModel::identity(std::string kind, std::string feature_set, Mlp net) {
  MlpModel m;
  m.kind = std::move(kind);
  m.feature_set = std::move(feature_set);
  m.input_mean = Eigen::VectorXd::Zero(net.num_inputs());
  m.input_scale = Eigen::VectorXd::Ones(net.num_inputs());
  m.output_scale = Eigen::VectorXd::Ones(net.num_outputs());
  m.output_offset = Eigen::VectorXd::Zero(net.num_outputs());
  m.net = std::move(net);
  return m;
}

void MlpModel::predict(std::span<const double> in, std::span<double> out, Mlp::Scratch& s) const {
  const int n = net.num_inputs();
  assert(static_cast<int>(in.size()) == n);
  // The normalised input goes into the scratch's b buffer: forward() reads it before it first
  // writes b (layer 0 writes a), so the buffers do not overlap in use.
  Eigen::Map<const Eigen::VectorXd> x(in.data(), n);
  s.b.head(n) = (x - input_mean).cwiseProduct(input_scale);
  net.forward(std::span<const double>(s.b.data(), static_cast<std::size_t>(n)), out, s);
  Eigen::Map<Eigen::VectorXd> y(out.data(), net.num_outputs());
  y = y.cwiseProduct(output_scale) + output_offset;
}

Eigen::MatrixXd MlpModel::predict_batch(const Eigen::MatrixXd& in) const {
  const Eigen::MatrixXd x = (in.colwise() - input_mean).array().colwise() * input_scale.array();
  Eigen::MatrixXd y = net.forward_batch(x);
  y = (y.array().colwise() * output_scale.array()).matrix();
  y.colwise() += output_offset;
  return y;
}

Expected<void> MlpModel::validate() const {
  if (net.num_layers() == 0) return unexpected("model has no network");
  if (input_mean.size() != net.num_inputs() || input_scale.size() != net.num_inputs()) {
    return unexpected("input normalisation has " + std::to_string(input_mean.size()) + "/" +
                      std::to_string(input_scale.size()) + " entries for " +
                      std::to_string(net.num_inputs()) + " inputs");
  }
  if (output_scale.size() != net.num_outputs() || output_offset.size() != net.num_outputs()) {
    return unexpected("output scaling does not match " + std::to_string(net.num_outputs()) + " outputs");
  }
  if (!input_scale.allFinite() || !input_mean.allFinite() || !output_scale.allFinite() ||
      !output_offset.allFinite() || !net.parameters().allFinite()) {
    return unexpected("model contains a non-finite number");
  }
  if ((input_scale.array() == 0.0).any() || (output_scale.array() == 0.0).any()) {
    return unexpected("a scale is zero");
  }
  auto is_token = [](const std::string& s) {
    return !s.empty() && s.find_first_of(" \t\r\n#") == std::string::npos;
  };
  if (!is_token(kind) || !is_token(feature_set))
    return unexpected("kind and feature_set must be non-empty tokens");
  return {};
}

bool operator==(const MlpModel& a, const MlpModel& b) {
  auto same = [](const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
    return x.size() == y.size() && x == y;
  };
  return a.kind == b.kind && a.feature_set == b.feature_set && same(a.input_mean, b.input_mean) &&
         same(a.input_scale, b.input_scale) && same(a.output_scale, b.output_scale) &&
         same(a.output_offset, b.output_offset) && a.net == b.net;
}

std::string to_text(const MlpModel& m) {
  std::string out;
  fmt::format_to(std::back_inserter(out), "{} {}\nkind {}\nfeature_set {}\nlayers", kMagic, kFormatVersion,
                 m.kind, m.feature_set);
  for (int n : m.net.layer_sizes()) fmt::format_to(std::back_inserter(out), " {}", n);
  out += "\nactivations";
  for (Activation a : m.net.activations()) fmt::format_to(std::back_inserter(out), " {}", to_string(a));
  out += "\ninput_mean";
  append_numbers(out, m.input_mean.data(), m.input_mean.size());
  out += "\ninput_scale";
  append_numbers(out, m.input_scale.data(), m.input_scale.size());
  out += "\noutput_scale";
  append_numbers(out, m.output_scale.data(), m.output_scale.size());
  out += "\noutput_offset";
  append_numbers(out, m.output_offset.data(), m.output_offset.size());
  out += '\n';
  for (int l = 0; l < m.net.num_layers(); ++l) {
    const auto w = m.net.weights(l);
    fmt::format_to(std::back_inserter(out), "weights {} {} {}\n", l + 1, w.rows(), w.cols());
    for (Eigen::Index i = 0; i < w.rows(); ++i) {
      for (Eigen::Index j = 0; j < w.cols(); ++j)
        fmt::format_to(std::back_inserter(out), "{}{}", j ? " " : "", w(i, j));
      out += '\n';
    }
    const auto b = m.net.biases(l);
    fmt::format_to(std::back_inserter(out), "bias {}", l + 1);
    append_numbers(out, b.data(), b.size());
    out += '\n';
  }
  out += "end\n";
  return out;
}

Expected<MlpModel> parse_model(std::string_view text, std::string_view source) {
  Reader r(text, source);
  MlpModel m;
  {
    auto l = r.expect(kMagic);
    if (!l) return unexpected(l.error());
    if (l->tokens.size() != 1 || l->tokens[0] != std::to_string(kFormatVersion)) {
      return r.error_at(l->number, "unsupported format version (this reader knows " + std::string(kMagic) +
                                       " " + std::to_string(kFormatVersion) + ")");
    }
  }
  for (auto [key, dst] :
       {std::pair<std::string_view, std::string*>{"kind", &m.kind}, {"feature_set", &m.feature_set}}) {
    auto l = r.expect(key);
    if (!l) return unexpected(l.error());
    if (l->tokens.size() != 1)
      return r.error_at(l->number, "'" + std::string(key) + "' takes exactly one token");
    *dst = std::string(l->tokens[0]);
  }
  std::vector<int> sizes;
  {
    auto l = r.expect("layers");
    if (!l) return unexpected(l.error());
    for (auto t : l->tokens) {
      auto v = to_int(t);
      if (!v) return r.error_at(l->number, v.error().message);
      if (*v <= 0 || *v > 100000) return r.error_at(l->number, "bad layer size '" + std::string(t) + "'");
      sizes.push_back(*v);
    }
    if (sizes.size() < 2) return r.error_at(l->number, "need at least 2 layer sizes");
  }
  std::vector<Activation> acts;
  int acts_line = 0;
  {
    auto l = r.expect("activations");
    if (!l) return unexpected(l.error());
    acts_line = l->number;
    for (auto t : l->tokens) {
      auto a = activation_from_string(t);
      if (!a) return r.error_at(l->number, "unknown activation '" + std::string(t) + "'");
      acts.push_back(*a);
    }
  }
  auto net = Mlp::create(sizes, acts);
  if (!net) return r.error_at(acts_line, net.error().message);
  m.net = std::move(*net);
  const Eigen::Index n_in = m.net.num_inputs(), n_out = m.net.num_outputs();
  auto im = read_vector(r, "input_mean", n_in);
  if (!im) return unexpected(im.error());
  auto is = read_vector(r, "input_scale", n_in);
  if (!is) return unexpected(is.error());
  auto os = read_vector(r, "output_scale", n_out);
  if (!os) return unexpected(os.error());
  auto oo = read_vector(r, "output_offset", n_out);
  if (!oo) return unexpected(oo.error());
  m.input_mean = std::move(*im);
  m.input_scale = std::move(*is);
  m.output_scale = std::move(*os);
  m.output_offset = std::move(*oo);
  for (int layer = 0; layer < m.net.num_layers(); ++layer) {
    auto l = r.expect("weights");
    if (!l) return unexpected(l.error());
    auto w = m.net.weights(layer);
    const std::string want =
        std::to_string(layer + 1) + " " + std::to_string(w.rows()) + " " + std::to_string(w.cols());
    if (l->tokens.size() != 3 ||
        std::string(l->tokens[0]) + " " + std::string(l->tokens[1]) + " " + std::string(l->tokens[2]) !=
            want) {
      return r.error_at(l->number, "expected 'weights " + want + "'");
    }
    std::vector<double> row(static_cast<std::size_t>(w.cols()));
    for (Eigen::Index i = 0; i < w.rows(); ++i) {
      if (r.done())
        return r.error("unexpected end of file in the weights of layer " + std::to_string(layer + 1));
      const Line& rl = r.peek();
      if (auto ok = read_numbers(r, rl, 0, w.cols(), row.data()); !ok) return unexpected(ok.error());
      for (Eigen::Index j = 0; j < w.cols(); ++j) w(i, j) = row[static_cast<std::size_t>(j)];
      r.next();
    }
    auto bl = r.expect("bias");
    if (!bl) return unexpected(bl.error());
    if (bl->tokens.empty() || bl->tokens[0] != std::to_string(layer + 1)) {
      return r.error_at(bl->number, "expected 'bias " + std::to_string(layer + 1) + " ...'");
    }
    auto b = m.net.biases(layer);
    if (auto ok = read_numbers(r, *bl, 1, b.size(), b.data()); !ok) return unexpected(ok.error());
  }
  {
    auto l = r.expect("end");
    if (!l) return unexpected(l.error());
    if (!l->tokens.empty()) return r.error_at(l->number, "unexpected tokens after 'end'");
  }
  if (!r.done()) return r.error("unexpected content after 'end'");
  if (auto ok = m.validate(); !ok) return unexpected(ok.error().message, std::string(source));
  return m;
}

Expected<MlpModel> load_model(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return unexpected("cannot open weight file", path);
  std::ostringstream ss;
  ss << f.rdbuf();
  return parse_model(ss.str(), path);
}

Expected<void> save_model(const MlpModel& m, const std::string& path) {
  if (auto ok = m.validate(); !ok) return unexpected(ok.error().message, path);
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) return unexpected("cannot write weight file", path);
  f << to_text(m);
  f.close();
  if (!f) return unexpected("error while writing weight file", path);
  return {};
}

}  // namespace unison
