#pragma once
// A trained network as the agent uses it: the Mlp plus what turns raw features into its inputs
// and its outputs back into units, and the identity of the feature definition it was trained on
// (STYLE "one feature definition": the agent refuses a weight file whose feature_set differs).
//
// Weight file (text, one record per line, '#' starts a comment line):
//   unison-mlp 1                          magic + format version
//   kind projector                        model kind (a token, e.g. "projector", "dynamics")
//   feature_set proj-v1                   feature-set version string (a token)
//   layers 10 32 32 1                     inputs, hidden..., outputs
//   activations tanh tanh linear          one per weight layer
//   input_mean m_1 .. m_n                 x_net = (x - input_mean) .* input_scale
//   input_scale s_1 .. s_n
//   output_scale s_1 .. s_m               y = y_net .* output_scale + output_offset
//   output_offset o_1 .. o_m
//   weights 1 32 10                       layer 1: then 32 rows of 10 numbers (W row by row)
//   <row> ...
//   bias 1 b_1 .. b_32
//   weights 2 ...                         ... for every layer
//   end
// Numbers are written in the shortest form that reads back to the identical double (fmt "{}"),
// so save -> load is exact. Errors name file:line.

#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>

#include "unison/base/expected.hpp"
#include "unison/nn/mlp.hpp"

namespace unison {

struct MlpModel {
  std::string kind;               ///< what the network predicts, e.g. "projector" (P) or "dynamics" (Δ)
  std::string feature_set;        ///< version string of the feature definition the inputs follow
  Eigen::VectorXd input_mean;     ///< per input, raw units
  Eigen::VectorXd input_scale;    ///< per input, 1/raw units
  Eigen::VectorXd output_scale;   ///< per output, raw units
  Eigen::VectorXd output_offset;  ///< per output, raw units
  Mlp net;

  /// A model with identity normalisation around `net`.
  static MlpModel identity(std::string kind, std::string feature_set, Mlp net);

  /// Raw features in, raw outputs out; no allocation (s from net.make_scratch()).
  void predict(std::span<const double> in, std::span<double> out, Mlp::Scratch& s) const;
  /// Batch version: in (inputs x N) raw, returns (outputs x N) raw.
  [[nodiscard]] Eigen::MatrixXd predict_batch(const Eigen::MatrixXd& in) const;

  /// Checks sizes agree (normalisation vectors vs layer sizes, scales finite and non-zero).
  [[nodiscard]] Expected<void> validate() const;

  friend bool operator==(const MlpModel&, const MlpModel&);
};

/// The weight-file text of a model.
[[nodiscard]] std::string to_text(const MlpModel& m);
/// Parses weight-file text; `source` names it in errors ("models/p.mlp" -> "models/p.mlp:12").
[[nodiscard]] Expected<MlpModel> parse_model(std::string_view text, std::string_view source = "<text>");
[[nodiscard]] Expected<MlpModel> load_model(const std::string& path);
[[nodiscard]] Expected<void> save_model(const MlpModel& m, const std::string& path);

}  // namespace unison
