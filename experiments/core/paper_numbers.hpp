#pragma once
// The numbers the paper reports (Nekoo et al. 2022), beside which the
// experiments print theirs: Table I (Section 7.1) and the Cobra's final error
// (Section 7.2). Only the paper's own scenarios get these columns.

#include <optional>
#include <string_view>

namespace qsddre::experiments::paper {

struct TableIRow {
  double position_error_mm;
  double energy;
};

/// Table I: final position error and energy of PD, SMC and SDDRE.
[[nodiscard]] inline std::optional<TableIRow> table_i(std::string_view controller) {
  if (controller == "pd") return TableIRow{35.99, 46.3504};
  if (controller == "smc") return TableIRow{12.26, 46.4512};
  if (controller == "sddre") return TableIRow{4.69, 46.3102};
  return std::nullopt;
}

/// Section 7.2: the SDDRE's final error after the Cobra (the only number given).
inline constexpr double kCobraSddrePositionErrorMm = 7.75;

}  // namespace qsddre::experiments::paper
