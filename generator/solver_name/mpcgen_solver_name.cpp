// mpcgen-solver-name: prints the `name:` of a problem description, read with the YAML parser
// the generator uses, so CMake knows the emitted file names (<name>.h, <name>.cpp) before the
// generator runs. Depends on yaml-cpp only: cmake/mpcgen.cmake also compiles it at configure
// time when the generator is a target of the same build and not built yet.
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <iostream>
#include <string>

namespace {

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (const char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

std::string where(const std::string& file, const YAML::Mark& mark) {
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: mpcgen-solver-name <description.yaml>\n";
    return 2;
  }
  const std::string file = argv[1];
  try {
    const YAML::Node top = YAML::LoadFile(file);
    if (!top.IsMap()) {
      std::cerr << where(file, top.Mark()) << ": error: expected a mapping at the top level\n";
      return 1;
    }
    const YAML::Node name = top["name"];
    if (!name) {
      std::cerr << where(file, top.Mark()) << ": error: missing required key 'name'\n";
      return 1;
    }
    if (!name.IsScalar() || !is_identifier(name.Scalar())) {
      std::cerr << where(file, name.Mark())
                << ": error: expected 'name' to be an identifier (letters, digits, '_', not starting with a digit)\n";
      return 1;
    }
    std::cout << name.Scalar() << "\n";
  } catch (const YAML::BadFile&) {
    std::cerr << file << ": error: cannot read the file\n";
    return 1;
  } catch (const YAML::Exception& e) {
    std::cerr << where(file, e.mark) << ": error: " << e.msg << "\n";
    return 1;
  }
  return 0;
}
