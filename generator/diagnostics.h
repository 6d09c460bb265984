// Errors in a problem description: every one names file, line and column (1-based)
// and says what was expected, so the user can fix the description without guessing.
#pragma once

#include <stdexcept>
#include <string>

namespace mpcgen {

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 = unknown
  int column = 0;  // 1-based; 0 = unknown

  SourceLocation shifted(int columns) const { return {file, line, column + columns}; }
};

class DescriptionError : public std::runtime_error {
 public:
  DescriptionError(SourceLocation where, const std::string& message)
      : std::runtime_error(format(where, message)), where_(std::move(where)), message_(message) {}

  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

  static std::string format(const SourceLocation& where, const std::string& message) {
    std::string out = where.file;
    if (where.line > 0) out += ":" + std::to_string(where.line);
    if (where.column > 0) out += ":" + std::to_string(where.column);
    return out + ": error: " + message;
  }

 private:
  SourceLocation where_;
  std::string message_;
};

}  // namespace mpcgen
