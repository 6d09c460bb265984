#include "generate.h"

#include "description/description_reader.h"
#include "emit/solver_emitter.h"
#include "ir/lowering.h"

namespace mpcgen {

OutputSink generate_from_file(const std::string& description_path) {
  return emit_solver(lower(read_description_file(description_path)));
}

OutputSink generate_from_text(const std::string& text, const std::string& file) {
  return emit_solver(lower(read_description_text(text, file)));
}

}  // namespace mpcgen
