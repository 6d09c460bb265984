#include "mpcbench/qp_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace mpcbench {

QpFileError::QpFileError(const std::string& file, int line, const std::string& message)
    : std::runtime_error(file + ":" + std::to_string(line) + ": " + message), file_(file), line_(line) {}

std::string format_number(double v) {
  if (v >= kQpFileInfinity) v = kQpFileInfinity;
  if (v <= -kQpFileInfinity) v = -kQpFileInfinity;
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

namespace {

void write_row(std::ostream& out, const double* v, int count) {
  for (int i = 0; i < count; ++i) {
    if (i) out << ' ';
    out << format_number(v[i]);
  }
  out << '\n';
}

// Reads the file line by line, skipping blank lines, and splits each line into numbers.
class LineReader {
 public:
  LineReader(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}

  [[noreturn]] void fail(const std::string& message) const { throw QpFileError(name_, line_, message); }
  int line() const { return line_; }

  // Next non-blank line; false at the end of the input.
  bool next(std::string& text) {
    while (std::getline(in_, text)) {
      ++line_;
      if (!text.empty() && text.back() == '\r') text.pop_back();
      if (text.find_first_not_of(" \t") != std::string::npos) return true;
    }
    return false;
  }

  // A line of exactly `count` numbers, described as `what` in errors.
  std::vector<double> numbers(int count, const std::string& what, bool allow_infinite) {
    std::string text;
    if (!next(text)) {
      ++line_;  // the line that should have been there
      fail("unexpected end of file: expected " + what + " (" + std::to_string(count) + " numbers)");
    }
    // No reserve(count): memory must follow what the file holds, not what its header claims.
    std::vector<double> values;
    const char* p = text.c_str();
    int column = 0;
    while (true) {
      while (*p == ' ' || *p == '\t') ++p;
      if (*p == '\0') break;
      ++column;
      const char* start = p;
      while (*p && *p != ' ' && *p != '\t') ++p;
      const std::string token(start, p);
      errno = 0;
      char* end = nullptr;
      double v = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0')
        fail(what + ": number " + std::to_string(column) + " is not a number: '" + token + "'");
      if (std::isnan(v)) fail(what + ": number " + std::to_string(column) + " is NaN");
      if (std::isinf(v) || std::fabs(v) >= kQpFileInfinity) {
        if (!allow_infinite)
          fail(what + ": number " + std::to_string(column) + " is infinite ('" + token +
               "'); only bounds may be +-1e20");
        v = v > 0 ? kQpFileInfinity : -kQpFileInfinity;
      }
      values.push_back(v);
    }
    if (static_cast<int>(values.size()) != count)
      fail(what + ": expected " + std::to_string(count) + " numbers, found " + std::to_string(values.size()));
    return values;
  }

 private:
  std::istream& in_;
  std::string name_;
  int line_ = 0;
};

}  // namespace

void write_qp(std::ostream& out, const QpData& qp) {
  out << qp.n << ' ' << qp.m << '\n';
  for (int i = 0; i < qp.n; ++i) write_row(out, &qp.H[static_cast<std::size_t>(i) * qp.n], qp.n);
  write_row(out, qp.f.data(), qp.n);
  for (int r = 0; r < qp.m; ++r) write_row(out, &qp.A[static_cast<std::size_t>(r) * qp.n], qp.n);
  if (qp.m > 0) {
    write_row(out, qp.lbA.data(), qp.m);
    write_row(out, qp.ubA.data(), qp.m);
  }
  write_row(out, qp.lb.data(), qp.n);
  write_row(out, qp.ub.data(), qp.n);
}

void write_qp_file(const std::string& path, const QpData& qp) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  write_qp(out, qp);
  if (!out) throw std::runtime_error("error writing " + path);
}

QpData read_qp(std::istream& in, const std::string& name) {
  LineReader reader(in, name);
  QpData qp;
  std::string text;
  if (!reader.next(text)) throw QpFileError(name, 1, "empty file: expected the header line 'n m'");
  {
    std::istringstream header(text);
    long n = -1, m = -1;
    std::string extra;
    if (!(header >> n >> m) || (header >> extra))
      reader.fail("expected the header line 'n m' (two integers), found '" + text + "'");
    if (n < 1 || n > 100000) reader.fail("n = " + std::to_string(n) + " must be at least 1");
    if (m < 0 || m > 1000000) reader.fail("m = " + std::to_string(m) + " must not be negative");
    qp.n = static_cast<int>(n);
    qp.m = static_cast<int>(m);
  }
  const int n = qp.n, m = qp.m;
  // H and A grow line by line: each line of n numbers takes at least 2n bytes of the file, so a
  // header announcing more data than the file holds fails at its end instead of allocating n*n.
  for (int i = 0; i < n; ++i) {
    const auto row = reader.numbers(n, "row " + std::to_string(i + 1) + " of H", false);
    qp.H.insert(qp.H.end(), row.begin(), row.end());
  }
  qp.f = reader.numbers(n, "f", false);
  for (int r = 0; r < m; ++r) {
    const auto row = reader.numbers(n, "row " + std::to_string(r + 1) + " of A", false);
    qp.A.insert(qp.A.end(), row.begin(), row.end());
  }
  if (m > 0) {
    qp.lbA = reader.numbers(m, "lbA", true);
    const int lbA_line = reader.line();
    qp.ubA = reader.numbers(m, "ubA", true);
    for (int r = 0; r < m; ++r)
      if (qp.lbA[r] > qp.ubA[r])
        reader.fail("ubA: number " + std::to_string(r + 1) + " (" + format_number(qp.ubA[r]) +
                    ") is below lbA on line " + std::to_string(lbA_line) + " (" + format_number(qp.lbA[r]) + ")");
  }
  qp.lb = reader.numbers(n, "lb", true);
  const int lb_line = reader.line();
  qp.ub = reader.numbers(n, "ub", true);
  for (int i = 0; i < n; ++i)
    if (qp.lb[i] > qp.ub[i])
      reader.fail("ub: number " + std::to_string(i + 1) + " (" + format_number(qp.ub[i]) + ") is below lb on line " +
                  std::to_string(lb_line) + " (" + format_number(qp.lb[i]) + ")");
  // Symmetry of H: the solver reads only one triangle, so an asymmetric H is a corrupt file.
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < i; ++j) {
      const double a = qp.h(i, j), b = qp.h(j, i);
      if (std::fabs(a - b) > 1e-12 * std::max({1.0, std::fabs(a), std::fabs(b)}))
        throw QpFileError(name, 2 + i, "H is not symmetric: H(" + std::to_string(i + 1) + "," +
                                           std::to_string(j + 1) + ") = " + format_number(a) + " but H(" +
                                           std::to_string(j + 1) + "," + std::to_string(i + 1) +
                                           ") = " + format_number(b));
    }
  if (reader.next(text)) reader.fail("unexpected data after ub (the file should end here)");
  return qp;
}

QpData read_qp_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw QpFileError(path, 0, "cannot open file");
  return read_qp(in, path);
}

double max_constraint_violation(const QpData& qp, const double* x) {
  double v = 0.0;
  for (int i = 0; i < qp.n; ++i) {
    if (qp.lb[i] > -kQpFileInfinity) v = std::max(v, qp.lb[i] - x[i]);
    if (qp.ub[i] < kQpFileInfinity) v = std::max(v, x[i] - qp.ub[i]);
  }
  for (int r = 0; r < qp.m; ++r) {
    double s = 0.0;
    for (int j = 0; j < qp.n; ++j) s += qp.a(r, j) * x[j];
    if (qp.lbA[r] > -kQpFileInfinity) v = std::max(v, qp.lbA[r] - s);
    if (qp.ubA[r] < kQpFileInfinity) v = std::max(v, s - qp.ubA[r]);
  }
  return v;
}

double qp_objective(const QpData& qp, const double* x) {
  double o = 0.0;
  for (int i = 0; i < qp.n; ++i) {
    double hx = 0.0;
    for (int j = 0; j < qp.n; ++j) hx += qp.h(i, j) * x[j];
    o += 0.5 * x[i] * hx + qp.f[i] * x[i];
  }
  return o;
}

}  // namespace mpcbench
