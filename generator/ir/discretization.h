// Discretisation of continuous dynamics dz/dt = f(z, u, p) over one sampling period,
// as symbolic expressions of the same symbols.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "description/description.h"

namespace mpcgen {

std::vector<GiNaC::ex> discretize(const std::vector<GiNaC::ex>& f, const std::vector<GiNaC::realsymbol>& states,
                                  const GiNaC::ex& sampling_time, Discretization method);

}  // namespace mpcgen
