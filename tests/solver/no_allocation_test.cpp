// solve() allocates nothing: every global operator new and malloc is counted while it runs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <random>

#include "dyn_coupled_hp25_ipm.h"
#include "dyn_coupled_hp25_row_soft_ipm.h"
#include "dyn_coupled_hp25_runtime.h"
#include "dyn_lat_hp25_runtime.h"
#include "kin_lat_hp25_float_ipm.h"
#include "kin_lat_hp25_runtime.h"
#include "racing_ltv.h"
#include "scenario.h"
#include "variants.h"

namespace {
bool counting = false;
long allocations = 0;
}  // namespace

void* operator new(std::size_t size) {
  if (counting) ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

// malloc itself, forwarded to glibc's implementation.
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) {
  if (counting) ++allocations;
  return __libc_malloc(size);
}

namespace {

template <class T>
class NoAllocationTest : public ::testing::Test {};
// Every checked-in solver, those whose weights (and limits) come at solve time, and stage-wise
// (Riccati interior-point) twins written at build time.
template <class... Extra>
struct WithExtra;
template <class... Ts, class... Extra>
struct WithExtra<::testing::Types<Ts...>, Extra...> {
  using type = ::testing::Types<Ts..., Extra...>;
};
using NoAllocationVariants = WithExtra<AllVariants, dyn_coupled_hp25_runtime::Traits, kin_lat_hp25_runtime::Traits,
                                       dyn_lat_hp25_runtime::Traits, dyn_coupled_hp25_ipm::Traits, dyn_coupled_hp25_row_soft_ipm::Traits,
                                       kin_lat_hp25_float_ipm::Traits>::type;
TYPED_TEST_SUITE(NoAllocationTest, NoAllocationVariants, VariantName);

TYPED_TEST(NoAllocationTest, SolveAllocatesNothing) {
  using T = TypeParam;
  static typename T::Workspace ws{};
  static typename T::Solution sol{};
  typename T::Info info{};
  std::mt19937 rng(5);
  std::vector<scenario::Builder<T>> inputs(20);
  for (auto& b : inputs) b.build(rng);
  const auto settings = T::default_settings();
  // The counter itself must work, or the test proves nothing.
  counting = true;
  allocations = 0;
  void* volatile probe = std::malloc(16);
  counting = false;
  std::free(probe);
  ASSERT_EQ(allocations, 1);

  counting = true;
  allocations = 0;
  for (const auto& b : inputs) T::solve(b.input, settings, ws, sol, info);
  counting = false;
  EXPECT_EQ(allocations, 0);
}

// A solver with general stage rows and rows on z_Hp (examples/racing/racing_ltv.yaml), with
// its run-time coefficients and bounds set.
TEST(NoAllocationGeneralRows, RacingSolveAllocatesNothing) {
  using T = racing_ltv::Traits;
  static T::Workspace ws{};
  static T::Solution sol{};
  T::Info info{};
  std::mt19937 rng(5);
  std::vector<scenario::Builder<T>> inputs(20);
  for (auto& b : inputs) {
    b.build(rng);
    T::fill_constraint_defaults(b.input);
    for (int i = 0; i < T::kHorizon; ++i) {
      b.input.general_C[i][racing_ltv::general_row::left_boundary][racing_ltv::state::n] = 1;
      b.input.general_upper[i][racing_ltv::general_row::left_boundary] = 0.5;
      b.input.general_C[i][racing_ltv::general_row::right_boundary][racing_ltv::state::n] = 1;
      b.input.general_lower[i][racing_ltv::general_row::right_boundary] = -0.5;
    }
    b.input.terminal_C[racing_ltv::terminal_row::left_boundary][racing_ltv::state::n] = 1;
    b.input.terminal_upper[racing_ltv::terminal_row::left_boundary] = 0.5;
  }
  const auto settings = T::default_settings();
  counting = true;
  allocations = 0;
  int optimal = 0;
  for (const auto& b : inputs) optimal += T::solve(b.input, settings, ws, sol, info) == T::Status::kOptimal;
  counting = false;
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(optimal, 0);  // the solves ran through the QP, not only the input check
}

}  // namespace
