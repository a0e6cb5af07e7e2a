// The dispatcher of kernel_dispatch.hpp: one table per compiled kernel set,
// the active one chosen by CPUID at the first call.
#include "solvers/riccati/dense/kernels/kernel_dispatch.hpp"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace qsddre::riccati::kernels {

// The entry points of each set, defined by kernels_<set>.cpp.
namespace baseline {
#include "solvers/riccati/dense/kernels/small_kernels_declarations.inc"
}  // namespace baseline
#if QSDDRE_HAVE_AVX2_FMA_KERNELS
namespace avx2_fma {
#include "solvers/riccati/dense/kernels/small_kernels_declarations.inc"
}  // namespace avx2_fma
#endif

namespace {

constexpr KernelTable kBaselineTable{
    KernelSet::Baseline,           baseline::invert_row_major_6,   baseline::invert_row_major_12,
    baseline::invert_row_major_24, baseline::solve_column_major_6, baseline::multiply_6,
    baseline::multiply_add_6,      baseline::multiply_subtract_6,  baseline::apply_symmetric_operator_6};
#if QSDDRE_HAVE_AVX2_FMA_KERNELS
constexpr KernelTable kAvx2FmaTable{KernelSet::Avx2Fma,
                                    avx2_fma::invert_row_major_6,
                                    avx2_fma::invert_row_major_12,
                                    avx2_fma::invert_row_major_24,
                                    avx2_fma::solve_column_major_6,
                                    avx2_fma::multiply_6,
                                    avx2_fma::multiply_add_6,
                                    avx2_fma::multiply_subtract_6,
                                    avx2_fma::apply_symmetric_operator_6};
#endif

bool cpu_has_avx2_fma() {
#if QSDDRE_HAVE_AVX2_FMA_KERNELS
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

const KernelTable& table_of(KernelSet set) {
#if QSDDRE_HAVE_AVX2_FMA_KERNELS
  if (set == KernelSet::Avx2Fma) return kAvx2FmaTable;
#endif
  (void)set;
  return kBaselineTable;
}

std::string valid_choices() {
  std::string out = "auto";
  for (KernelSet set : supported_kernel_sets()) out += ", " + std::string(to_string(set));
  return out;
}

}  // namespace

std::string_view to_string(KernelSet set) {
  return set == KernelSet::Avx2Fma ? "avx2_fma" : "baseline";
}

bool kernel_set_supported(KernelSet set) {
  return set == KernelSet::Baseline || cpu_has_avx2_fma();
}

std::vector<KernelSet> supported_kernel_sets() {
  std::vector<KernelSet> out{KernelSet::Baseline};
  if (kernel_set_supported(KernelSet::Avx2Fma)) out.push_back(KernelSet::Avx2Fma);
  return out;
}

KernelSet best_kernel_set() {
  return cpu_has_avx2_fma() ? KernelSet::Avx2Fma : KernelSet::Baseline;
}

KernelSet parse_kernel_set(std::string_view name) {
  if (name == "auto") return best_kernel_set();
  for (KernelSet set : {KernelSet::Baseline, KernelSet::Avx2Fma}) {
    if (name != to_string(set)) continue;
    if (!kernel_set_supported(set))
      throw std::invalid_argument("QSDDRE_KERNELS=" + std::string(name) +
                                  ": this build or CPU cannot run that kernel set (needs AVX2 and FMA on x86-64); "
                                  "valid choices here: " +
                                  valid_choices());
    return set;
  }
  throw std::invalid_argument(
      "QSDDRE_KERNELS=" + std::string(name) +
      ": unknown kernel set; valid choices: auto, baseline, avx2_fma (supported here: " + valid_choices() + ")");
}

KernelSet kernel_set_from_environment() {
  const char* value = std::getenv("QSDDRE_KERNELS");
  if (value == nullptr || *value == '\0') return best_kernel_set();
  try {
    return parse_kernel_set(value);
  } catch (const std::invalid_argument& error) {
    std::fprintf(stderr, "qsddre: %s\n", error.what());
    std::exit(2);
  }
}

std::atomic<const KernelTable*> detail::active_table{nullptr};

const KernelTable& detail::choose_kernels() {
  const KernelTable* table = nullptr;
  const KernelTable* chosen = &table_of(kernel_set_from_environment());
  // A concurrent first call chose the same table (same environment, same CPU).
  detail::active_table.compare_exchange_strong(table, chosen, std::memory_order_acq_rel);
  return *detail::active_table.load(std::memory_order_acquire);
}

void set_kernel_set(KernelSet set) {
  if (!kernel_set_supported(set))
    throw std::invalid_argument("kernel set " + std::string(to_string(set)) +
                                " is not supported by this build or CPU; valid choices: " + valid_choices());
  detail::active_table.store(&table_of(set), std::memory_order_release);
}

}  // namespace qsddre::riccati::kernels
