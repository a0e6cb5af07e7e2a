#pragma once
// A validating reader over one JSON object of an input file (scenario,
// campaign): every accessor names the JSON-pointer path of the key in its
// error, so a user is told which key is wrong and why (missing key, wrong
// type, non-finite number, out-of-range value, unknown key). Errors are
// InputError("<document> <source>: <path>: <problem>").
//
// Internal to qsddre::experiments (nlohmann-json is a private dependency):
// include it from .cpp files only.

#include <Eigen/Core>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "experiments/core/scenario.hpp"

namespace qsddre::experiments {

class JsonNode {
 public:
  /// document names the kind of file in messages ("scenario", "campaign").
  JsonNode(const nlohmann::json& value, std::string path, std::string_view source, std::string_view document);

  /// Rejects keys this reader does not know (a typo must not be ignored).
  void allow_only(std::initializer_list<std::string_view> keys) const;

  [[nodiscard]] bool has(std::string_view key) const { return value_.contains(key); }
  [[nodiscard]] const nlohmann::json& raw(std::string_view key) const { return get(key); }

  [[nodiscard]] JsonNode object(std::string_view key) const;
  [[nodiscard]] double number(std::string_view key) const;
  [[nodiscard]] double positive(std::string_view key) const;
  [[nodiscard]] double non_negative(std::string_view key) const;
  /// A number in [lo, hi].
  [[nodiscard]] double in_range(std::string_view key, double lo, double hi) const;
  /// An integer in [lo, hi] (a JSON number with no fractional part).
  [[nodiscard]] long long integer(std::string_view key, long long lo, long long hi) const;

  template <int Size>
  [[nodiscard]] Eigen::Matrix<double, Size, 1> vector(std::string_view key) const;
  template <int Size>
  [[nodiscard]] Eigen::Matrix<double, Size, 1> non_negative_vector(std::string_view key) const;
  template <int Size>
  [[nodiscard]] Eigen::Matrix<double, Size, 1> positive_vector(std::string_view key) const;

  [[nodiscard]] std::string string(std::string_view key) const;
  [[nodiscard]] std::vector<std::string> strings(std::string_view key) const;

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const;
  [[nodiscard]] std::string child(std::string_view key) const { return path_ + "/" + std::string(key); }

  [[nodiscard]] static std::string format(double v);

 private:
  const nlohmann::json& get(std::string_view key) const;
  double finite_number(const nlohmann::json& v, const std::string& path) const;
  static std::string type_of(const nlohmann::json& v);

  const nlohmann::json& value_;
  std::string path_;
  std::string_view source_;
  std::string_view document_;
};

/// Parses JSON text; a syntax error or an overflowing literal (1e999, the
/// only way JSON text carries a non-finite number) becomes an InputError
/// naming the line and key.
[[nodiscard]] nlohmann::json parse_json_document(std::string_view text, std::string_view source,
                                                 std::string_view document);

extern template Eigen::Matrix<double, 2, 1> JsonNode::vector<2>(std::string_view) const;
extern template Eigen::Matrix<double, 3, 1> JsonNode::vector<3>(std::string_view) const;
extern template Eigen::Matrix<double, 6, 1> JsonNode::vector<6>(std::string_view) const;
extern template Eigen::Matrix<double, 3, 1> JsonNode::non_negative_vector<3>(std::string_view) const;
extern template Eigen::Matrix<double, 6, 1> JsonNode::non_negative_vector<6>(std::string_view) const;
extern template Eigen::Matrix<double, 3, 1> JsonNode::positive_vector<3>(std::string_view) const;
extern template Eigen::Matrix<double, 6, 1> JsonNode::positive_vector<6>(std::string_view) const;

}  // namespace qsddre::experiments
