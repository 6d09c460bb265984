// Host instantiations of the emitted Riccati interior-point OCP solver
// (templates/qp/riccati_interior_point.inc), for tests and benchmarks. The .inc is pasted the way
// the generator pastes it: after <cmath> and `using Scalar = ...;`, inside a namespace.
#pragma once

#include <cmath>

namespace ocp_host {
using Scalar = double;
#include "../../templates/qp/riccati_interior_point.inc"
}  // namespace ocp_host

namespace ocp_host_float {
using Scalar = float;
#include "../../templates/qp/riccati_interior_point.inc"
}  // namespace ocp_host_float
