// The plain-text QP exchange format of docs/qp-format.md:
//
//     n m
//     H      n lines of n numbers (row-major)
//     f      1 line of n numbers
//     A      m lines of n numbers (row-major)
//     lbA    1 line of m numbers
//     ubA    1 line of m numbers
//     lb     1 line of n numbers
//     ub     1 line of n numbers
//
// for  min ½ xᵀHx + fᵀx  s.t.  lbA ≤ A x ≤ ubA,  lb ≤ x ≤ ub, with ±1e20 meaning "no bound".
// Numbers are written with %.17g, so reading a file back gives the same doubles bit for bit.
// Blank lines are ignored; vectors of length 0 (m = 0) have no line.
#pragma once

#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpcbench {

inline constexpr double kQpFileInfinity = 1e20;

struct QpData {
  int n = 0, m = 0;
  std::vector<double> H;    // n*n, row-major
  std::vector<double> f;    // n
  std::vector<double> A;    // m*n, row-major
  std::vector<double> lbA, ubA;  // m
  std::vector<double> lb, ub;    // n
  double h(int i, int j) const { return H[static_cast<std::size_t>(i) * n + j]; }
  double a(int r, int j) const { return A[static_cast<std::size_t>(r) * n + j]; }
};

// "FILE:LINE: message" (what() is exactly that string).
class QpFileError : public std::runtime_error {
 public:
  QpFileError(const std::string& file, int line, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

// Prints one number as %.17g (round-trip); |v| >= 1e20 as ±1e20.
std::string format_number(double v);

void write_qp(std::ostream& out, const QpData& qp);
void write_qp_file(const std::string& path, const QpData& qp);  // throws std::runtime_error on I/O failure

// `name` is used in error messages. Throws QpFileError.
QpData read_qp(std::istream& in, const std::string& name);
QpData read_qp_file(const std::string& path);

// Largest violation of lbA ≤ A x ≤ ubA and lb ≤ x ≤ ub (0 when feasible).
double max_constraint_violation(const QpData& qp, const double* x);
double qp_objective(const QpData& qp, const double* x);

}  // namespace mpcbench
