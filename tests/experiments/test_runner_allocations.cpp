// The control loop allocates nothing beyond the time series reserved up
// front: the number of heap allocations of a run must not depend on the
// number of control steps. Counts every malloc-family call (Eigen and
// operator new both end there) by interposing glibc's allocator; this binary
// holds only this test, so the interposition touches nothing else.
#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>

#include "experiments/core/closed_loop_runner.hpp"
#include "models/control/hover_controller.hpp"
#include "models/quadrotor/quaternion_plant.hpp"

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* pointer);
}

namespace {
std::atomic<long> g_allocations{0};
}

extern "C" {
void* malloc(std::size_t size) {
  ++g_allocations;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  ++g_allocations;
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  ++g_allocations;
  return __libc_realloc(pointer, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  ++g_allocations;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  ++g_allocations;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  ++g_allocations;
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : 12;  // ENOMEM
}
void free(void* pointer) {
  __libc_free(pointer);
}
}

namespace qsddre::experiments {
namespace {

long allocations_of_run(const std::string& integrator, double final_time_s) {
  const quadrotor::QuadrotorParameters parameters;
  quadrotor::QuaternionPlant plant(parameters);
  control::HoverController hover(parameters, control::PlantKind::Quaternion);
  ClosedLoopOptions options;
  options.integrator = integrator;
  options.final_time_s = final_time_s;
  options.renormalisation = QuaternionRenormalisation::EveryControlStep;
  ClosedLoopRunner runner(plant, hover, options);
  Eigen::VectorXd x0 = plant.rest_state(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, -0.2, 0.3));
  x0(quadrotor::quaternion_state::kBodyRate) = 1.0;  // tumbling: every part of the RHS works
  (void)runner.run(x0, {});                          // warm-up: integrator workspaces sized on first use
  const long before = g_allocations.load();
  const RunResult result = runner.run(x0, {});
  const long count = g_allocations.load() - before;
  EXPECT_TRUE(result.completed()) << result.message;
  return count;
}

TEST(RunnerAllocations, IndependentOfTheNumberOfControlSteps) {
  // rk4 allocates nothing per step, so any growth here is the runner's.
  const long short_run = allocations_of_run("rk4", 0.1);  // 100 control steps
  const long long_run = allocations_of_run("rk4", 0.5);   // 500 control steps
  EXPECT_EQ(short_run, long_run) << short_run << " allocations for 100 steps, " << long_run << " for 500";
  // cvode, measured (not the runner's): allocations per interval inside the
  // integrator call, recorded for the integrator's owner.
  const double cvode_per_interval =
      static_cast<double>(allocations_of_run("cvode", 0.5) - allocations_of_run("cvode", 0.1)) / 400.0;
  ::testing::Test::RecordProperty("cvode_allocations_per_interval", std::to_string(cvode_per_interval));
}

}  // namespace
}  // namespace qsddre::experiments
