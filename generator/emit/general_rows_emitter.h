// The C++ of the general stage rows (constraints.general) and the rows on z_Hp
// (constraints.terminal_*): their layout visits, coefficients, bounds, input checks and defaults,
// one line list each, for the templates to paste. Empty lists for a problem without them.
#pragma once

#include <string>
#include <vector>

#include "ir/problem_ir.h"

namespace mpcgen {

struct GeneralRowsCode {
  std::vector<std::string> layout_visits;   // inside layout::for_each_row, after the state rows
  std::vector<std::string> header_tables;   // row indices and nonzero patterns (header, before Input)
  std::vector<std::string> input_fields;    // members of Input
  std::vector<std::string> functions;       // anonymous-namespace helpers of the source
  std::vector<std::string> column_at_step;  // in condense(): the coefficients at stage k of column (k, u)
  std::vector<std::string> column_at_stage; // in condense(): ... at stage i > k
  std::vector<std::string> column_at_end;   // in condense(): ... on z_Hp
  std::vector<std::string> bounds;          // in condense(): every row's bounds
  std::vector<std::string> checks;          // in check_input()
  std::vector<std::string> defaults;        // body of fill_constraint_defaults()
};

GeneralRowsCode emit_general_rows(const ProblemIR& ir);

}  // namespace mpcgen
