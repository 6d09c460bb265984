#include "mpcgen/sim/road/centre_line_csv.h"

#include <algorithm>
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

TrackClosure parse_track_closure(const std::string& text) {
  if (text == "auto") return TrackClosure::kAuto;
  if (text == "open") return TrackClosure::kOpen;
  if (text == "closed") return TrackClosure::kClosed;
  throw std::invalid_argument("unknown track closure '" + text + "' (expected auto, open or closed)");
}

namespace {

const char* layout_name(std::size_t fields) {
  switch (fields) {
    case 2: return "x,y";
    case 3: return "x,y,width";
    default: return "x,y,w_right,w_left";
  }
}

double median_spacing(const CentreLineSamples& c) {
  std::vector<double> d;
  for (std::size_t i = 1; i < c.size(); ++i) d.push_back(std::hypot(c.x[i] - c.x[i - 1], c.y[i] - c.y[i - 1]));
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

double chord_length(const CentreLineSamples& c) {
  double length = 0.0;
  for (std::size_t i = 1; i < c.size(); ++i) length += std::hypot(c.x[i] - c.x[i - 1], c.y[i] - c.y[i - 1]);
  return length;
}

}  // namespace

CentreLineSamples parse_centre_line_samples(const std::string& text, const std::string& file, double default_width,
                                            TrackClosure closure) {
  CentreLineSamples c;
  c.file = file;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  bool seen_data_or_header = false;
  std::size_t columns = 0;  // fields per data line, fixed by the first one
  int columns_line = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> fields = split(line);
    double v[4] = {0.0, 0.0, default_width, 0.0};
    bool numeric = true;
    for (std::size_t i = 0; numeric && i < fields.size() && i < 4; ++i) numeric = parse_number(fields[i], v[i]);
    if (!numeric && !seen_data_or_header) {  // a header line such as "x,y,width"
      seen_data_or_header = true;
      continue;
    }
    seen_data_or_header = true;
    if (fields.size() < 2 || fields.size() > 4)
      throw PathFileError(file, line_no, "expected 2, 3 or 4 comma-separated numbers (x,y | x,y,width | "
                                         "x,y,w_right,w_left), got " + std::to_string(fields.size()) + " fields");
    if (!numeric) throw PathFileError(file, line_no, "not a finite number in '" + line + "'");
    if (columns == 0) {
      columns = fields.size();
      columns_line = line_no;
    } else if (fields.size() != columns && (fields.size() == 4 || columns == 4)) {  // the width column is optional
      throw PathFileError(file, line_no, "expected " + std::to_string(columns) + " fields (" + layout_name(columns) +
                                             ", as on line " + std::to_string(columns_line) + "), got " +
                                             std::to_string(fields.size()));
    }
    double right = 0.5 * v[2], left = 0.5 * v[2];
    if (fields.size() == 4) right = v[2], left = v[3];
    if (fields.size() == 4 ? (right <= 0.0 || left <= 0.0) : v[2] <= 0.0)
      throw PathFileError(file, line_no, fields.size() == 4 ? "distances to the road edges must be positive"
                                                      : "road width must be positive");
    if (std::fabs(v[0]) > kMaxCoordinate || std::fabs(v[1]) > kMaxCoordinate || right + left > kMaxCoordinate)
      throw PathFileError(file, line_no, "coordinates and width must be within +-1e7 m");
    if (!c.x.empty() && c.x.back() == v[0] && c.y.back() == v[1])
      throw PathFileError(file, line_no, "point repeats the previous point (line " + std::to_string(c.line.back()) + ")");
    if (c.size() >= 2) {
      // The heading change between the previous segment and this one; a road cannot turn by
      // more than a right angle between two points (it would fold back on itself and give
      // curvatures no vehicle can follow).
      const std::size_t k = c.size() - 1;
      const double ax = c.x[k] - c.x[k - 1], ay = c.y[k] - c.y[k - 1], bx = v[0] - c.x[k], by = v[1] - c.y[k];
      const double turn_deg = std::fabs(std::atan2(ax * by - ay * bx, ax * bx + ay * by)) * 180.0 / M_PI;
      if (turn_deg > kMaxTurnDeg) {
        char what[160];
        std::snprintf(what, sizeof what, "the centre line turns back on itself: it turns by %.0f deg at line %d (limit %.0f deg)",
                      turn_deg, c.line[k], kMaxTurnDeg);
        throw PathFileError(file, line_no, what);
      }
    }
    c.x.push_back(v[0]);
    c.y.push_back(v[1]);
    c.width_right.push_back(right);
    c.width_left.push_back(left);
    c.line.push_back(line_no);
  }
  if (c.size() < 3)
    throw PathFileError(file, line_no, "a centre line needs at least 3 points, found " + std::to_string(c.size()));
  const bool repeats_first = c.x.back() == c.x.front() && c.y.back() == c.y.front();
  if (repeats_first && closure != TrackClosure::kOpen) {
    for (auto* column : {&c.x, &c.y, &c.width_right, &c.width_left}) column->pop_back();
    c.line.pop_back();
    if (c.size() < 3)
      throw PathFileError(file, line_no, "a closed track needs at least 3 distinct points");
  }
  const double gap = std::hypot(c.x.back() - c.x.front(), c.y.back() - c.y.front());
  c.closed = closure == TrackClosure::kClosed ||
             (closure == TrackClosure::kAuto && (repeats_first || (gap <= 3.0 * median_spacing(c) && gap <= 0.2 * chord_length(c))));
  if (c.closed && gap == 0.0)
    throw PathFileError(file, c.line.back(), "the track's last point repeats its first");
  return c;
}

CentreLineSamples read_centre_line_samples(const std::string& file, double default_width, TrackClosure closure) {
  std::ifstream in(file);
  if (!in) throw PathFileError(file, 0, "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_centre_line_samples(buffer.str(), file, default_width, closure);
}

Path path_from_samples(const CentreLineSamples& c) {
  return Path::from_points(c.file, c.x, c.y, c.width_right, c.width_left);
}

Path parse_centre_line_csv(const std::string& text, const std::string& file, double default_width) {
  return path_from_samples(parse_centre_line_samples(text, file, default_width, TrackClosure::kOpen));
}

Path load_centre_line_csv(const std::string& file, double default_width) {
  return path_from_samples(read_centre_line_samples(file, default_width, TrackClosure::kOpen));
}

}  // namespace mpcgen::sim
