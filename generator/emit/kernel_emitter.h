// Emits the per-problem kernels of the solver source: the model and its Jacobians with
// common subexpressions hoisted, and matrix products unrolled over the structural nonzeros
// of A, B and the constant weights Q, R, P.
#pragma once

#include <string>
#include <vector>

#include "ir/problem_ir.h"

namespace mpcgen {

struct Kernel {
  std::string comment;
  std::string signature;
  std::vector<std::string> lines;
};

std::vector<Kernel> emit_kernels(const ProblemIR& ir);

}  // namespace mpcgen
