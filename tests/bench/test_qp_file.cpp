// The plain-text QP format (docs/qp-format.md): exact round trip of numbers and clear
// file:line errors for malformed files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "mpcbench/qp_file.h"

using mpcbench::QpData;
using mpcbench::QpFileError;

namespace {

QpData small_qp() {
  QpData q;
  q.n = 2;
  q.m = 1;
  q.H = {2.0, 0.1, 0.1, 1.0 / 3.0};
  q.f = {-1.0, 1e-300};
  q.A = {1.0, -0.7};
  q.lbA = {-1e20};
  q.ubA = {0.123456789012345678};
  q.lb = {-1e20, -2.5};
  q.ub = {1e20, 5e-324};
  return q;
}

// The error a malformed text produces (fails the test if none).
std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    mpcbench::read_qp(in, "bad.qp");
  } catch (const QpFileError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

}  // namespace

TEST(QpFile, NumbersRoundTripBitForBit) {
  // Every finite double below the 1e20 "no bound" threshold, subnormals and -0 included.
  const double values[] = {0.1, 1.0 / 3.0, -2.0 / 7.0, 1e-310, 5e-324, 9.999999999999999e19,
                           123456789.123456789, -0.0, -6.02214076e19, std::nextafter(1.0, 2.0)};
  for (double v : values) {
    const std::string s = mpcbench::format_number(v);
    const double back = std::strtod(s.c_str(), nullptr);
    EXPECT_EQ(std::memcmp(&v, &back, sizeof v), 0) << s;
  }
  EXPECT_EQ(mpcbench::format_number(std::numeric_limits<double>::infinity()), "1e+20");
  EXPECT_EQ(mpcbench::format_number(-3e25), "-1e+20");  // |v| >= 1e20 means "no bound"
  EXPECT_EQ(mpcbench::format_number(1.7976931348623157e308), "1e+20");
}

TEST(QpFile, WriteReadIsExact) {
  const QpData q = small_qp();
  std::ostringstream out;
  mpcbench::write_qp(out, q);
  EXPECT_EQ(out.str().substr(0, 4), "2 1\n");
  std::istringstream in(out.str());
  const QpData r = mpcbench::read_qp(in, "mem");
  ASSERT_EQ(r.n, 2);
  ASSERT_EQ(r.m, 1);
  EXPECT_EQ(r.H, q.H);
  EXPECT_EQ(r.f, q.f);
  EXPECT_EQ(r.A, q.A);
  EXPECT_EQ(r.lbA, q.lbA);
  EXPECT_EQ(r.ubA, q.ubA);
  EXPECT_EQ(r.lb, q.lb);
  EXPECT_EQ(r.ub, q.ub);
}

TEST(QpFile, AcceptsBlankLinesInfAndNoRows) {
  std::istringstream in("\n1 0\n\n4\n-1\ninf\n 1e300  \n");
  const QpData r = mpcbench::read_qp(in, "mem");
  EXPECT_EQ(r.n, 1);
  EXPECT_EQ(r.m, 0);
  EXPECT_EQ(r.lb[0], 1e20);  // inf is read as "no bound" (1e20)
  EXPECT_EQ(r.ub[0], 1e20);
}

TEST(QpFile, MalformedFilesNameFileAndLine) {
  // Line numbers count every line of the file, blank ones included.
  EXPECT_EQ(error_of(""), "bad.qp:1: empty file: expected the header line 'n m'");
  EXPECT_EQ(error_of("2\n"), "bad.qp:1: expected the header line 'n m' (two integers), found '2'");
  EXPECT_EQ(error_of("2 1 7\n"), "bad.qp:1: expected the header line 'n m' (two integers), found '2 1 7'");
  EXPECT_EQ(error_of("0 1\n"), "bad.qp:1: n = 0 must be at least 1");
  EXPECT_EQ(error_of("1 -1\n"), "bad.qp:1: m = -1 must not be negative");
  EXPECT_EQ(error_of("2 0\n1 0\n0\n"), "bad.qp:3: row 2 of H: expected 2 numbers, found 1");
  EXPECT_EQ(error_of("2 0\n1 0\n0 1\n1 x2\n"), "bad.qp:4: f: number 2 is not a number: 'x2'");
  EXPECT_EQ(error_of("1 0\nnan\n"), "bad.qp:2: row 1 of H: number 1 is NaN");
  EXPECT_EQ(error_of("1 0\n1e20\n"),
            "bad.qp:2: row 1 of H: number 1 is infinite ('1e20'); only bounds may be +-1e20");
  EXPECT_EQ(error_of("1 1\n1\n0\n"), "bad.qp:4: unexpected end of file: expected row 1 of A (1 numbers)");
  EXPECT_EQ(error_of("1 1\n1\n0\n2\n1\n0\n-1e20\n1e20\n"),
            "bad.qp:6: ubA: number 1 (0) is below lbA on line 5 (1)");
  EXPECT_EQ(error_of("1 0\n1\n0\n3\n2\n"), "bad.qp:5: ub: number 1 (2) is below lb on line 4 (3)");
  EXPECT_EQ(error_of("1 0\n1\n0\n0\n1\n9\n"), "bad.qp:6: unexpected data after ub (the file should end here)");
  EXPECT_EQ(error_of("2 0\n1 0.5\n0.25 1\n0 0\n0 0\n1 1\n"),
            "bad.qp:3: H is not symmetric: H(2,1) = 0.25 but H(1,2) = 0.5");
}

TEST(QpFile, MissingFileIsAnError) {
  try {
    mpcbench::read_qp_file("/nonexistent/dir/qp.txt");
    FAIL() << "no error";
  } catch (const QpFileError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/dir/qp.txt:0: cannot open file");
  }
}

TEST(QpFile, ViolationAndObjective) {
  const QpData q = small_qp();
  const double x[2] = {1.0, 1.0};  // A x = 0.3 > ubA, x1 = 1 > ub
  EXPECT_NEAR(mpcbench::max_constraint_violation(q, x), 1.0, 1e-15);
  EXPECT_NEAR(mpcbench::qp_objective(q, x), 0.5 * (2.0 + 0.2 + 1.0 / 3.0) - 1.0 + 1e-300, 1e-15);
}
