#include "mpcbench/axis_methods.h"

#include <stdexcept>

#if __has_include("axis_jerk_hp40_ipm.h")
#include "axis_jerk_hp40.h"
#include "axis_jerk_hp40_ipm.h"
#define MPCBENCH_HAS_AXIS_METHODS 1
#endif

namespace mpcbench {

#ifdef MPCBENCH_HAS_AXIS_METHODS
std::vector<MethodRow> run_axis_methods(int passes, double max_time) {
  using Condensed = axis_jerk_hp40::Traits;
  using Stagewise = axis_jerk_hp40_ipm::Traits;
  static_assert(Condensed::kHorizon == Stagewise::kHorizon, "twins of one description");
  int not_optimal = 0;
  const auto inputs = record_point_to_point<Condensed>(max_time, not_optimal);
  std::vector<MethodRow> rows;
  Replayed reference, solved;
  rows.push_back(replay<Condensed>(inputs, passes, reference));
  rows.push_back(replay<Condensed>(inputs, passes, solved, Start::kReset));
  compare_with(reference, solved, rows.back());
  for (const Start start : {Start::kDescription, Start::kReset}) {
    rows.push_back(replay<Stagewise>(inputs, passes, solved, start));
    compare_with(reference, solved, rows.back());
  }
  return rows;
}
#else
std::vector<MethodRow> run_axis_methods(int, double) {
  throw std::runtime_error("this build has no axis tracker twins (runtime/bench/CMakeLists.txt writes them when axis_jerk_hp40 is built)");
}
#endif

}  // namespace mpcbench
