// Reads a problem description (YAML) into a checked Description. The first problem found
// is thrown as a DescriptionError naming file, line and column.
#pragma once

#include <string>

#include "description/description.h"

namespace mpcgen {

Description read_description_file(const std::string& path);
// `file` only labels error messages and the banner.
Description read_description_text(const std::string& text, const std::string& file);

}  // namespace mpcgen
