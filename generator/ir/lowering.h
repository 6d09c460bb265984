// Lowers a checked Description into the ProblemIR: parses the dynamics symbolically,
// discretises them, differentiates, classifies the Jacobians' structure and lays out the QP.
#pragma once

#include "description/description.h"
#include "ir/problem_ir.h"

namespace mpcgen {

ProblemIR lower(const Description& description);  // throws DescriptionError

}  // namespace mpcgen
