// The point-to-point moves of an axis tracker (examples/tracker/): the targets of its position,
// each held kPointToPointHold seconds. One definition for mpcbench's run (bench_driver.h) and the
// closed-loop test that checks the moves settle (tests/solver/axis_tracker_closed_loop_test.cpp).
#pragma once

#include <iterator>

namespace mpcbench {

inline constexpr double kPointToPointTargets[] = {3.0, -1.0, 4.0, 4.5, 0.0, 2.0};  // m
inline constexpr double kPointToPointHold = 5.0;                                   // s per target
inline constexpr double kPointToPointDuration = kPointToPointHold * std::size(kPointToPointTargets);

}  // namespace mpcbench
