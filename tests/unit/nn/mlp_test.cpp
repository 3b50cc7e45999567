#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "unison/nn/float_mlp.hpp"
#include "unison/nn/model.hpp"

namespace unison {
namespace {

Mlp make_net(std::vector<int> sizes, std::vector<Activation> acts, std::uint64_t seed) {
  auto m = Mlp::create(std::move(sizes), std::move(acts));
  EXPECT_TRUE(m.has_value());
  SeededRng rng(seed);
  m->init_random(rng);
  // Non-zero biases so that their gradients are exercised too.
  for (int l = 0; l < m->num_layers(); ++l) {
    for (Eigen::Index i = 0; i < m->biases(l).size(); ++i) m->biases(l)(i) = rng.uniform(-0.5, 0.5);
  }
  return std::move(*m);
}

Eigen::MatrixXd random_matrix(Eigen::Index r, Eigen::Index c, Rng& rng, double lo = -1.5, double hi = 1.5) {
  Eigen::MatrixXd m(r, c);
  for (Eigen::Index j = 0; j < c; ++j) {
    for (Eigen::Index i = 0; i < r; ++i) m(i, j) = rng.uniform(lo, hi);
  }
  return m;
}

TEST(Mlp, CreateRejectsBadShapes) {
  EXPECT_FALSE(Mlp::create({3}, {}).has_value());
  EXPECT_FALSE(Mlp::create({3, 2}, {}).has_value());
  EXPECT_FALSE(Mlp::create({3, 0, 1}, {Activation::Tanh, Activation::Linear}).has_value());
  auto m = Mlp::create({10, 32, 32, 1}, {Activation::Tanh, Activation::Tanh, Activation::Linear});
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->num_parameters(), 10 * 32 + 32 + 32 * 32 + 32 + 32 + 1);
  EXPECT_EQ(m->num_layers(), 3);
}

TEST(Mlp, BackpropMatchesFiniteDifferences) {
  int checked = 0;
  double worst = 0.0;
  for (Activation hidden : {Activation::Tanh, Activation::Logistic, Activation::Relu, Activation::Linear}) {
    for (Activation out : {Activation::Linear, Activation::Tanh, Activation::Logistic}) {
      Mlp net = make_net({3, 5, 4, 2}, {hidden, hidden, out}, 7);
      SeededRng rng(11);
      const Eigen::MatrixXd x = random_matrix(3, 9, rng);
      const Eigen::MatrixXd y = random_matrix(2, 9, rng, -0.8, 0.8);
      // Chunk 4 < 9 patterns: the chunked accumulation is exercised too.
      Mlp::BatchScratch s = net.make_batch_scratch(4);
      Eigen::VectorXd grad;
      const double loss = net.loss_and_gradient(x, y, grad, s);
      EXPECT_NEAR(loss, net.loss(x, y), 1e-14);
      constexpr double h = 1e-6;
      for (Eigen::Index i = 0; i < net.num_parameters(); ++i) {
        Mlp p = net;
        p.parameters()(i) += h;
        const double lp = p.loss(x, y);
        p.parameters()(i) -= 2 * h;
        const double lm = p.loss(x, y);
        const double fd = (lp - lm) / (2 * h);
        const double err = std::abs(fd - grad(i)) / std::max(1e-3, std::abs(fd) + std::abs(grad(i)));
        worst = std::max(worst, err);
        EXPECT_LT(err, 1e-5) << to_string(hidden) << "/" << to_string(out) << " parameter " << i << " fd "
                             << fd << " backprop " << grad(i);
        ++checked;
      }
    }
  }
  std::printf("[nn] gradient check: %d partial derivatives, worst relative error %.2e\n", checked, worst);
}

TEST(Mlp, SingleSampleAgreesWithBatch) {
  Mlp net = make_net({10, 32, 32, 1}, {Activation::Tanh, Activation::Tanh, Activation::Linear}, 3);
  SeededRng rng(5);
  const Eigen::MatrixXd x = random_matrix(10, 50, rng);
  const Eigen::MatrixXd yb = net.forward_batch(x);
  Mlp::Scratch s = net.make_scratch();
  double worst = 0.0;
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    double out = 0.0;
    const Eigen::VectorXd col = x.col(j);
    net.forward(std::span<const double>(col.data(), 10), std::span<double>(&out, 1), s);
    worst = std::max(worst, std::abs(out - yb(0, j)));
    EXPECT_DOUBLE_EQ(net.forward(col)(0), out);
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(Mlp, ActivationsByHand) {
  auto m = Mlp::create({1, 1}, {Activation::Logistic});
  ASSERT_TRUE(m);
  m->weights(0)(0, 0) = 2.0;
  m->biases(0)(0) = -1.0;
  EXPECT_NEAR(m->forward(Eigen::VectorXd::Constant(1, 1.5))(0), 1.0 / (1.0 + std::exp(-2.0)), 1e-15);
  auto r = Mlp::create({1, 1}, {Activation::Relu});
  r->weights(0)(0, 0) = 1.0;
  EXPECT_EQ(r->forward(Eigen::VectorXd::Constant(1, -3.0))(0), 0.0);
  EXPECT_EQ(r->forward(Eigen::VectorXd::Constant(1, 3.0))(0), 3.0);
  for (Activation a : {Activation::Linear, Activation::Tanh, Activation::Logistic, Activation::Relu}) {
    EXPECT_EQ(activation_from_string(to_string(a)), a);
  }
  EXPECT_FALSE(activation_from_string("sigmoid"));
}

TEST(Mlp, TanhMatchesStdTanh) {
  // The vectorised tanh (via exp) against std::tanh, including saturation and tiny inputs.
  auto m = Mlp::create({1, 1}, {Activation::Tanh});
  m->weights(0)(0, 0) = 1.0;
  double worst = 0.0;
  int n = 0;
  for (double z = -30.0; z <= 30.0; z += 0.001, ++n) {
    worst = std::max(worst, std::abs(m->forward(Eigen::VectorXd::Constant(1, z))(0) - std::tanh(z)));
  }
  for (double z : {1e-300, -1e-12, 1e5, -1e300}) {
    worst = std::max(worst, std::abs(m->forward(Eigen::VectorXd::Constant(1, z))(0) - std::tanh(z)));
  }
  std::printf("[nn] tanh: %d points, worst absolute error vs std::tanh %.2e\n", n, worst);
  EXPECT_LT(worst, 1e-15);
}

MlpModel make_model() {
  MlpModel m = MlpModel::identity(
      "projector", "proj-v1",
      make_net({4, 6, 3, 2}, {Activation::Tanh, Activation::Relu, Activation::Linear}, 21));
  m.input_mean << 1.0 / 3.0, -2.5, 1e-300, 123456.789;
  m.input_scale << 0.1, 3.0, 1.0 / 7.0, 2e10;
  m.output_scale << 10.0, 0.3;
  m.output_offset << -1.0, 1.0 / 9.0;
  m.net.parameters()(0) = -1.2345678901234567e-200;
  m.net.parameters()(1) = 5e-324;  // denormal
  return m;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("unison_nn_test_" + name)).string();
}

TEST(MlpModel, PredictAppliesNormalisation) {
  const MlpModel m = make_model();
  const Eigen::Vector4d x(0.5, -2.0, 3.0, 123456.8);
  const Eigen::VectorXd xn = (x - m.input_mean).cwiseProduct(m.input_scale);
  const Eigen::VectorXd expect = m.net.forward(xn).cwiseProduct(m.output_scale) + m.output_offset;
  Mlp::Scratch s = m.net.make_scratch();
  double out[2];
  m.predict(std::span<const double>(x.data(), 4), out, s);
  EXPECT_DOUBLE_EQ(out[0], expect(0));
  EXPECT_DOUBLE_EQ(out[1], expect(1));
  const Eigen::MatrixXd b = m.predict_batch(x);
  EXPECT_NEAR(b(0, 0), expect(0), 1e-12);
  EXPECT_NEAR(b(1, 0), expect(1), 1e-12);
}

TEST(MlpModel, SaveLoadRoundTripIsExact) {
  const MlpModel m = make_model();
  const std::string path = temp_path("roundtrip.mlp");
  ASSERT_TRUE(save_model(m, path).has_value());
  auto back = load_model(path);
  ASSERT_TRUE(back.has_value()) << back.error().to_string();
  EXPECT_TRUE(*back == m);
  EXPECT_EQ(back->kind, "projector");
  EXPECT_EQ(back->feature_set, "proj-v1");
  EXPECT_EQ(back->net.parameters()(1), 5e-324);
  EXPECT_EQ(to_text(*back), to_text(m));
  // Seeded random round trips of random shapes.
  SeededRng rng(99);
  for (int k = 0; k < 20; ++k) {
    const int in = static_cast<int>(rng.uniform_int(1, 8)), hid = static_cast<int>(rng.uniform_int(1, 9));
    MlpModel r = MlpModel::identity(
        "dynamics", "dyn-v2", make_net({in, hid, 2}, {Activation::Logistic, Activation::Tanh}, 100 + k));
    for (Eigen::Index i = 0; i < r.net.num_parameters(); ++i) r.net.parameters()(i) = rng.normal(0.0, 1e3);
    auto t = parse_model(to_text(r));
    ASSERT_TRUE(t.has_value()) << t.error().to_string();
    EXPECT_TRUE(*t == r);
  }
  std::filesystem::remove(path);
}

// Replaces line `n` (1-based) of text.
std::string with_line(const std::string& text, int n, const std::string& repl) {
  std::string out;
  int i = 1;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t e = text.find('\n', pos);
    const std::string line = text.substr(pos, e - pos);
    out += (i == n ? repl : line) + "\n";
    pos = e + 1;
    ++i;
  }
  return out;
}

TEST(MlpModel, CorruptFilesGiveErrorsNamingTheLine) {
  const std::string good = to_text(make_model());
  // Line 1 magic, 2 kind, 3 feature_set, 4 layers, 5 activations, 6-9 normalisation,
  // 10 "weights 1 6 4", 11-16 its rows, 17 "bias 1 ...".
  struct Case {
    int line;
    std::string replacement;
    std::string message_part;
  };
  const std::vector<Case> cases{
      {1, "unison-mlp 7", "unsupported format version"},
      {4, "layers 4 6 x 2", "bad integer 'x'"},
      {5, "activations tanh softmax linear", "unknown activation 'softmax'"},
      {5, "activations tanh linear", "expected 3 activations"},
      {6, "input_mean 1 2 3", "expected 4 numbers, got 3"},
      {7, "input_scale 1 2 abc 4", "bad number 'abc'"},
      {8, "output_scale 1 nan", "bad number 'nan'"},
      {10, "weights 1 4 6", "expected 'weights 1 6 4'"},
      {12, "0.5 0.5 0.5", "expected 4 numbers, got 3"},
      {13, "1 2 3 4 5 6 7 8", "expected 4 numbers, got 8"},
      {17, "bias 2 1 2 3 4 5 6", "expected 'bias 1 ...'"},
      {17, "bias 1 1 2 3", "expected 6 numbers, got 3"},
      {17, "weights 2 3 6", "expected 'bias', got 'weights'"},
  };
  int checked = 0;
  for (const Case& c : cases) {
    const std::string path = "models/p.mlp";
    auto r = parse_model(with_line(good, c.line, c.replacement), path);
    ASSERT_FALSE(r.has_value()) << c.replacement;
    EXPECT_EQ(r.error().where, path + ":" + std::to_string(c.line))
        << c.replacement << ": " << r.error().to_string();
    EXPECT_NE(r.error().message.find(c.message_part), std::string::npos) << r.error().to_string();
    ++checked;
  }
  // Truncated file: the error names the last line present.
  const std::string truncated = good.substr(0, good.find("bias 2"));
  auto t = parse_model(truncated, "t.mlp");
  ASSERT_FALSE(t.has_value());
  EXPECT_NE(t.error().message.find("end of file"), std::string::npos) << t.error().to_string();
  EXPECT_EQ(t.error().where.rfind("t.mlp:", 0), 0u);
  // Trailing garbage.
  auto g = parse_model(good + "extra 1\n", "g.mlp");
  ASSERT_FALSE(g.has_value());
  EXPECT_NE(g.error().to_string().find("after 'end'"), std::string::npos);
  // Missing file.
  auto missing = load_model("/nonexistent/dir/x.mlp");
  ASSERT_FALSE(missing.has_value());
  EXPECT_EQ(missing.error().where, "/nonexistent/dir/x.mlp");
  std::printf("[nn] %d corrupt-line cases + truncated/trailing/missing all rejected with file:line\n",
              checked);
}

TEST(MlpModel, CommentsAndBlankLinesAreAllowed) {
  const MlpModel m = make_model();
  auto r = parse_model("# trained by learning/train_projector\n\n" + to_text(m));
  ASSERT_TRUE(r.has_value()) << r.error().to_string();
  EXPECT_TRUE(*r == m);
}

}  // namespace
}  // namespace unison

namespace unison {
namespace {

TEST(FloatMlp, AgreesWithTheDoubleModel) {
  // The single-precision inference copy gives MlpModel::predict's outputs to float precision, for
  // every activation, with a normalisation that is not the identity.
  SeededRng rng(11);
  double worst = 0.0;
  int checked = 0;
  for (const Activation hidden : {Activation::Tanh, Activation::Logistic, Activation::Relu}) {
    MlpModel m = MlpModel::identity("projector", "test",
                                    make_net({11, 32, 32, 1}, {hidden, hidden, Activation::Linear}, 3));
    m.input_mean = Eigen::VectorXd::Constant(11, 4.0);
    m.input_scale = Eigen::VectorXd::Constant(11, 0.05);
    m.output_scale = Eigen::VectorXd::Constant(1, 20.0);
    m.output_offset = Eigen::VectorXd::Constant(1, 15.0);
    const FloatMlp f(m);
    Mlp::Scratch s = m.net.make_scratch();
    for (int i = 0; i < 2000; ++i) {
      const Eigen::MatrixXd x = random_matrix(11, 1, rng, -40.0, 40.0);
      double want = 0.0, got = 0.0;
      m.predict(std::span<const double>(x.data(), 11), std::span<double>(&want, 1), s);
      f.predict(std::span<const double>(x.data(), 11), std::span<double>(&got, 1));
      worst = std::max(worst, std::fabs(got - want) / std::max(1.0, std::fabs(want)));
      ++checked;
    }
  }
  std::printf("%d predictions, worst relative difference %.2e\n", checked, worst);
  EXPECT_LT(worst, 1e-4);
}

}  // namespace
}  // namespace unison
