// The smallest eigenvalue of a small symmetric matrix, for the weight checks of the description
// reader ("expected 'cost.Q' to be positive semidefinite; its smallest eigenvalue is -1").
#pragma once

#include <vector>

namespace mpcgen {

// `a` holds the n x n matrix row-major; only its symmetric part is used.
double smallest_eigenvalue(std::vector<double> a, int n);

}  // namespace mpcgen
