// The static footprint the generator writes into each manifest (generator/emit/storage.cpp)
// against what the compiler lays out for the emitted solver.
#include <gtest/gtest.h>

#include "solver_access.h"
#include "variants.h"

namespace {

template <class T>
class FootprintTest : public ::testing::Test {};
TYPED_TEST_SUITE(FootprintTest, AllVariants, VariantName);

TYPED_TEST(FootprintTest, ManifestFootprintIsTheCompiledWorkspace) {
  using T = TypeParam;
  const nlohmann::json footprint = solver_access::manifest(T::kName)["footprint"];
  EXPECT_EQ(footprint["workspace_bytes"].get<std::size_t>(), sizeof(typename T::Workspace));
  EXPECT_EQ(footprint["scalar_bytes"].get<std::size_t>(), sizeof(typename T::Scalar));
  EXPECT_EQ(footprint["row_values"].get<int>(), T::kNumRowValues);
  EXPECT_EQ(footprint["hessian_values"].get<int>(), T::kNumVariables * (T::kNumVariables + 1) / 2);
  EXPECT_EQ(footprint["j_values"].get<int>(), T::kNumVariables * T::kNumVariables);
  // The packed rows never need more than dense storage would.
  EXPECT_LE(T::kNumRowValues, std::max(T::kNumConstraints, 1) * T::kNumVariables);
}

// A solver with R only semidefinite carries the proximal steps' buffers too.
TEST(FootprintSemidefiniteR, ManifestFootprintIsTheCompiledWorkspace) {
  const nlohmann::json footprint = solver_access::manifest(axis_jerk_hp40::kName)["footprint"];
  EXPECT_EQ(footprint["workspace_bytes"].get<std::size_t>(), sizeof(axis_jerk_hp40::Workspace));
}

}  // namespace
