// The bench tool's per-variant machinery, as templates over a generated solver's Traits
// (docs/emitted-api.md): a recording controller for the closed loop, conversion of ws.qp to and
// from the QP file format, the uncondensed dump, and the analysis that re-solves every recorded QP
// with the generated solver (cold and warm) and with Ipopt.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "ipopt_qp.h"
#include "mpcbench/point_to_point.h"
#include "mpcbench/qp_file.h"
#include "mpcbench/report.h"
#include "mpcbench/stress.h"
#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/control/controller.h"
#include "mpcgen/sim/control/generated_mpc.h"
#include "mpcgen/sim/control/name_binding.h"
#include "mpcgen/sim/road/path.h"
#include "mpcgen/sim/vehicle/plant.h"
#include "mpcgen/sim/thesis/thesis_runs.h"

namespace mpcbench {

// Whether a solver's Workspace holds a linearisation point (solver.linearization: shifted or
// solver.sqp_iterations > 1 in its description).
template <class Workspace, class = void>
struct linearizes_at_plan : std::false_type {};
template <class Workspace>
struct linearizes_at_plan<Workspace, std::void_t<decltype(Workspace::has_linearization_point)>> : std::true_type {};

using Clock = std::chrono::steady_clock;
inline double micros(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::micro>(b - a).count();
}

// The weights and constraint layout of <name>.json (generated/<name>/), as the labelled lines of
// the uncondensed dump (docs/qp-format.md); "# manifest not found" if it cannot be read.
std::string manifest_block(const std::string& variant);
std::string generated_dir();  // where the manifests are read from (compile-time default)

// ---- the closed loop ---------------------------------------------------------------------------

// GeneratedMpc<Traits>, keeping a copy of every Input it solves.
template <class Traits>
class RecordingMpc : public mpcgen::sim::GeneratedMpc<Traits> {
 public:
  using Input = typename Traits::Input;
  using mpcgen::sim::GeneratedMpc<Traits>::GeneratedMpc;

  const std::vector<Input>& inputs() const { return inputs_; }
  std::vector<Input> take_inputs() { return std::move(inputs_); }

 protected:
  void observe_input(const Input& input) override { inputs_.push_back(input); }

 private:
  std::vector<Input> inputs_;
};

// Runs `run`'s closed loop (its plant, strategy and profile; scenario_for) on `path` and returns
// every Input the controller solved, in order. max_time > 0 shortens the run.
template <class Traits>
std::vector<typename Traits::Input> record_closed_loop(const std::string& name, const mpcgen::sim::ThesisRun& run,
                                                       const mpcgen::sim::Path& path,
                                                       const mpcgen::sim::VehicleParams& params, double max_time,
                                                       mpcgen::sim::RunResult* result = nullptr) {
  RecordingMpc<Traits> controller(name);
  auto plant = mpcgen::sim::make_plant(run.plant, params);
  mpcgen::sim::Scenario scenario = mpcgen::sim::scenario_for(run, params);
  if (max_time > 0) scenario.max_time = max_time;
  auto r = mpcgen::sim::run_closed_loop(path, *plant, controller, scenario, params);
  if (result) *result = std::move(r);
  return controller.take_inputs();
}

// The point-to-point run of an axis tracker (examples/tracker/): state 0 of the model, its
// position, moves from rest at 0 through kPointToPointTargets, each target held kPointToPointHold
// seconds (enough to settle: tests/solver/axis_tracker_closed_loop_test.cpp) as the reference of every stage (the other states' references 0), so that a move
// pushes the velocity, acceleration and jerk bounds active together. The model itself is the
// plant: the next state is Solution::z[1], the solver's own prediction for u_0 (exact for a
// linear model), so the run needs nothing of the model but that state 0 is what is tracked.
// Returns every Input solved, in order; `not_optimal` counts the solves that were not optimal.

template <class Traits>
std::vector<typename Traits::Input> record_point_to_point(double max_time, int& not_optimal) {
  using Input = typename Traits::Input;
  using Scalar = typename Traits::Scalar;
  auto input = std::make_unique<Input>();  // zero-initialised: rest at 0, no parameters
  auto ws = std::make_unique<typename Traits::Workspace>();
  Traits::default_data(*input);
  Traits::reset(*ws);
  typename Traits::Solution sol{};
  typename Traits::Info info{};
  const double ts = static_cast<double>(Traits::kSamplingTime);
  const double duration = max_time > 0 ? std::min(max_time, kPointToPointDuration) : kPointToPointDuration;
  const int steps = static_cast<int>(std::lround(duration / ts));
  std::vector<Input> inputs;
  inputs.reserve(static_cast<std::size_t>(steps));
  not_optimal = 0;
  for (int k = 0; k < steps; ++k) {
    const auto target_index = std::min(static_cast<std::size_t>(k * ts / kPointToPointHold), std::size(kPointToPointTargets) - 1);
    for (int i = 0; i <= Traits::kHorizon; ++i) input->zref[i][0] = static_cast<Scalar>(kPointToPointTargets[target_index]);
    inputs.push_back(*input);
    not_optimal += Traits::solve(*input, Traits::default_settings(), *ws, sol, info) != Traits::Status::kOptimal;
    for (int s = 0; s < Traits::kNumStates; ++s) input->x0[s] = sol.z[1][s];
    for (int q = 0; q < Traits::kNumInputs; ++q) input->u_prev[q] = sol.u[0][q];
  }
  return inputs;
}

// ---- ws.qp <-> QpData --------------------------------------------------------------------------

template <class Traits>
QpData qp_data(const typename Traits::Workspace& ws) {
  constexpr int n = Traits::kNumVariables, m = Traits::kNumConstraints;
  QpData d;
  d.n = n;
  d.m = m;
  d.H.resize(static_cast<std::size_t>(n) * n);
  d.A.assign(static_cast<std::size_t>(m) * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) d.H[static_cast<std::size_t>(i) * n + j] = static_cast<double>(ws.qp.h(i, j));
  d.f.assign(ws.qp.f, ws.qp.f + n);
  for (int r = 0; r < m; ++r) {
    // Columns outside the row's structural span are zero by contract; write them as 0.
    const int b = std::max(0, static_cast<int>(ws.qp.row_begin[r])), e = std::min(n, static_cast<int>(ws.qp.row_end[r]));
    for (int j = b; j < e; ++j) d.A[static_cast<std::size_t>(r) * n + j] = static_cast<double>(ws.qp.coefficient(r, j));
  }
  d.lbA.assign(ws.qp.lbA, ws.qp.lbA + m);
  d.ubA.assign(ws.qp.ubA, ws.qp.ubA + m);
  d.lb.assign(ws.qp.lb, ws.qp.lb + n);
  d.ub.assign(ws.qp.ub, ws.qp.ub + n);
  return d;
}

// Fills ws.qp from a file's QP; the row spans are [first nonzero, last nonzero + 1), packed into
// the solver's row storage (which holds the solver's own structural spans: a QP it dumped fits).
// A row equal to the row before it but for its first coefficient, negated, is stored as its
// mirror (DenseQp::row_mirror), as the solver stores the two sides of a slack row.
template <class Traits>
void load_qp(const QpData& d, typename Traits::Workspace& ws) {
  using Scalar = typename Traits::Scalar;
  constexpr int n = Traits::kNumVariables, m = Traits::kNumConstraints;
  if (d.n != n || d.m != m)
    throw std::invalid_argument(std::string(Traits::kName) + " solves QPs of size n = " + std::to_string(n) +
                                ", m = " + std::to_string(m) + ", not n = " + std::to_string(d.n) +
                                ", m = " + std::to_string(d.m));
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) ws.qp.h(i, j) = static_cast<Scalar>(d.h(i, j));
    ws.qp.f[i] = static_cast<Scalar>(d.f[i]);
    ws.qp.lb[i] = static_cast<Scalar>(d.lb[i]);
    ws.qp.ub[i] = static_cast<Scalar>(d.ub[i]);
  }
  for (int r = 0; r < m; ++r) {
    int b = n, e = 0;
    for (int j = 0; j < n; ++j) {
      if (d.a(r, j) != 0.0) {
        b = std::min(b, j);
        e = j + 1;
      }
    }
    if (e == 0) b = 0;
    ws.qp.row_begin[r] = static_cast<typename decltype(ws.qp)::RowIndex>(b);  // b, e <= n: they fit
    ws.qp.row_end[r] = static_cast<typename decltype(ws.qp)::RowIndex>(e);
    ws.qp.lbA[r] = static_cast<Scalar>(d.lbA[r]);
    ws.qp.ubA[r] = static_cast<Scalar>(d.ubA[r]);
    bool mirror = r > 0 && e > b && !ws.qp.row_mirror[r - 1] && ws.qp.row_begin[r - 1] == b && ws.qp.row_end[r - 1] == e &&
                  d.a(r, b) == -d.a(r - 1, b);
    for (int j = b + 1; mirror && j < e; ++j) mirror = d.a(r, j) == d.a(r - 1, j);
    ws.qp.row_mirror[r] = mirror;
  }
  if (!qp_pack_rows(ws.qp))
    throw std::invalid_argument(std::string(Traits::kName) + " stores " + std::to_string(Traits::kNumRowValues) +
                                " row coefficients (its structural row spans); this QP's rows need more");
  for (int r = 0; r < m; ++r) {
    if (ws.qp.row_mirror[r]) continue;  // (row r − 1's values)
    for (int j = ws.qp.row_begin[r]; j < ws.qp.row_end[r]; ++j) ws.qp.coefficient(r, j) = static_cast<Scalar>(d.a(r, j));
  }
}

inline mpcgen::reference::DenseQp to_reference(const QpData& d) {
  mpcgen::reference::DenseQp q;
  q.H.resize(d.n, d.n);
  q.A.resize(d.m, d.n);
  for (int i = 0; i < d.n; ++i)
    for (int j = 0; j < d.n; ++j) q.H(i, j) = d.h(i, j);
  for (int r = 0; r < d.m; ++r)
    for (int j = 0; j < d.n; ++j) q.A(r, j) = d.a(r, j);
  q.f = Eigen::Map<const Eigen::VectorXd>(d.f.data(), d.n);
  q.lb = Eigen::Map<const Eigen::VectorXd>(d.lb.data(), d.n);
  q.ub = Eigen::Map<const Eigen::VectorXd>(d.ub.data(), d.n);
  q.lbA = Eigen::Map<const Eigen::VectorXd>(d.lbA.data(), d.m);
  q.ubA = Eigen::Map<const Eigen::VectorXd>(d.ubA.data(), d.m);
  return q;
}

// ---- the uncondensed dump ----------------------------------------------------------------------

template <class Traits>
void write_uncondensed(std::ostream& out, std::size_t step, const typename Traits::Input& in,
                       const typename Traits::Workspace& ws, const std::string& manifest) {
  using Scalar = typename Traits::Scalar;
  constexpr int nx = Traits::kNumStates, nu = Traits::kNumInputs, np = Traits::kNumParameters;
  auto row = [&out](const char* label, const Scalar* v, int count) {
    out << label;
    for (int k = 0; k < count; ++k) out << ' ' << format_number(static_cast<double>(v[k]));
    out << '\n';
  };
  out << "mpcgen-uncondensed 1\n";
  out << "variant " << Traits::kName << "\n";
  out << "step " << step << "\n";
  out << "dims " << nx << ' ' << nu << ' ' << np << ' ' << Traits::kHorizon << ' ' << Traits::kControlHorizon << "\n";
  out << "Ts " << format_number(static_cast<double>(Traits::kSamplingTime)) << "\n";
  out << "states";
  for (int s = 0; s < nx; ++s) out << ' ' << Traits::state_name(s);
  out << "\ninputs";
  for (int u = 0; u < nu; ++u) out << ' ' << Traits::input_name(u);
  out << "\nparameters";
  for (int p = 0; p < np; ++p) out << ' ' << Traits::parameter_name(p);
  out << "\n";
  row("x0", in.x0, nx);
  row("u_prev", in.u_prev, nu);
  out << manifest;
  for (int i = 0; i < Traits::kHorizon; ++i) {
    Scalar A[nx][nx], B[nx][nu], c[nx];
    Traits::stage_matrices(ws, i, A, B, c);
    out << "stage " << i << "\n";
    row("zref", in.zref[i], nx);
    row("uref", in.uref[i], nu);
    row("p", in.param[i], np);
    for (int s = 0; s < nx; ++s) row("A", A[s], nx);
    for (int s = 0; s < nx; ++s) row("B", B[s], nu);
    row("c", c, nx);
  }
  out << "stage " << Traits::kHorizon << "\n";
  row("zref", in.zref[Traits::kHorizon], nx);
}

// ---- analysis ----------------------------------------------------------------------------------

struct AnalyseOptions {
  int repeats = 5;          // timing repetitions per QP; the minimum is kept
  int ipopt_every = 0;      // Ipopt on every k-th QP; 0: chosen so about ipopt_target QPs are solved; < 0: none
  int ipopt_target = 100;
  double ipopt_tolerance = 1e-12;
  std::string dump_dir;     // non-empty: write qp_NNNNNN.txt, .stages.txt and .sol.txt here
  int dump_every = 1;
  // Settings::shift_warm_start for the warm replay: -1 the description's, 0 off, 1 on.
  int shift_warm_start = -1;
};

// The timed phases of every valid QP of a replay, in order: each QP's minimum over its
// repetitions and, once retimed, over every pass.
struct PhaseTimes {
  std::vector<double> check, linearize, condense, qp_warm, recover, step_warm, qp_cold, step_cold;
  std::vector<std::size_t> ipopt_at;  // the QPs Ipopt solved (positions in the vectors above)
  std::vector<double> ipopt;          // Ipopt's time on each of them
};

// The report's timing statistics from `times`, and the Ipopt ratios on the same QPs.
inline void apply_times(const PhaseTimes& times, VariantReport& rep) {
  rep.check = compute_stats(times.check);
  rep.linearize = compute_stats(times.linearize);
  rep.condense = compute_stats(times.condense);
  rep.qp_warm = compute_stats(times.qp_warm);
  rep.qp_cold = compute_stats(times.qp_cold);
  rep.recover = compute_stats(times.recover);
  rep.step_warm = compute_stats(times.step_warm);
  rep.step_cold = compute_stats(times.step_cold);
  std::vector<double> qpw, qpc, stepw, ratios;
  for (std::size_t k = 0; k < times.ipopt_at.size(); ++k) {
    const std::size_t at = times.ipopt_at[k];
    qpw.push_back(times.qp_warm[at]);
    qpc.push_back(times.qp_cold[at]);
    stepw.push_back(times.step_warm[at]);
    ratios.push_back(times.ipopt[k] / times.qp_warm[at]);
  }
  rep.ipopt = compute_stats(times.ipopt);
  rep.qp_warm_subset = compute_stats(qpw);
  rep.qp_cold_subset = compute_stats(qpc);
  rep.step_warm_subset = compute_stats(stepw);
  if (!ratios.empty()) {
    rep.ratio_qp_warm = rep.ipopt.median / rep.qp_warm_subset.median;
    rep.ratio_qp_cold = rep.ipopt.median / rep.qp_cold_subset.median;
    rep.ratio_step_warm = rep.ipopt.median / rep.step_warm_subset.median;
    rep.min_ratio_qp_warm = *std::min_element(ratios.begin(), ratios.end());
  }
}

// The settings of a replay: the description's, with --shift-warm-start applied.
template <class Traits>
typename Traits::Settings replay_settings(const AnalyseOptions& opt) {
  auto settings = Traits::default_settings();
  if (opt.shift_warm_start >= 0) settings.shift_warm_start = opt.shift_warm_start == 1;
  return settings;
}

// A solver linearised at its previous plan (solver.linearization: shifted) keeps that plan in the
// workspace from solve() itself, not from the phases, and so does the shifted warm start its
// active set: the replay advances such a workspace the way the closed loop did, so that the next
// QP is linearised where it was recorded and starts from the active set the closed loop carried.
template <class Traits>
bool advances_by_solve(const typename Traits::Settings& settings) {
  return linearizes_at_plan<typename Traits::Workspace>::value ||
         (Traits::kShiftsWarmStart && settings.warm_start && settings.shift_warm_start);
}

// The state of a replay: the warm chain's workspace (carried from QP to QP, with a snapshot of it
// before each QP's repetitions) and the cold one (reset before every step), on the heap (a 200-stage
// workspace is megabytes), with their solutions and infos.
template <class Traits>
struct Replay {
  std::unique_ptr<typename Traits::Workspace> ws = std::make_unique<typename Traits::Workspace>();
  std::unique_ptr<typename Traits::Workspace> snapshot = std::make_unique<typename Traits::Workspace>();
  std::unique_ptr<typename Traits::Workspace> cws = std::make_unique<typename Traits::Workspace>();
  typename Traits::Solution sol{}, csol{};
  typename Traits::Info info{}, cinfo{};
  Replay() {
    Traits::reset(*ws);
    Traits::reset(*cws);
  }
};

// One QP of the warm replay: the phases timed `repeats` times from the workspace the last QP left
// (best[]: check, linearize, condense, solve_qp, recover, the step; each its minimum); the warm
// workspace ends as the last repetition (or the advancing solve) leaves it. False if the input or
// the model is invalid.
template <class Traits>
bool time_warm_qp(const typename Traits::Input& in, const typename Traits::Settings& settings, int repeats,
                  Replay<Traits>& replay, double (&best)[6], typename Traits::Status& st) {
  typename Traits::Workspace& ws = *replay.ws;
  typename Traits::Workspace& snapshot = *replay.snapshot;
  typename Traits::Solution& sol = replay.sol;
  typename Traits::Info& info = replay.info;
  snapshot = ws;
  for (double& b : best) b = std::numeric_limits<double>::infinity();
  bool valid = true;
  for (int r = 0; r < repeats; ++r) {
    ws = snapshot;
    const auto t0 = Clock::now();
    auto s0 = Traits::check_input(in);
    const auto t1 = Clock::now();
    auto s1 = Traits::linearize(in, ws);
    const auto t2 = Clock::now();
    Traits::condense(in, ws);
    const auto t3 = Clock::now();
    st = Traits::solve_qp(settings, ws, info);
    const auto t4 = Clock::now();
    Traits::recover(in, ws, sol, info);
    const auto t5 = Clock::now();
    valid = static_cast<int>(s0) == 0 && static_cast<int>(s1) == 0;
    const double d[6] = {micros(t0, t1), micros(t1, t2), micros(t2, t3), micros(t3, t4), micros(t4, t5),
                         micros(t0, t5)};
    for (int k = 0; k < 6; ++k) best[k] = std::min(best[k], d[k]);
  }
  if (advances_by_solve<Traits>(settings)) {
    ws = snapshot;
    Traits::solve(in, settings, ws, sol, info);
  }
  return valid;
}

// One QP of the cold replay: the workspace reset before each of `repeats` steps; qp and step
// receive the minima of solve_qp and of the whole step.
template <class Traits>
void time_cold_qp(const typename Traits::Input& in, const typename Traits::Settings& settings, int repeats,
                  Replay<Traits>& replay, double& qp, double& step, typename Traits::Status& cst) {
  typename Traits::Workspace& cws = *replay.cws;
  typename Traits::Solution& csol = replay.csol;
  typename Traits::Info& cinfo = replay.cinfo;
  qp = step = std::numeric_limits<double>::infinity();
  for (int r = 0; r < repeats; ++r) {
    Traits::reset(cws);
    const auto t0 = Clock::now();
    Traits::check_input(in);
    Traits::linearize(in, cws);
    Traits::condense(in, cws);
    const auto t3 = Clock::now();
    cst = Traits::solve_qp(settings, cws, cinfo);
    const auto t4 = Clock::now();
    Traits::recover(in, cws, csol, cinfo);
    const auto t5 = Clock::now();
    qp = std::min(qp, micros(t3, t4));
    step = std::min(step, micros(t0, t5));
  }
}

// Another timed pass over the recorded QPs of an analysis (mpcbench --passes).
template <class Traits>
class ReplayRetimer : public Retimer {
 public:
  ReplayRetimer(std::vector<typename Traits::Input> inputs, const AnalyseOptions& options, PhaseTimes times)
      : inputs_(std::move(inputs)), options_(options), times_(std::move(times)) {}
  void retime(VariantReport& rep) override {
    Replay<Traits> replay;
    const auto settings = replay_settings<Traits>(options_);
    typename Traits::Status st{}, cst{};
    const int repeats = std::max(1, options_.repeats);
    std::size_t k = 0;  // the valid QPs, as the analysis counted them
    for (const auto& in : inputs_) {
      double best[6];
      if (!time_warm_qp<Traits>(in, settings, repeats, replay, best, st)) continue;
      if (k >= times_.check.size()) break;  // (cannot happen: the replay is deterministic)
      double qp_cold = 0, step_cold = 0;
      time_cold_qp<Traits>(in, settings, repeats, replay, qp_cold, step_cold, cst);
      const auto keep = [](std::vector<double>& v, std::size_t at, double t) { v[at] = std::min(v[at], t); };
      keep(times_.check, k, best[0]);
      keep(times_.linearize, k, best[1]);
      keep(times_.condense, k, best[2]);
      keep(times_.qp_warm, k, best[3]);
      keep(times_.recover, k, best[4]);
      keep(times_.step_warm, k, best[5]);
      keep(times_.qp_cold, k, qp_cold);
      keep(times_.step_cold, k, step_cold);
      ++k;
    }
    ++rep.passes;
    apply_times(times_, rep);
  }

 private:
  std::vector<typename Traits::Input> inputs_;
  AnalyseOptions options_;
  PhaseTimes times_;
};

template <class Traits>
VariantReport analyse_inputs(const std::vector<typename Traits::Input>& inputs, const AnalyseOptions& opt) {
  constexpr int n = Traits::kNumVariables;
  constexpr int num_slack = Traits::kNumVariables - Traits::kControlHorizon * Traits::kNumInputs;
  VariantReport rep;
  rep.variant = Traits::kName;
  rep.n = n;
  rep.m = Traits::kNumConstraints;
  rep.steps = static_cast<int>(inputs.size());
  rep.repeats = std::max(1, opt.repeats);
  const std::size_t N = inputs.size();
  const bool use_ipopt = opt.ipopt_every >= 0;
  int every = opt.ipopt_every;
  if (every == 0) every = std::max<int>(1, static_cast<int>((N + opt.ipopt_target - 1) / std::max(1, opt.ipopt_target)));
  if (every <= 0) every = 1;
  rep.ipopt_every = use_ipopt ? every : 0;

  Replay<Traits> replay;
  const auto& ws = replay.ws;  // (the warm workspace, and the cold one below)
  const auto& cws = replay.cws;
  const auto settings = replay_settings<Traits>(opt);
  // Only a solver whose QP carries its active set stage by stage shifts it (kShiftsWarmStart);
  // the others ignore the setting, and their runs are not labelled as shifted.
  rep.shift_warm_start = Traits::kShiftsWarmStart && settings.warm_start && settings.shift_warm_start;
  const typename Traits::Info& info = replay.info;
  const typename Traits::Info& cinfo = replay.cinfo;
  const std::string manifest = opt.dump_dir.empty() ? std::string() : manifest_block(Traits::kName);

  PhaseTimes times;
  std::vector<double> it_w, it_c;
  for (std::size_t i = 0; i < N; ++i) {
    const auto& in = inputs[i];
    double best[6];
    typename Traits::Status st{};
    if (!time_warm_qp<Traits>(in, settings, rep.repeats, replay, best, st)) {
      ++rep.nonoptimal_warm;
      ++rep.nonoptimal_cold;
      continue;
    }
    if (static_cast<int>(st) != 0) ++rep.nonoptimal_warm;
    times.check.push_back(best[0]);
    times.linearize.push_back(best[1]);
    times.condense.push_back(best[2]);
    times.qp_warm.push_back(best[3]);
    times.recover.push_back(best[4]);
    times.step_warm.push_back(best[5]);
    it_w.push_back(info.iterations);

    double cbest_qp = 0, cbest_step = 0;
    typename Traits::Status cst{};
    time_cold_qp<Traits>(in, settings, rep.repeats, replay, cbest_qp, cbest_step, cst);
    if (static_cast<int>(cst) != 0) ++rep.nonoptimal_cold;
    times.qp_cold.push_back(cbest_qp);
    times.step_cold.push_back(cbest_step);
    it_c.push_back(cinfo.iterations);
    for (int j = 0; j < n; ++j)
      rep.max_cold_warm_dx =
          std::max(rep.max_cold_warm_dx, std::fabs(static_cast<double>(ws->qp_result.x[j] - cws->qp_result.x[j])));

    const QpData q = qp_data<Traits>(*ws);
    double x[n];
    for (int j = 0; j < n; ++j) x[j] = static_cast<double>(ws->qp_result.x[j]);
    rep.max_violation = std::max(rep.max_violation, max_constraint_violation(q, x));

    if (use_ipopt && i % static_cast<std::size_t>(every) == 0) {
      const auto dq = to_reference(q);
      const auto t0 = Clock::now();
      // Ipopt as users run it (its default mu_oracle), not the tests' faster reference setting.
      const auto ref = mpcgen::reference::solve_with_ipopt(dq, opt.ipopt_tolerance,
                                                           mpcgen::reference::MuOracle::kQualityFunction);
      const auto t1 = Clock::now();
      ++rep.ipopt_count;
      if (!ref.ok) ++rep.ipopt_failures;
      times.ipopt_at.push_back(times.qp_warm.size() - 1);
      times.ipopt.push_back(micros(t0, t1));
      for (int j = num_slack; j < n; ++j) rep.max_du = std::max(rep.max_du, std::fabs(x[j] - ref.x[j]));
      const double jo = qp_objective(q, x);
      rep.max_rel_objective =
          std::max(rep.max_rel_objective, std::fabs(jo - ref.objective) / std::max(1.0, std::fabs(ref.objective)));
      rep.max_violation_ipopt = std::max(rep.max_violation_ipopt, max_constraint_violation(q, ref.x.data()));
    }

    if (!opt.dump_dir.empty() && i % static_cast<std::size_t>(std::max(1, opt.dump_every)) == 0) {
      char stem[64];
      std::snprintf(stem, sizeof stem, "/qp_%06zu", i);
      const std::string base = opt.dump_dir + stem;
      write_qp_file(base + ".txt", q);
      std::ofstream unc(base + ".stages.txt");
      write_uncondensed<Traits>(unc, i, in, *ws, manifest);
      std::ofstream solf(base + ".sol.txt");
      solf << "# solution of " << Traits::kName << " in the closed loop (warm-started), step " << i << "\n";
      solf << "status " << Traits::to_string(st) << "\niterations " << info.iterations << "\nobjective "
           << format_number(static_cast<double>(ws->qp_result.objective)) << "\nx";
      for (int j = 0; j < n; ++j) solf << ' ' << format_number(x[j]);
      solf << "\n";
      if (!unc || !solf) throw std::runtime_error("error writing " + base + ".*");
    }
  }
  rep.iterations_warm = compute_stats(it_w);
  rep.iterations_cold = compute_stats(it_c);
  apply_times(times, rep);
  rep.retimer = std::make_shared<ReplayRetimer<Traits>>(inputs, opt, std::move(times));
  return rep;
}

// ---- one QP from a file ------------------------------------------------------------------------

struct SolveQpReport {
  std::string variant, status;
  int status_code = 0, iterations = 0, active = 0;
  double objective = 0, primal_residual = 0, dual_residual = 0, violation = 0;
  std::vector<double> x;
  Stats time_us;  // solve_qp, cold (reset before each repetition)
};

template <class Traits>
SolveQpReport solve_qp_data(const QpData& d, int repeats) {
  auto ws = std::make_unique<typename Traits::Workspace>();
  load_qp<Traits>(d, *ws);
  const auto settings = Traits::default_settings();
  typename Traits::Info info{};
  typename Traits::Status st{};
  std::vector<double> times;
  for (int r = 0; r < std::max(1, repeats); ++r) {
    Traits::reset(*ws);
    const auto t0 = Clock::now();
    st = Traits::solve_qp(settings, *ws, info);
    const auto t1 = Clock::now();
    times.push_back(micros(t0, t1));
  }
  SolveQpReport rep;
  rep.variant = Traits::kName;
  rep.status = Traits::to_string(st);
  rep.status_code = static_cast<int>(st);
  rep.iterations = info.iterations;
  rep.active = info.active_constraints;
  rep.objective = static_cast<double>(ws->qp_result.objective);
  rep.primal_residual = static_cast<double>(info.primal_residual);
  rep.dual_residual = static_cast<double>(info.dual_residual);
  rep.x.assign(ws->qp_result.x, ws->qp_result.x + Traits::kNumVariables);
  rep.violation = max_constraint_violation(d, rep.x.data());
  rep.time_us = compute_stats(times);
  return rep;
}

// ---- the variant list ----------------------------------------------------------------------------

struct RunOptions {
  double max_time = 0;  // > 0: shorten every closed loop to this many seconds
  AnalyseOptions analyse;
};

class VariantBench {
 public:
  virtual ~VariantBench() = default;
  virtual std::string name() const = 0;
  virtual int num_variables() const = 0;
  virtual int num_constraints() const = 0;
  virtual bool closed_loop() const = 0;  // a thesis vehicle variant the simulator can drive
  virtual bool point_to_point() const = 0;  // an axis tracker driven by record_point_to_point
  virtual std::size_t workspace_bytes() const = 0;
  // Records `run`'s closed loop and analyses its QPs. `run_result`, if given, receives the loop's indicators.
  virtual VariantReport run(const mpcgen::sim::ThesisRun& run, const mpcgen::sim::Path& path,
                            const mpcgen::sim::VehicleParams& params, const RunOptions& options,
                            mpcgen::sim::RunResult* run_result) = 0;
  // The point-to-point run (point_to_point() solvers only).
  virtual VariantReport run_point_to_point(const RunOptions& options) = 0;
  virtual SolveQpReport solve(const QpData& qp, int repeats) = 0;
  // The structural span of each QP row (the solver's layout::for_each_row), for --stress.
  virtual const std::vector<RowSpan>& row_spans() const = 0;
  virtual bool single_precision() const = 0;
};

template <class Traits>
class VariantBenchImpl : public VariantBench {
 public:
  VariantBenchImpl(bool closed_loop, bool point_to_point, std::vector<RowSpan> row_spans)
      : closed_loop_(closed_loop), point_to_point_(point_to_point), row_spans_(std::move(row_spans)) {}
  std::string name() const override { return Traits::kName; }
  int num_variables() const override { return Traits::kNumVariables; }
  int num_constraints() const override { return Traits::kNumConstraints; }
  bool closed_loop() const override { return closed_loop_; }
  bool point_to_point() const override { return point_to_point_; }
  std::size_t workspace_bytes() const override { return sizeof(typename Traits::Workspace); }
  VariantReport run(const mpcgen::sim::ThesisRun& run, const mpcgen::sim::Path& path,
                    const mpcgen::sim::VehicleParams& params, const RunOptions& options,
                    mpcgen::sim::RunResult* run_result) override {
    mpcgen::sim::RunResult result;
    const auto inputs = record_closed_loop<Traits>(Traits::kName, run, path, params, options.max_time, &result);
    VariantReport rep = analyse_inputs<Traits>(inputs, options.analyse);
    rep.table = run.table;
    rep.label = run.label;
    rep.plant = result.plant;
    rep.strategy = result.strategy;
    rep.completed = !result.indicators.failure();
    if (run_result) *run_result = std::move(result);
    return rep;
  }
  VariantReport run_point_to_point(const RunOptions& options) override {
    int not_optimal = 0;
    const auto inputs = record_point_to_point<Traits>(options.max_time, not_optimal);
    VariantReport rep = analyse_inputs<Traits>(inputs, options.analyse);
    rep.table = "point-to-point";
    rep.label = "moves";
    rep.plant = "the model";
    rep.strategy = "tracker";
    rep.completed = not_optimal == 0;
    return rep;
  }
  SolveQpReport solve(const QpData& qp, int repeats) override { return solve_qp_data<Traits>(qp, repeats); }
  const std::vector<RowSpan>& row_spans() const override { return row_spans_; }
  bool single_precision() const override { return sizeof(typename Traits::Scalar) < sizeof(double); }

 private:
  bool closed_loop_, point_to_point_;
  std::vector<RowSpan> row_spans_;
};

struct VariantFootprintPaths {
  std::string library;   // libmpcgen_solver_<name>.a
  std::string su_file;   // the -fstack-usage output of the solver's .cpp
  std::string source;    // generated/<name>/<name>.cpp
  std::string include_dir;
};

// Every generated solver this build has (registered_bench_variants.cpp, generated by CMake).
std::vector<std::unique_ptr<VariantBench>> make_variant_benches();
VariantFootprintPaths footprint_paths(const std::string& variant);
// .text, stack and (if measure_compile) compile time; workspace bytes from the bench.
Footprint measure_footprint(const VariantBench& bench, bool measure_compile);

}  // namespace mpcbench
