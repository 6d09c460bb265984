// The problem's maths, in words and formulas, for the comment at the top of the header.
#pragma once

#include <string>
#include <vector>

#include "ir/problem_ir.h"

namespace mpcgen {

std::vector<std::string> maths_comment(const ProblemIR& ir);

}  // namespace mpcgen
