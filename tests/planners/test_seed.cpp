// Planner tests run with a fixed OMPL seed so that a failure can be reproduced exactly
// (CTest runs each test case in its own process; CGRASP_TEST_SEED overrides the seed).
// The planners' success rates over many seeds are measured by the benchmarks instead.
#include <ompl/util/RandomNumbers.h>

#include <cstdlib>

namespace {
const bool seeded = [] {
  const char* env = std::getenv("CGRASP_TEST_SEED");
  ompl::RNG::setSeed(
      env != nullptr ? static_cast<std::uint_fast32_t>(std::strtoul(env, nullptr, 10)) : 42U);
  return true;
}();
}  // namespace
