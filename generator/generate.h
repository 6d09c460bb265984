// The whole pipeline: description file -> checked Description -> ProblemIR -> emitted files.
#pragma once

#include <string>

#include "emit/output_sink.h"

namespace mpcgen {

OutputSink generate_from_file(const std::string& description_path);           // throws DescriptionError
OutputSink generate_from_text(const std::string& text, const std::string& file);  // for tests

}  // namespace mpcgen
