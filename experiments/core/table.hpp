#pragma once
// One table writer for every experiment: Markdown for stdout and table.md,
// CSV (one header row, snake_case columns with SI units in the name) for
// table.csv. Cells are strings; numbers are formatted by the caller's choice
// of precision through Table::number().

#include <string>
#include <vector>

namespace qsddre::experiments {

class Table {
 public:
  explicit Table(std::vector<std::string> columns);

  /// Appends a row; throws std::invalid_argument if its width differs.
  void add_row(std::vector<std::string> cells);

  /// Formats a number with `significant` significant digits; NaN -> "nan".
  [[nodiscard]] static std::string number(double value, int significant = 6);

  [[nodiscard]] std::string markdown() const;
  [[nodiscard]] std::string csv() const;

  [[nodiscard]] const std::vector<std::string>& columns() const { return columns_; }
  [[nodiscard]] const std::vector<std::vector<std::string>>& rows() const { return rows_; }

 private:
  std::vector<std::string> columns_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace qsddre::experiments
