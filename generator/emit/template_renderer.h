// Renders the mustache templates in templates/ (kainjow). Templates hold only substitutions
// and loops over lists the IR prepared; rendering fails on any tag the data does not define,
// so a renamed field cannot silently print as an empty string.
#pragma once

#include <kainjow/mustache.hpp>

#include <string>

namespace mpcgen {

using TemplateData = kainjow::mustache::data;

// Text of an embedded template, by its path below templates/ (e.g. "solver.h.mustache").
const std::string& embedded_template(const std::string& name);

// Throws std::runtime_error naming the template and the missing tag.
std::string render_template(const std::string& name, const TemplateData& data);

}  // namespace mpcgen
