// A problem found in a piece of source text, located by character offset.
//
// The front end parses individual YAML scalars; it reports offsets into the
// scalar and leaves it to the caller (which knows where the scalar starts in
// the file) to turn them into file:line:column.
#pragma once

#include <cstddef>
#include <string>

namespace mpcgen::symbolic {

struct SourceError {
  std::size_t offset = 0;  // 0-based offset into the parsed text (bytes; ASCII grammar)
  std::string message;     // says what was expected or found
};

}  // namespace mpcgen::symbolic
