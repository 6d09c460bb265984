#include "emit/template_renderer.h"

#include <regex>
#include <stdexcept>
#include <vector>

namespace mpcgen {
namespace {

// Walks the template's tags with the same context stack mustache uses and reports the
// first name that resolves in no context.
void check_tags(const std::string& name, const std::string& text, const TemplateData& root) {
  static const std::regex tag(R"(\{\{([#^/!&{]?)\s*([A-Za-z0-9_.]+)\s*\}?\}\})");
  std::vector<const TemplateData*> contexts{&root};
  std::vector<std::string> sections;
  std::vector<bool> skipped;  // sections over empty lists are not checked inside
  auto lookup = [&contexts](const std::string& key) -> const TemplateData* {
    for (auto it = contexts.rbegin(); it != contexts.rend(); ++it) {
      if (*it == nullptr) continue;
      if (const TemplateData* found = (*it)->get(key)) return found;
    }
    return nullptr;
  };
  for (auto it = std::sregex_iterator(text.begin(), text.end(), tag); it != std::sregex_iterator(); ++it) {
    const std::string kind = (*it)[1];
    const std::string key = (*it)[2];
    const bool inside_skipped = !skipped.empty() && skipped.back();
    if (kind == "!") continue;
    if (kind == "/") {
      if (sections.empty() || sections.back() != key) throw std::runtime_error("template " + name + ": unbalanced section end '" + key + "'");
      sections.pop_back();
      skipped.pop_back();
      contexts.pop_back();
      continue;
    }
    const TemplateData* value = inside_skipped ? nullptr : lookup(key);
    if (!inside_skipped && value == nullptr) {
      throw std::runtime_error("template " + name + ": tag '" + key + "' is not defined by the emitter");
    }
    if (kind == "#" || kind == "^") {
      sections.push_back(key);
      const bool empty_list = value && value->is_list() && value->is_empty_list();
      skipped.push_back(inside_skipped || empty_list || (value && value->is_false()));
      const TemplateData* context = nullptr;
      if (value && value->is_non_empty_list()) context = &value->list_value().front();
      else if (value && value->is_object()) context = value;
      contexts.push_back(kind == "#" ? context : nullptr);
    }
  }
  if (!sections.empty()) throw std::runtime_error("template " + name + ": section '" + sections.back() + "' is not closed");
}

}  // namespace

std::string render_template(const std::string& name, const TemplateData& data) {
  const std::string& text = embedded_template(name);
  check_tags(name, text, data);
  kainjow::mustache::mustache renderer(text);
  if (!renderer.is_valid()) throw std::runtime_error("template " + name + ": " + renderer.error_message());
  renderer.set_custom_escape([](const std::string& s) { return s; });  // C++, not HTML
  std::string out = renderer.render(data);
  if (!renderer.is_valid()) throw std::runtime_error("template " + name + ": " + renderer.error_message());
  return out;
}

}  // namespace mpcgen
