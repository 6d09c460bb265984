#include "mpcgen/sim/road/centre_line_csv.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace mpcgen::sim {

PathFileError::PathFileError(const std::string& file, int line, const std::string& what)
    : std::runtime_error(file + ":" + std::to_string(line) + ": error: " + what), line_(line) {}

namespace {

constexpr double kMaxCoordinate = 1e7;  // [m]: beyond this the differences lose their metres
constexpr double kMaxTurnDeg = 90.0;    // heading change allowed at one point of the centre line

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
    if (std::fabs(v[0]) > kMaxCoordinate || std::fabs(v[1]) > kMaxCoordinate || v[2] > kMaxCoordinate)
      throw PathFileError(file, line_no, "coordinates and width must be within +-1e7 m");
    if (!x.empty() && x.back() == v[0] && y.back() == v[1])
      throw PathFileError(file, line_no, "point repeats the previous point (line " +
                                             std::to_string(source_line.back()) + ")");
    if (x.size() >= 2) {
      // The heading change between the previous segment and this one; a road cannot turn by
      // more than a right angle between two points (it would fold back on itself and give
      // curvatures no vehicle can follow).
      const std::size_t k = x.size() - 1;
      const double ax = x[k] - x[k - 1], ay = y[k] - y[k - 1], bx = v[0] - x[k], by = v[1] - y[k];
      const double turn_deg = std::fabs(std::atan2(ax * by - ay * bx, ax * bx + ay * by)) * 180.0 / M_PI;
      if (turn_deg > kMaxTurnDeg) {
        char what[160];
        std::snprintf(what, sizeof what, "the centre line turns back on itself: it turns by %.0f deg at line %d (limit %.0f deg)",
                      turn_deg, source_line[k], kMaxTurnDeg);
        throw PathFileError(file, line_no, what);
      }
    }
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
