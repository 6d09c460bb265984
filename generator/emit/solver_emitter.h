// Fills the header and source templates from the IR and renders the three output files.
#pragma once

#include "emit/output_sink.h"
#include "ir/problem_ir.h"

namespace mpcgen {

// <name>.h, <name>.cpp and <name>.json, deterministic for a given IR.
OutputSink emit_solver(const ProblemIR& ir);

}  // namespace mpcgen
