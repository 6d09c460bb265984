#include "mpcgen/sim/centre_line_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace mpcgen::sim {

PathFileError::PathFileError(const std::string& file, int line, const std::string& what)
    : std::runtime_error(file + ":" + std::to_string(line) + ": error: " + what), line_(line) {}

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

bool parse_number(const std::string& field, double& out) {
  const std::string t = trim(field);
  if (t.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(t.c_str(), &end);
  return errno == 0 && end == t.c_str() + t.size() && std::isfinite(out);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

}  // namespace

Path parse_centre_line_csv(const std::string& text, const std::string& file, double default_width) {
  std::vector<double> x, y, width;
  std::vector<int> source_line;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  bool seen_data_or_header = false;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> fields = split(line);
    double v[3] = {0.0, 0.0, default_width};
    bool numeric = fields.size() >= 2 && fields.size() <= 3;
    for (std::size_t i = 0; numeric && i < fields.size(); ++i) numeric = parse_number(fields[i], v[i]);
    if (!numeric) {
      if (!seen_data_or_header) {  // a header line such as "x,y,width"
        seen_data_or_header = true;
        continue;
      }
      if (fields.size() < 2 || fields.size() > 3)
        throw PathFileError(file, line_no, "expected 2 or 3 comma-separated numbers (x,y[,width]), got " +
                                               std::to_string(fields.size()) + " fields");
      throw PathFileError(file, line_no, "not a finite number in '" + line + "'");
    }
    seen_data_or_header = true;
    if (v[2] <= 0.0) throw PathFileError(file, line_no, "road width must be positive");
    if (!x.empty() && x.back() == v[0] && y.back() == v[1])
      throw PathFileError(file, line_no, "point repeats the previous point (line " +
                                             std::to_string(source_line.back()) + ")");
    x.push_back(v[0]);
    y.push_back(v[1]);
    width.push_back(v[2]);
    source_line.push_back(line_no);
  }
  if (x.size() < 3)
    throw PathFileError(file, line_no, "a centre line needs at least 3 points, found " +
                                           std::to_string(x.size()));
  return Path::from_points(file, x, y, width);
}

Path load_centre_line_csv(const std::string& file, double default_width) {
  std::ifstream in(file);
  if (!in) throw PathFileError(file, 0, "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_centre_line_csv(buffer.str(), file, default_width);
}

}  // namespace mpcgen::sim
