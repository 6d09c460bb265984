// Dump -> reload through the generated solvers: a QP the closed loop produced, written in the
// file format and loaded back into ws.qp, solves to the same x bit for bit (cold start both
// times), and the uncondensed dump describes the same stage matrices.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>

#include "dyn_coupled_hp25.h"
#include "kin_lat_hp10.h"
#include "kin_lat_hp25.h"
#include "mpcbench/bench_driver.h"
#include "mpcgen/sim/road/thesis_corner.h"

namespace {

const mpcgen::sim::ThesisRun& run_of(const std::string& variant) {
  for (const auto& r : mpcgen::sim::thesis_runs())
    if (r.variant == variant && r.table != "6.5.1" && r.table != "7.3.1") return r;
  throw std::runtime_error("no thesis run for " + variant);
}

template <class Traits>
void check_round_trip(int max_steps_checked) {
  const auto path = mpcgen::sim::make_thesis_corner();
  const mpcgen::sim::VehicleParams params;
  const auto inputs = mpcbench::record_closed_loop<Traits>(Traits::kName, run_of(Traits::kName), path, params, 0.0);
  ASSERT_GT(inputs.size(), 100u);
  auto ws = std::make_unique<typename Traits::Workspace>();
  auto loaded = std::make_unique<typename Traits::Workspace>();
  const auto settings = Traits::default_settings();
  typename Traits::Info info{};
  int checked = 0, with_active_rows = 0;
  // QPs spread over the run (the corner's are the ones with active constraints).
  const std::size_t stride = inputs.size() / static_cast<std::size_t>(max_steps_checked) + 1;
  for (std::size_t i = 0; i < inputs.size(); i += stride) {
    Traits::reset(*ws);
    ASSERT_EQ(static_cast<int>(Traits::linearize(inputs[i], *ws)), 0);
    Traits::condense(inputs[i], *ws);
    const auto st = Traits::solve_qp(settings, *ws, info);

    const mpcbench::QpData q = mpcbench::qp_data<Traits>(*ws);
    std::ostringstream out;
    mpcbench::write_qp(out, q);
    std::istringstream in(out.str());
    const mpcbench::QpData back = mpcbench::read_qp(in, "roundtrip");
    *loaded = typename Traits::Workspace{};
    mpcbench::load_qp<Traits>(back, *loaded);
    Traits::reset(*loaded);
    typename Traits::Info info2{};
    const auto st2 = Traits::solve_qp(settings, *loaded, info2);
    EXPECT_EQ(st, st2) << "step " << i;
    EXPECT_EQ(info.iterations, info2.iterations) << "step " << i;
    for (int j = 0; j < Traits::kNumVariables; ++j) {
      const double a = ws->qp_result.x[j], b = loaded->qp_result.x[j];
      EXPECT_TRUE(a == b || std::fabs(a - b) <= 1e-12) << "step " << i << " x[" << j << "] " << a << " vs " << b;
    }
    EXPECT_EQ(std::memcmp(ws->qp_result.x, loaded->qp_result.x, sizeof ws->qp_result.x), 0) << "step " << i;
    if (info.active_constraints > 0) ++with_active_rows;
    ++checked;
  }
  EXPECT_GT(checked, 10);
  EXPECT_GT(with_active_rows, 0);
}

}  // namespace

TEST(QpRoundTrip, KinLatHp10) { check_round_trip<kin_lat_hp10::Traits>(40); }
TEST(QpRoundTrip, KinLatHp25) { check_round_trip<kin_lat_hp25::Traits>(40); }
TEST(QpRoundTrip, DynCoupledHp25) { check_round_trip<dyn_coupled_hp25::Traits>(40); }

TEST(QpRoundTrip, SizeMismatchIsRejected) {
  mpcbench::QpData q;
  q.n = 3;
  q.m = 0;
  q.H.assign(9, 0.0);
  q.f.assign(3, 0.0);
  q.lb.assign(3, -1e20);
  q.ub.assign(3, 1e20);
  auto ws = std::make_unique<kin_lat_hp10::Traits::Workspace>();
  EXPECT_THROW(mpcbench::load_qp<kin_lat_hp10::Traits>(q, *ws), std::invalid_argument);
}

TEST(QpRoundTrip, UncondensedDumpHasEveryStage) {
  using T = kin_lat_hp10::Traits;
  const auto path = mpcgen::sim::make_thesis_corner();
  const auto inputs = mpcbench::record_closed_loop<T>(T::kName, run_of(T::kName), path, {}, 0.5);
  ASSERT_FALSE(inputs.empty());
  auto ws = std::make_unique<T::Workspace>();
  T::linearize(inputs.back(), *ws);
  T::condense(inputs.back(), *ws);
  std::ostringstream out;
  mpcbench::write_uncondensed<T>(out, 7, inputs.back(), *ws, mpcbench::manifest_block(T::kName));
  const std::string s = out.str();
  EXPECT_EQ(s.rfind("mpcgen-uncondensed 1\nvariant kin_lat_hp10\nstep 7\ndims 4 1 1 10 10\n", 0), 0u) << s;
  EXPECT_NE(s.find("\nQ 100 0 0 0\n"), std::string::npos) << s;
  EXPECT_NE(s.find("\ninput_row rate delta "), std::string::npos) << s;
  EXPECT_NE(s.find("\nslack tube 100000 1000\n"), std::string::npos) << s;
  EXPECT_NE(s.find("\nstage 9\n"), std::string::npos);
  EXPECT_NE(s.find("\nstage 10\nzref "), std::string::npos);
  // Per stage: zref, uref, p, nx rows of A, nx rows of B, c.
  std::istringstream lines(s);
  std::string line;
  int a_rows = 0, b_rows = 0, c_rows = 0;
  while (std::getline(lines, line)) {
    a_rows += line.rfind("A ", 0) == 0;
    b_rows += line.rfind("B ", 0) == 0;
    c_rows += line.rfind("c ", 0) == 0;
  }
  EXPECT_EQ(a_rows, 10 * 4);
  EXPECT_EQ(b_rows, 10 * 4);
  EXPECT_EQ(c_rows, 10);
}
