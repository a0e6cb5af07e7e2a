// The name -> object registry every plug point uses.
#include <gtest/gtest.h>

#include "solvers/common/registry.hpp"

namespace {

struct Widget {
  virtual ~Widget() = default;
  virtual std::string name() const = 0;
};
struct Options {};
struct Named : Widget {
  explicit Named(std::string n) : n_(std::move(n)) {}
  std::string name() const override { return n_; }
  std::string n_;
};

qsddre::Registry<Widget, Options> make_registry() {
  qsddre::Registry<Widget, Options> r("widget");
  for (const char* n : {"zeta", "alpha", "mid"})
    r.add(n, std::string("the ") + n, [n](const Options&) { return std::make_unique<Named>(n); });
  return r;
}

TEST(Registry, NamesAreSortedAndRoundTrip) {
  const auto r = make_registry();
  EXPECT_EQ(r.names(), (std::vector<std::string>{"alpha", "mid", "zeta"}));
  for (const auto& n : r.names()) EXPECT_EQ(r.create(n)->name(), n);
  EXPECT_EQ(r.description("mid"), "the mid");
}

TEST(Registry, UnknownNameListsValidChoices) {
  const auto r = make_registry();
  try {
    (void)r.create("gamma");
    FAIL() << "expected UnknownNameError";
  } catch (const qsddre::UnknownNameError& e) {
    EXPECT_STREQ(e.what(), "unknown widget \"gamma\"; valid choices: alpha, mid, zeta");
  }
}

TEST(Registry, UnknownNameSuggestsTheNearestOne) {
  const auto r = make_registry();
  // "alpa": one insertion from alpha; "mod": one substitution from mid; "zetta": one deletion from zeta
  EXPECT_EQ(r.nearest_name("alpa"), "alpha");
  EXPECT_EQ(r.nearest_name("mod"), "mid");
  EXPECT_EQ(r.nearest_name("zetta"), "zeta");
  EXPECT_EQ(r.nearest_name("completely-different"), "");
  EXPECT_EQ(r.nearest_name(""), "");
  EXPECT_EQ(r.unknown_name_message("alpa"),
            "unknown widget \"alpa\" (did you mean \"alpha\"?); valid choices: alpha, mid, zeta");
}

TEST(Registry, DuplicateAndEmptyNamesAreRejected) {
  auto r = make_registry();
  auto factory = [](const Options&) { return std::make_unique<Named>("x"); };
  EXPECT_THROW(r.add("alpha", "", factory), std::invalid_argument);
  EXPECT_THROW(r.add("", "", factory), std::invalid_argument);
}

}  // namespace
