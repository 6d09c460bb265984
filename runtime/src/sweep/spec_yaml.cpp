#include "mpcgen/sim/sweep/spec_yaml.h"

#include <fstream>
#include <sstream>

namespace mpcgen::sim::sweep {

std::string read_spec_text(const std::string& file, const std::string& what) {
  std::ifstream in(file);
  if (!in) throw SpecError(file, 1, 1, "cannot read the " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

YAML::Node parse_spec_yaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw SpecError(file, e.mark.line + 1, e.mark.column + 1, e.msg);
  }
}

void fail_at_node(const std::string& file, const YAML::Node& node, const std::string& what) {
  const YAML::Mark m = node.Mark();
  throw SpecError(file, m.line + 1, m.column + 1, what);
}

std::string joined_words(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) out += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  return out;
}

}  // namespace mpcgen::sim::sweep
