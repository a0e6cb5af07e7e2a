#include "experiments/core/json_node.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace qsddre::experiments {

using nlohmann::json;

JsonNode::JsonNode(const json& value, std::string path, std::string_view source, std::string_view document)
    : value_(value), path_(std::move(path)), source_(source), document_(document) {
  if (!value_.is_object()) fail(path_, "must be an object, got " + type_of(value_));
}

void JsonNode::allow_only(std::initializer_list<std::string_view> keys) const {
  const std::set<std::string_view> known(keys);
  for (const auto& [key, v] : value_.items())
    if (known.count(key) == 0) fail(child(key), "unknown key");
}

JsonNode JsonNode::object(std::string_view key) const {
  return JsonNode(get(key), child(key), source_, document_);
}

double JsonNode::number(std::string_view key) const {
  return finite_number(get(key), child(key));
}

double JsonNode::positive(std::string_view key) const {
  const double v = number(key);
  if (!(v > 0.0)) fail(child(key), "must be > 0, got " + format(v));
  return v;
}

double JsonNode::non_negative(std::string_view key) const {
  const double v = number(key);
  if (v < 0.0) fail(child(key), "must be >= 0, got " + format(v));
  return v;
}

double JsonNode::in_range(std::string_view key, double lo, double hi) const {
  const double v = number(key);
  if (v < lo || v > hi) fail(child(key), "must be in [" + format(lo) + ", " + format(hi) + "], got " + format(v));
  return v;
}

long long JsonNode::integer(std::string_view key, long long lo, long long hi) const {
  const json& v = get(key);
  if (!v.is_number_integer() && !v.is_number_unsigned()) fail(child(key), "must be an integer, got " + type_of(v));
  if (v.is_number_unsigned() && v.get<unsigned long long>() > static_cast<unsigned long long>(hi))
    fail(child(key), "must be <= " + std::to_string(hi) + ", got " + v.dump());
  const long long i = v.get<long long>();
  if (i < lo || i > hi)
    fail(child(key), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(i));
  return i;
}

template <int Size>
Eigen::Matrix<double, Size, 1> JsonNode::vector(std::string_view key) const {
  const json& a = get(key);
  if (!a.is_array()) fail(child(key), "must be an array of " + std::to_string(Size) + " numbers, got " + type_of(a));
  if (a.size() != static_cast<std::size_t>(Size))
    fail(child(key), "must have " + std::to_string(Size) + " entries, got " + std::to_string(a.size()));
  Eigen::Matrix<double, Size, 1> out;
  for (int i = 0; i < Size; ++i)
    out(i) = finite_number(a[static_cast<std::size_t>(i)], child(key) + "/" + std::to_string(i));
  return out;
}

template <int Size>
Eigen::Matrix<double, Size, 1> JsonNode::non_negative_vector(std::string_view key) const {
  auto v = vector<Size>(key);
  for (int i = 0; i < Size; ++i)
    if (v(i) < 0.0) fail(child(key) + "/" + std::to_string(i), "must be >= 0, got " + format(v(i)));
  return v;
}

template <int Size>
Eigen::Matrix<double, Size, 1> JsonNode::positive_vector(std::string_view key) const {
  auto v = vector<Size>(key);
  for (int i = 0; i < Size; ++i)
    if (!(v(i) > 0.0)) fail(child(key) + "/" + std::to_string(i), "must be > 0, got " + format(v(i)));
  return v;
}

template Eigen::Matrix<double, 2, 1> JsonNode::vector<2>(std::string_view) const;
template Eigen::Matrix<double, 3, 1> JsonNode::vector<3>(std::string_view) const;
template Eigen::Matrix<double, 6, 1> JsonNode::vector<6>(std::string_view) const;
template Eigen::Matrix<double, 3, 1> JsonNode::non_negative_vector<3>(std::string_view) const;
template Eigen::Matrix<double, 6, 1> JsonNode::non_negative_vector<6>(std::string_view) const;
template Eigen::Matrix<double, 3, 1> JsonNode::positive_vector<3>(std::string_view) const;
template Eigen::Matrix<double, 6, 1> JsonNode::positive_vector<6>(std::string_view) const;

std::string JsonNode::string(std::string_view key) const {
  const json& s = get(key);
  if (!s.is_string()) fail(child(key), "must be a string, got " + type_of(s));
  return s.get<std::string>();
}

std::vector<std::string> JsonNode::strings(std::string_view key) const {
  const json& a = get(key);
  if (!a.is_array() || a.empty()) fail(child(key), "must be a non-empty array of strings, got " + type_of(a));
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_string()) fail(child(key) + "/" + std::to_string(i), "must be a string, got " + type_of(a[i]));
    out.push_back(a[i].get<std::string>());
  }
  return out;
}

void JsonNode::fail(const std::string& path, const std::string& problem) const {
  throw InputError(std::string(document_) + " " + std::string(source_) + ": " + (path.empty() ? "/" : path) + ": " +
                   problem);
}

const json& JsonNode::get(std::string_view key) const {
  const auto it = value_.find(key);
  if (it == value_.end()) fail(child(key), "missing key");
  return *it;
}

double JsonNode::finite_number(const json& v, const std::string& path) const {
  if (!v.is_number()) fail(path, "must be a number, got " + type_of(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(path, "must be finite, got " + format(d));
  return d;
}

std::string JsonNode::type_of(const json& v) {
  if (v.is_string()) return "string \"" + v.get<std::string>() + "\"";
  return std::string(v.type_name()) + (v.is_primitive() && !v.is_null() ? " " + v.dump() : "");
}

std::string JsonNode::format(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

namespace {

/// A literal that overflows double (1e999) is the only way JSON text can
/// carry a non-finite number, and nlohmann rejects it while lexing, before any
/// path is known. Locate it: "line L, key "K"" from the literal in the message.
std::string overflow_location(std::string_view text, const std::string& message) {
  const auto open = message.find('\'');
  const auto close = message.rfind('\'');
  if (open == std::string::npos || close <= open) return "a number";
  const std::string literal = message.substr(open + 1, close - open - 1);
  const auto at = text.find(literal);
  if (at == std::string_view::npos) return "number " + literal;
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  std::string where = "line " + std::to_string(line);
  const auto colon = text.rfind(':', at);
  if (colon != std::string_view::npos) {
    const auto key_end = text.rfind('"', colon);
    const auto key_begin = key_end == std::string_view::npos ? key_end : text.rfind('"', key_end - 1);
    if (key_begin != std::string_view::npos)
      where += ", key \"" + std::string(text.substr(key_begin + 1, key_end - key_begin - 1)) + "\"";
  }
  return where + ", number " + literal;
}

}  // namespace

json parse_json_document(std::string_view text, std::string_view source, std::string_view document) {
  const std::string prefix = std::string(document) + " " + std::string(source) + ": ";
  try {
    return json::parse(text);
  } catch (const json::out_of_range& e) {
    throw InputError(prefix + overflow_location(text, e.what()) + ": must be finite (" + e.what() + ")");
  } catch (const json::exception& e) {
    throw InputError(prefix + "not valid JSON: " + e.what());
  }
}

}  // namespace qsddre::experiments
