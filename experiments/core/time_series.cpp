#include "experiments/core/time_series.hpp"

#include <cstdio>
#include <set>
#include <stdexcept>

namespace qsddre::experiments {

TimeSeries::TimeSeries(std::vector<std::string> columns) : columns_(std::move(columns)) {
  std::set<std::string_view> seen;
  for (const auto& name : columns_) {
    if (name.empty()) throw std::invalid_argument("TimeSeries: empty column name");
    if (!seen.insert(name).second) throw std::invalid_argument("TimeSeries: duplicated column '" + name + "'");
  }
}

void TimeSeries::append(const Eigen::Ref<const Eigen::VectorXd>& row) {
  if (static_cast<std::size_t>(row.size()) != columns_.size())
    throw std::invalid_argument("TimeSeries: row has " + std::to_string(row.size()) + " values, series has " +
                                std::to_string(columns_.size()) + " columns");
  values_.insert(values_.end(), row.data(), row.data() + row.size());
}

std::size_t TimeSeries::column_index(std::string_view name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i)
    if (columns_[i] == name) return i;
  throw std::out_of_range("TimeSeries: no column '" + std::string(name) + "'");
}

std::vector<double> TimeSeries::column(std::string_view name) const {
  const std::size_t index = column_index(name);
  std::vector<double> out(row_count());
  for (std::size_t r = 0; r < out.size(); ++r) out[r] = value(r, index);
  return out;
}

Eigen::VectorXd TimeSeries::row(std::size_t row) const {
  Eigen::VectorXd out(static_cast<Eigen::Index>(columns_.size()));
  for (std::size_t c = 0; c < columns_.size(); ++c) out(static_cast<Eigen::Index>(c)) = value(row, c);
  return out;
}

std::string TimeSeries::to_csv(int significant) const {
  std::string out;
  for (std::size_t c = 0; c < columns_.size(); ++c) out += (c ? "," : "") + columns_[c];
  out += '\n';
  char buffer[40];
  for (std::size_t r = 0; r < row_count(); ++r) {
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      std::snprintf(buffer, sizeof buffer, "%.*g", significant, value(r, c));
      if (c) out += ',';
      out += buffer;
    }
    out += '\n';
  }
  return out;
}

}  // namespace qsddre::experiments
