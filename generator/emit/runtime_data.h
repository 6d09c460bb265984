// Run-time problem data (RuntimeKind::kHorizon / kStage in the description): the emitted
// Input::data fields, their defaults and validation, and the expressions the condensing reads
// a weight, limit or penalty through. Literal data keeps its folded literal.
#pragma once

#include <string>
#include <vector>

#include "emit/kernel_emitter.h"
#include "ir/problem_ir.h"

namespace mpcgen {

struct RuntimeDataCode {
  std::vector<std::string> types;     // header: the limit structs and struct RuntimeData
  std::vector<std::string> defaults;  // header: body of default_data(RuntimeData& data)
  std::vector<std::string> fields;    // header: entries of kRuntimeFields (name, offset, stages, per stage, members)
};
RuntimeDataCode runtime_data_code(const ProblemIR& ir);

// The source's run-time kernels: apply_W with the weight as an argument, W_at(in, stage) and
// check_data(data). Empty without run-time data.
std::vector<Kernel> runtime_data_kernels(const ProblemIR& ir);

// What the condensing writes for a bound, a rate or tube limit and a slack penalty: the literal
// when it is literal, otherwise the Input::data field (at control step j or stage i).
std::string box_limit(const ProblemIR& ir, int input, bool upper);
std::string input_row_limit(const ProblemIR& ir, const InputRowSpec& spec, bool upper);
std::string state_row_limit(const ProblemIR& ir, const StateRowSpec& spec, bool upper);
// The penalty of a soft set (a literal, or its Input::data field when declared run-time).
std::string soft_penalty(const ProblemIR& ir, const std::string& constraint_set, double value, bool quadratic);
std::string slack_penalty(const ProblemIR& ir, int slack, bool quadratic);

}  // namespace mpcgen
