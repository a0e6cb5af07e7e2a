#pragma once
// An in-memory time series: named columns, rows of doubles, stored row-major
// in one buffer. Reserve the rows up front and append() never allocates (the
// closed-loop runner logs from its control loop). to_csv() gives the file the
// experiments write (one header row, snake_case names with SI units).

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace qsddre::experiments {

class TimeSeries {
 public:
  TimeSeries() = default;
  /// Throws std::invalid_argument for an empty or duplicated column name.
  explicit TimeSeries(std::vector<std::string> columns);

  void reserve_rows(std::size_t rows) { values_.reserve(rows * columns_.size()); }
  /// Appends one row; throws std::invalid_argument when its width differs.
  void append(const Eigen::Ref<const Eigen::VectorXd>& row);

  [[nodiscard]] const std::vector<std::string>& columns() const { return columns_; }
  [[nodiscard]] std::size_t row_count() const { return columns_.empty() ? 0 : values_.size() / columns_.size(); }
  [[nodiscard]] std::size_t capacity_rows() const {
    return columns_.empty() ? 0 : values_.capacity() / columns_.size();
  }
  /// Index of a column; throws std::out_of_range naming it when absent.
  [[nodiscard]] std::size_t column_index(std::string_view name) const;
  [[nodiscard]] double value(std::size_t row, std::size_t column) const {
    return values_[row * columns_.size() + column];
  }
  /// One column as a vector (copies).
  [[nodiscard]] std::vector<double> column(std::string_view name) const;
  /// One row (copies).
  [[nodiscard]] Eigen::VectorXd row(std::size_t row) const;

  /// CSV with a header row; numbers with `significant` significant digits.
  [[nodiscard]] std::string to_csv(int significant = 12) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> values_;
};

}  // namespace qsddre::experiments
