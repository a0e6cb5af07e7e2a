// The integrator registry lists the built-ins and round-trips their names.
#include <gtest/gtest.h>

#include "solvers/ode/integrator.hpp"
#include "tests/solvers/ode/test_ode_systems.hpp"

namespace qsddre::ode {
namespace {

TEST(IntegratorRegistry, ListsTheBuiltInsSorted) {
  const auto names = integrator_registry().names();
  EXPECT_EQ(names, (std::vector<std::string>{"cvode", "rk4"}));
}

TEST(IntegratorRegistry, RoundTripsNameToObjectToName) {
  for (const auto& name : integrator_registry().names()) {
    const auto integrator = integrator_registry().create(name);
    EXPECT_EQ(integrator->name(), name);
    EXPECT_FALSE(integrator_registry().description(name).empty());
  }
}

TEST(IntegratorRegistry, EveryIntegratorSolvesTheOscillator) {
  IntegratorOptions options;
  options.max_step_s = 1e-3;
  for (const auto& name : integrator_registry().names()) {
    const auto integrator = integrator_registry().create(name, options);
    Eigen::VectorXd x = testing::oscillator_solution(0.0);
    const auto result = integrator->integrate(testing::oscillator(), 0.0, 1.0, x);
    ASSERT_TRUE(result.ok()) << name << ": " << result.message;
    // rk4 with h = 1e-3: ~1e-13; cvode rtol 1e-8: ~1e-8 (weighted, amplitude 2).
    EXPECT_LE((x - testing::oscillator_solution(1.0)).norm(), 1e-7) << name;
  }
}

TEST(IntegratorRegistry, UnknownNameListsTheValidOnes) {
  try {
    (void)integrator_registry().create("euler");
    FAIL() << "expected UnknownNameError";
  } catch (const UnknownNameError& e) {
    EXPECT_NE(std::string(e.what()).find("cvode, rk4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace qsddre::ode
