// How many random instances a test runs: `n`, or n / MPCGEN_TEST_INSTANCE_DIVISOR (at least 10)
// when that environment variable is set. The sanitizer step (.ci/sanitize) sets it to 10: there
// each instance's time goes mostly to Ipopt's allocations through ASan's allocator, and a tenth of
// the instances still runs every code path the full count does.
#pragma once

#include <algorithm>
#include <cstdlib>

inline int test_instances(int n) {
  const char* text = std::getenv("MPCGEN_TEST_INSTANCE_DIVISOR");
  const int divisor = text ? std::atoi(text) : 1;
  return divisor > 1 ? std::max(std::min(n, 10), n / divisor) : n;
}
