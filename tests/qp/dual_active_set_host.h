// Host instantiations of the emitted dual active-set QP solver (templates/qp/dual_active_set.inc),
// for tests and benchmarks. The .inc is pasted the same way the generator pastes it: after
// <cmath> and `using Scalar = ...;`, inside a namespace.
#pragma once

#include <cmath>

namespace qp_host {
using Scalar = double;
#include "../../templates/qp/dual_active_set.inc"
}  // namespace qp_host

namespace qp_host_float {
using Scalar = float;
#include "../../templates/qp/dual_active_set.inc"
}  // namespace qp_host_float
