// The thesis's conclusions checked against the measured numbers. Each conclusion is a list of
// criteria; a criterion is a function of a figure source, evaluated once on our runs and once on
// the thesis's printed figures (the latter checks that the criterion says what the thesis says).
// Explanations are attached to criteria and printed only where a criterion fails on our runs;
// they quote the measurements they rest on.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <tuple>

#include "mpcgen/sim/report/number_text.h"
#include "mpcgen/sim/thesis/thesis_report.h"

namespace mpcgen::sim {

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::kConfirmed: return "confirmed";
    case Verdict::kPartlyConfirmed: return "partly confirmed";
    case Verdict::kNotConfirmed: return "not confirmed";
    case Verdict::kNotEvaluated: return "not evaluated";
  }
  return "?";
}

namespace {

constexpr double kTsMs = 10.0;               // the thesis's sampling time
constexpr double kRateLimitDegS = 40.0;      // steering-rate limit of Tables 7.1.1, 7.1.4, 7.2.1, 7.2.3
constexpr double kAcceptableZmaxCm = 50.0;   // "A zmax <= 0.5 meters is deemed acceptable" (6.4)
constexpr double kVeryAccurateZmaxCm = 5.0;  // a tenth of that
constexpr int kMinSpeed = 10, kMaxSpeed = 16;  // Table 7.3.1
const char* const kTable651Label = "CVXGEN MPC row, cruise 10 m/s";

// The figures of one table row, from our runs or from the thesis.
struct Fig {
  bool available = false;  // the row exists and (ours) its variant is built
  bool fails = false;
  double dz = 0, zmax = 0, udev = 0;
  double tsol_mean_ms = 0;  // the thesis's Tsol definition (mean)
  double tsol_cmp_ms = 0;   // for comparisons between rows: ours the median, the thesis's its mean
  double vdev = 0;          // ours only: mean |v - v_ref| [m/s]
  const RunResult* result = nullptr;  // ours only
};

class Source {
 public:
  explicit Source(const ThesisReproduction* ours) : ours_(ours) {}
  bool thesis() const { return ours_ == nullptr; }
  // Table 7.3.1 with each controller retuned for its speed: ours from rep.retuned (not available
  // when they were not run), the thesis's its own figures (the thesis retuned them).
  Source retuned() const {
    Source r = *this;
    r.retuned_ = true;
    return r;
  }

  Fig get(const std::string& table, const std::string& label) const {
    Fig f;
    if (thesis()) {
      const ThesisRun* r = find_thesis_run(table, label);
      if (!r) return f;
      f.available = true;
      f.fails = r->thesis.fails;
      f.dz = r->thesis.dz_cm;
      f.zmax = r->thesis.zmax_cm;
      f.udev = r->thesis.udev_deg;
      f.tsol_mean_ms = f.tsol_cmp_ms = r->thesis.tsol_ms;
      return f;
    }
    const ThesisComparison* c = find_comparison(*ours_, table, label);
    if (!c) return f;
    const RetunedComparison* t = retuned_ && table == "7.3.1" ? find_retuned(*ours_, c->run) : nullptr;
    if (retuned_ && table == "7.3.1" && !(t && t->built)) return f;
    if (!t && !c->built) return f;
    const RunResult& result = t ? t->result : c->result;
    const Indicators& k = result.indicators;
    f.available = true;
    f.fails = k.failure();
    f.dz = k.dz_cm;
    f.zmax = k.zmax_cm;
    f.udev = k.udev_deg;
    f.tsol_mean_ms = k.tsol.mean_us / 1000.0;
    f.tsol_cmp_ms = k.tsol.median_us / 1000.0;
    f.vdev = k.vdev;
    f.result = &result;
    return f;
  }

  // Deviations in the source's precision: ours two decimals below 10, the thesis's as printed.
  std::string cm(double x) const { return len(x) + " cm"; }
  std::string len(double x) const {
    if (thesis()) return thesis_figure_text(x);
    return std::fabs(x) < 10.0 ? number_text("%.2f", x) : number_text("%.1f", x);
  }
  std::string deg(double x) const { return (thesis() ? thesis_figure_text(x) : number_text("%.2f", x)) + "°"; }
  std::string time(double ms) const {
    return thesis() ? thesis_figure_text(ms) + " ms" : number_text("%.1f", 1000.0 * ms) + " µs";
  }

 private:
  const ThesisReproduction* ours_;
  bool retuned_ = false;
};

struct Check {
  std::optional<bool> holds;  // nullopt: not evaluable (a variant is not built, or no numbers)
  std::string evidence;
};

Check missing(const std::string& what) { return {std::nullopt, what + ": not built"}; }

// Returns a Check if one of the rows is missing or failed (a failed run meets no criterion that
// compares its numbers), else nullopt.
std::optional<Check> need(const Source& src, std::initializer_list<std::pair<const Fig*, const char*>> rows) {
  for (const auto& [f, name] : rows)
    if (!f->available) return missing(name);
  for (const auto& [f, name] : rows)
    if (f->fails) return Check{false, std::string(name) + " fails"};
  (void)src;
  return std::nullopt;
}

struct Criterion {
  std::string text;
  std::function<Check(const Source&)> test;
  // Where and why not, from the measurements; called only when the criterion fails on our runs.
  std::function<std::string(const ThesisReproduction&)> why_not;
};

struct Conclusion {
  std::string id, title, claim;
  std::vector<Criterion> criteria;
};

// --- helpers on our runs ---------------------------------------------------------------------

const RunResult* ours_result(const ThesisReproduction& rep, const std::string& table, const std::string& label) {
  const ThesisComparison* c = find_comparison(rep, table, label);
  return c && c->built ? &c->result : nullptr;
}

const SupplementaryComparison* supplementary(const ThesisReproduction& rep, const std::string& group,
                                             const std::string& variant) {
  for (const SupplementaryComparison& s : rep.supplementary)
    if (s.run->group == group && s.run->variant == variant && s.built) return &s;
  return nullptr;
}

// Share of the steps whose steering moved at (within 1 % of) the thesis's rate limit.
double rate_limited_share(const RunResult& r) {
  if (r.log.size() < 2) return 0.0;
  int at_limit = 0;
  for (std::size_t i = 1; i < r.log.size(); ++i) {
    const double dt = r.log[i].t - r.log[i - 1].t;
    if (dt <= 0) continue;
    const double rate = std::fabs(r.log[i].delta - r.log[i - 1].delta) / dt * 180.0 / M_PI;
    if (rate >= 0.99 * kRateLimitDegS) ++at_limit;
  }
  return static_cast<double>(at_limit) / static_cast<double>(r.log.size() - 1);
}

const StepRecord* largest_deviation(const RunResult& r) {
  const StepRecord* worst = nullptr;
  for (const StepRecord& s : r.log)
    if (!worst || std::fabs(s.offset) > std::fabs(worst->offset)) worst = &s;
  return worst;
}

// Arc length where the test corner's curvature ends.
double corner_exit(const ThesisReproduction& rep) {
  const Path path = make_thesis_corner(rep.setup.corner);
  double exit = 0.0;
  for (const Waypoint& w : path.waypoints())
    if (std::fabs(w.curvature) > 1e-9) exit = w.s;
  return exit;
}

// The part of the run's mean |v - v_ref| that accrues at or after arc length s_from.
double speed_error_after(const RunResult& r, double s_from) {
  if (r.log.empty()) return 0.0;
  double sum = 0.0;
  for (const StepRecord& s : r.log)
    if (s.s >= s_from) sum += std::fabs(s.vx - s.v_ref);
  return sum / static_cast<double>(r.log.size());
}

std::string speed_label(const char* model, int v) { return std::string(model) + ", " + std::to_string(v) + " m/s"; }

// Highest speed of Table 7.3.1 up to which every speed from 10 m/s completes (0: not even 10).
std::optional<int> highest_completed(const Source& src, const char* model) {
  int best = 0;
  for (int v = kMinSpeed; v <= kMaxSpeed; ++v) {
    const Fig f = src.get("7.3.1", speed_label(model, v));
    if (!f.available) return std::nullopt;
    if (f.fails) break;
    best = v;
  }
  return best;
}

std::string upto(std::optional<int> v) {
  if (!v) return "not built";
  return *v == 0 ? "none" : "up to " + std::to_string(*v) + " m/s";
}

// --- the conclusions -----------------------------------------------------------------------------

std::vector<Conclusion> make_conclusions() {
  std::vector<Conclusion> out;

  // Table 7.1.2 and its text (7.1.1).
  {
    Conclusion c{"7.1.2", "Prediction horizon",
                 "increasing the horizon from Hp = 10 to 25 halves the average waypoint deviation and reduces the "
                 "maximum deviation from 10 cm to about 1 cm; Hp = 30 gains nothing over Hp = 25 and its solver "
                 "time is slightly too long (above Ts = 10 ms), so Hp = 25 becomes the standard.",
                 {}};
    auto rows = [](const Source& s) {
      return std::array<Fig, 3>{s.get("7.1.2", "Hp = 10"), s.get("7.1.2", "Hp = 25"), s.get("7.1.2", "Hp = 30")};
    };
    auto why_deviation = [](const ThesisReproduction& rep) {
      std::string w;
      double worst = 0;
      for (const char* l : {"Hp = 10", "Hp = 25", "Hp = 30"})
        if (const RunResult* r = ours_result(rep, "7.1.2", l)) worst = std::max(worst, r->indicators.zmax_cm);
      w += "all three horizons stay within " + number_text("%.1f", worst) +
           " cm on our corner. Its easing curves ramp the curvature, and with it the steering reference, up over " +
           number_text("%.1f", rep.setup.corner.transition_length) +
           " m, so even Hp = 10 (0.1 s, 1 m of preview) is never surprised by the corner; the thesis's geometry "
           "is unknown, and a curvature step defeats every horizon (S2).";
      if (const RunResult* r = ours_result(rep, "7.1.2", "Hp = 25"))
        if (const StepRecord* s = largest_deviation(*r)) {
          const double a = std::fabs(s->a);
          w += " What is left is the corner entry: Hp = 25 deviates most at s = " + number_text("%.1f", s->s) +
               " m, where the PI is still braking (v = " + number_text("%.1f", s->vx) + " m/s against " +
               number_text("%.1f", s->v_ref) + " m/s, a = " + number_text("%.1f", s->a) +
               " m/s²). The MPC predicts that deceleration, but Algorithm 1 places the stages v Ts apart at the "
               "current speed, a mismatch growing with the square of the horizon: ½ a (Hp Ts)² = " +
               number_text("%.1f", 50.0 * a * 0.1 * 0.1) + " cm at Hp = 10, " + number_text("%.1f", 50.0 * a * 0.25 * 0.25) +
               " cm at Hp = 25.";
        }
      const SupplementaryComparison* b10 = supplementary(rep, "S1", "kin_lat_hp10");
      const SupplementaryComparison* b25 = supplementary(rep, "S1", "kin_lat_hp25");
      const SupplementaryComparison* b30 = supplementary(rep, "S1", "kin_lat_hp30");
      auto zmax3 = [](const SupplementaryComparison* a, const SupplementaryComparison* b,
                      const SupplementaryComparison* c) {
        auto z = [](const SupplementaryComparison* x) {
          return x->result.indicators.failure() ? std::string("fails") : number_text("%.2f", x->result.indicators.zmax_cm);
        };
        return z(a) + " / " + z(b) + " / " + z(c) + " cm for Hp = 10 / 25 / 30";
      };
      if (b10 && b25 && b30)
        w += " With the braking profile, which slows to the corner speed at 1 m/s² before the corner (S1), zmax "
             "is " + zmax3(b10, b25, b30) + ".";
      const SupplementaryComparison* a10 = supplementary(rep, "S4", "kin_lat_hp10");
      const SupplementaryComparison* a25 = supplementary(rep, "S4", "kin_lat_hp25");
      const SupplementaryComparison* a30 = supplementary(rep, "S4", "kin_lat_hp30");
      if (a10 && a25 && a30) {
        w += " Keeping the vmax profile but spacing the stages by the planned deceleration (S4), it is " +
             zmax3(a10, a25, a30) + ".";
        const Indicators &k10 = a10->result.indicators, &k25 = a25->result.indicators;
        if (!k10.failure() && !k25.failure() && k10.zmax_cm <= k25.zmax_cm)
          w += " Hp = 10 stays the most accurate even then: on a corner with easing curves the longer preview "
               "has nothing to add.";
      }
      return w;
    };
    c.criteria.push_back({"dz(Hp = 25) <= ½ dz(Hp = 10)",
                          [rows](const Source& s) -> Check {
                            const auto f = rows(s);
                            if (auto n = need(s, {{&f[0], "Hp = 10"}, {&f[1], "Hp = 25"}})) return *n;
                            return {f[1].dz <= 0.5 * f[0].dz, "Hp 10: " + s.cm(f[0].dz) + ", Hp 25: " + s.cm(f[1].dz)};
                          },
                          why_deviation});
    c.criteria.push_back({"zmax(Hp = 25) < zmax(Hp = 10)",
                          [rows](const Source& s) -> Check {
                            const auto f = rows(s);
                            if (auto n = need(s, {{&f[0], "Hp = 10"}, {&f[1], "Hp = 25"}})) return *n;
                            return {f[1].zmax < f[0].zmax,
                                    "Hp 10: " + s.cm(f[0].zmax) + ", Hp 25: " + s.cm(f[1].zmax)};
                          },
                          why_deviation});
    c.criteria.push_back({"Hp = 30 gains nothing: its dz and zmax are not 10 % below Hp = 25's",
                          [rows](const Source& s) -> Check {
                            const auto f = rows(s);
                            if (auto n = need(s, {{&f[1], "Hp = 25"}, {&f[2], "Hp = 30"}})) return *n;
                            return {f[2].dz >= 0.9 * f[1].dz && f[2].zmax >= 0.9 * f[1].zmax,
                                    "dz " + s.len(f[1].dz) + " → " + s.len(f[2].dz) + ", zmax " + s.len(f[1].zmax) +
                                        " → " + s.len(f[2].zmax) + " cm"};
                          },
                          nullptr});
    c.criteria.push_back({"Tsol grows with the horizon: Tsol(10) < Tsol(25) < Tsol(30) (ours: median)",
                          [rows](const Source& s) -> Check {
                            const auto f = rows(s);
                            if (!f[0].available || !f[1].available || !f[2].available) return missing("a horizon");
                            return {f[0].tsol_cmp_ms < f[1].tsol_cmp_ms && f[1].tsol_cmp_ms < f[2].tsol_cmp_ms,
                                    s.time(f[0].tsol_cmp_ms) + ", " + s.time(f[1].tsol_cmp_ms) + ", " +
                                        s.time(f[2].tsol_cmp_ms)};
                          },
                          [](const ThesisReproduction&) {
                            return std::string("the medians are tens of microseconds apart at most; on a shared "
                                               "machine their order can change from run to run.");
                          }});
    c.criteria.push_back({"Tsol(Hp = 25) <= Ts = 10 ms < Tsol(Hp = 30) (mean)",
                          [rows](const Source& s) -> Check {
                            const auto f = rows(s);
                            if (!f[1].available || !f[2].available) return missing("a horizon");
                            return {f[1].tsol_mean_ms <= kTsMs && f[2].tsol_mean_ms > kTsMs,
                                    "Hp 25: " + s.time(f[1].tsol_mean_ms) + ", Hp 30: " + s.time(f[2].tsol_mean_ms)};
                          },
                          [](const ThesisReproduction& rep) {
                            const RunResult* r = ours_result(rep, "7.1.2", "Hp = 30");
                            std::string w = "our Tsol is the generated C++ solver on this machine";
                            if (r && r->indicators.tsol.mean_us > 0)
                              w += ": a mean of " + number_text("%.0f", r->indicators.tsol.mean_us) + " µs at Hp = 30, " +
                                   number_text("%.0f", kTsMs * 1000.0 / r->indicators.tsol.mean_us) + " times below Ts";
                            return w + "; the thesis's was MATLAB + CVXGEN on a 2015 PC. The real-time reason to "
                                       "stop at Hp = 25 does not arise here.";
                          }});
    out.push_back(std::move(c));
  }

  // Table 7.3.1 and its text.
  {
    Conclusion c{"7.3.1", "Lateral stability at constant speed",
                 "driving the corner at a constant speed, the dynamic lateral MPC copes with higher speeds than the "
                 "kinematic one: the kinematic MPC completes the corner up to 14 m/s, the dynamic MPC up to 15 m/s, "
                 "both fail at 16 m/s (the corner's curvature speed limit is about 7 m/s).",
                 {}};
    c.criteria.push_back({"the dynamic MPC completes every speed up to a higher one than the kinematic MPC",
                          [](const Source& s) -> Check {
                            const auto k = highest_completed(s, "kinematic"), d = highest_completed(s, "dynamic");
                            if (!k || !d) return missing("a 7.3.1 variant");
                            return {*d > *k, "kinematic " + upto(k) + ", dynamic " + upto(d)};
                          },
                          [](const ThesisReproduction& rep) {
                            Source s(&rep);
                            return "the kinematic MPC completes " + upto(highest_completed(s, "kinematic")) +
                                   ", the dynamic MPC " + upto(highest_completed(s, "dynamic")) +
                                   "; see the next criterion.";
                          }});
    c.criteria.push_back(
        {"each completes the speeds it completes in the thesis (kinematic up to 14, dynamic up to 15 m/s)",
         [](const Source& s) -> Check {
           const Source thesis(nullptr);
           const auto k = highest_completed(s, "kinematic"), d = highest_completed(s, "dynamic");
           if (!k || !d) return missing("a 7.3.1 variant");
           return {*k >= *highest_completed(thesis, "kinematic") && *d >= *highest_completed(thesis, "dynamic"),
                   "kinematic " + upto(k) + ", dynamic " + upto(d)};
         },
         [](const ThesisReproduction& rep) {
           Source s(&rep);
           std::string w;
           double failing_share = 0, ok_share = 0;
           int failing = 0, ok = 0;
           std::string plotted;  // a failed run with plots in the report
           for (const char* model : {"kinematic", "dynamic"})
             for (int v = kMinSpeed; v <= kMaxSpeed; ++v) {
               const RunResult* r = ours_result(rep, "7.3.1", speed_label(model, v));
               if (!r) continue;
               if (r->indicators.failure()) {
                 failing_share += rate_limited_share(*r);
                 ++failing;
                 const ThesisRun* run = find_thesis_run("7.3.1", speed_label(model, v));
                 if (run && run->figure && plotted.empty()) plotted = run->label;
               } else {
                 ok_share += rate_limited_share(*r);
                 ++ok;
               }
             }
           w += "ours complete " + upto(highest_completed(s, "kinematic")) + " (kinematic) and " +
                upto(highest_completed(s, "dynamic")) + " (dynamic).";
           if (failing > 0) {
             w += " In the failed runs the steering moves at its 40°/s rate limit in " +
                  number_text("%.0f", 100.0 * failing_share / failing) + " % of the steps before the car leaves the road";
             if (ok > 0) w += " (" + number_text("%.0f", 100.0 * ok_share / ok) + " % in the completed ones)";
             w += ": it ramps up and down at that rate around its reference, a growing oscillation";
             if (!plotted.empty()) w += " (see the plots of '" + plotted + "')";
             w += ". The linear-tyre plant has no friction limit, so it is the controller that gives up, not the "
                  "tyres.";
           }
           w += " The thesis retuned its controllers for each speed for this test, \"without penalizing e.g. "
                "jerking in steering angles or tyre slip\"; ours keep the tunings of Tables 7.1.1 and 7.1.4, the "
                "40°/s limit included, at every speed.";
           if (!rep.retuned.empty()) {
             const int k = highest_completed_speed(rep, "kinematic", true), d = highest_completed_speed(rep, "dynamic", true);
             auto text = [](int v) { return v < 0 ? std::string("not built") : v == 0 ? std::string("none")
                                                                   : "up to " + std::to_string(v) + " m/s"; };
             w += " Retuned per speed (the second Table 7.3.1, the same limits), the kinematic MPC completes " +
                  text(k) + ", the dynamic MPC " + text(d) +
                  (k >= 0 && d >= 0 && d > k ? ": the dynamic MPC copes with higher speeds, as in the thesis."
                                             : ".");
           }
           return w;
         }});
    // The thesis's own protocol: each controller retuned for each speed (the second Table 7.3.1).
    c.criteria.push_back({"retuned per speed: the dynamic MPC completes every speed up to a higher one than the "
                          "kinematic MPC",
                          [](const Source& src) -> Check {
                            const Source s = src.retuned();
                            const auto k = highest_completed(s, "kinematic"), d = highest_completed(s, "dynamic");
                            if (!k || !d) return missing("a retuned 7.3.1 run");
                            return {*d > *k, "kinematic " + upto(k) + ", dynamic " + upto(d)};
                          },
                          [](const ThesisReproduction& rep) {
                            const Source s = Source(&rep).retuned();
                            return "retuned, the kinematic MPC completes " + upto(highest_completed(s, "kinematic")) +
                                   ", the dynamic MPC " + upto(highest_completed(s, "dynamic")) + ".";
                          }});
    c.criteria.push_back(
        {"retuned per speed: each completes the speeds it completes in the thesis (kinematic up to 14, dynamic up "
         "to 15 m/s)",
         [](const Source& src) -> Check {
           const Source s = src.retuned(), thesis(nullptr);
           const auto k = highest_completed(s, "kinematic"), d = highest_completed(s, "dynamic");
           if (!k || !d) return missing("a retuned 7.3.1 run");
           return {*k >= *highest_completed(thesis, "kinematic") && *d >= *highest_completed(thesis, "dynamic"),
                   "kinematic " + upto(k) + ", dynamic " + upto(d)};
         },
         [](const ThesisReproduction& rep) {
           const Source s = Source(&rep).retuned();
           const auto k = highest_completed(s, "kinematic");
           std::string w = "retuned, the kinematic MPC completes " + upto(k) + ", the dynamic MPC " +
                           upto(highest_completed(s, "dynamic")) + ".";
           if (k && *k < kMaxSpeed) {
             const int v = *k + 1;
             const RetunedComparison* t = find_retuned(rep, find_thesis_run("7.3.1", speed_label("kinematic", v)));
             const RunResult* one = ours_result(rep, "7.3.1", speed_label("kinematic", v));
             if (t && t->built && one && t->result.indicators.failure()) {
               const double half = 0.5 * rep.setup.corner.width;
               auto leaves_at = [half](const RunResult& r) {
                 for (const StepRecord& st : r.log)
                   if (std::fabs(st.offset) > half) return st.s;
                 return -1.0;
               };
               w += " At " + std::to_string(v) + " m/s the search found no weights that complete the corner: the "
                    "retuned car leaves the road at s = " + number_text("%.1f", leaves_at(t->result)) + " m (the one-tuning "
                    "car at s = " + number_text("%.1f", leaves_at(*one)) + " m; the curvature starts at s = " +
                    number_text("%.0f", rep.setup.corner.straight_in) + " m), with the steering at its 40°/s rate limit in " +
                    number_text("%.0f", 100.0 * rate_limited_share(t->result)) + " % of the steps.";
               const RetunedComparison* dyn =
                   find_retuned(rep, find_thesis_run("7.3.1", speed_label("dynamic", v)));
               if (dyn && dyn->built && !dyn->result.indicators.failure())
                 w += " The retuned dynamic MPC, whose model has the slip and yaw dynamics the steering lags "
                      "behind, completes " + std::to_string(v) + " m/s (zmax " +
                      number_text("%.1f", dyn->result.indicators.zmax_cm) + " cm).";
             }
           }
           return w;
         }});
    out.push_back(std::move(c));
  }

  // 8.1 Model complexity.
  {
    Conclusion c{"8.1", "Model complexity in the MPC",
                 "the same simple model in the MPC and the plant yields very accurate path following; a less complex "
                 "(kinematic) MPC can control the dynamic vehicle in fair conditions, with a longitudinal controller "
                 "slowing it in the corner; a more accurate (dynamic) MPC model yields better path following; in "
                 "extreme situations (Table 7.3.1) the kinematic MPC is not good enough and must work harder on "
                 "the steering (larger udev).",
                 {}};
    c.criteria.push_back(
        {"kinematic MPC on the kinematic plant: zmax <= 5 cm (a tenth of the thesis's 0.5 m acceptability limit) "
         "in Tables 6.5.1 and 7.1.2 (Hp = 25)",
         [](const Source& s) -> Check {
           const Fig a = s.get("6.5.1", kTable651Label);
           const Fig b = s.get("7.1.2", "Hp = 25");
           if (auto n = need(s, {{&a, "6.5.1"}, {&b, "7.1.2 Hp = 25"}})) return *n;
           return {a.zmax <= kVeryAccurateZmaxCm && b.zmax <= kVeryAccurateZmaxCm,
                   "6.5.1: " + s.cm(a.zmax) + ", 7.1.2: " + s.cm(b.zmax)};
         },
         nullptr});
    c.criteria.push_back(
        {"the same kinematic MPC and profile deviate more on the dynamic plant: zmax(7.1.3) > zmax(7.1.2, Hp = 25)",
         [](const Source& s) -> Check {
           const Fig a = s.get("7.1.2", "Hp = 25"), b = s.get("7.1.3", "kinematic decoupled on dynamic plant");
           if (auto n = need(s, {{&a, "7.1.2"}, {&b, "7.1.3"}})) return *n;
           return {b.zmax > a.zmax, "kinematic plant " + s.cm(a.zmax) + ", dynamic plant " + s.cm(b.zmax)};
         },
         nullptr});
    c.criteria.push_back(
        {"with a speed profile, every kinematic-MPC run on the dynamic plant (7.1.3, 7.2.2, kinematic rows of "
         "7.4.1) completes with zmax <= 50 cm",
         [](const Source& s) -> Check {
           const std::pair<const char*, const char*> rows[] = {
               {"7.1.3", "kinematic decoupled on dynamic plant"}, {"7.2.2", "kinematic coupled"},
               {"7.4.1", "kin. decoupled, vmax"}, {"7.4.1", "kin. decoupled, new"},
               {"7.4.1", "kin. coupled, vmax"}, {"7.4.1", "kin. coupled, new"}};
           double worst = 0;
           int failed = 0;
           for (const auto& [t, l] : rows) {
             const Fig f = s.get(t, l);
             if (!f.available) return missing(l);
             if (f.fails) ++failed;
             else worst = std::max(worst, f.zmax);
           }
           return {failed == 0 && worst <= kAcceptableZmaxCm,
                   (failed ? std::to_string(failed) + " fail; " : std::string()) + "largest zmax " + s.cm(worst)};
         },
         nullptr});
    const char* pairs[][3] = {{"decoupled, vmax", "kin. decoupled, vmax", "dyn. decoupled, vmax"},
                              {"decoupled, new", "kin. decoupled, new", "dyn. decoupled, new"},
                              {"coupled, vmax", "kin. coupled, vmax", "dyn. coupled, vmax"},
                              {"coupled, new", "kin. coupled, new", "dyn. coupled, new"}};
    auto pair_fig = [](const Source& s, const char* l) { return s.get("7.4.1", l); };
    c.criteria.push_back(
        {"in each of the 4 strategy and profile pairs of Table 7.4.1 the dynamic MPC has lower dz and zmax than "
         "the kinematic MPC",
         [pairs, pair_fig](const Source& s) -> Check {
           int better = 0;
           std::string worse;
           for (const auto& p : pairs) {
             const Fig k = pair_fig(s, p[1]), d = pair_fig(s, p[2]);
             if (auto n = need(s, {{&k, p[1]}, {&d, p[2]}})) return *n;
             if (d.dz < k.dz && d.zmax < k.zmax) ++better;
             else worse += std::string(worse.empty() ? "" : "; ") + p[0];
           }
           return {better == 4,
                   std::to_string(better) + " of 4" + (worse.empty() ? std::string() : " (not: " + worse + ")")};
         },
         [pairs, pair_fig](const ThesisReproduction& rep) {
           Source s(&rep);
           std::string w;
           for (const auto& p : pairs) {
             const Fig k = pair_fig(s, p[1]), d = pair_fig(s, p[2]);
             if (d.dz < k.dz && d.zmax < k.zmax) continue;
             w += std::string(w.empty() ? "" : "; ") + p[0] + ": dynamic dz " + s.cm(d.dz) + ", zmax " + s.cm(d.zmax) +
                  " against kinematic " + s.cm(k.dz) + ", " + s.cm(k.zmax);
           }
           int s3 = 0, s3_failed = 0;
           for (const SupplementaryComparison& x : rep.supplementary)
             if (x.run->group == "S3" && x.built) {
               ++s3;
               if (x.result.indicators.failure()) ++s3_failed;
             }
           w += ". Both models follow within a few centimetres on our plant, so their ranking can turn on "
                "millimetres";
           if (rep.setup.heading == KinematicHeading::kCourse && s3 > 0)
             w += "; our kinematic variants get the course angle, which takes away most of what the kinematic "
                  "model does not describe (fed the yaw angle, " + std::to_string(s3_failed) + " of " +
                  std::to_string(s3) + " S3 runs fail)";
           return w + ".";
         }});
    c.criteria.push_back(
        {"at the highest constant speed both complete (Table 7.3.1), the kinematic MPC's udev exceeds the "
         "dynamic MPC's",
         [](const Source& s) -> Check {
           const auto k = highest_completed(s, "kinematic"), d = highest_completed(s, "dynamic");
           if (!k || !d) return missing("a 7.3.1 variant");
           const int v = std::min(*k, *d);
           if (v == 0) return {std::nullopt, "neither completes 10 m/s"};
           const Fig fk = s.get("7.3.1", speed_label("kinematic", v)), fd = s.get("7.3.1", speed_label("dynamic", v));
           return {fk.udev > fd.udev, "at " + std::to_string(v) + " m/s: kinematic " + s.deg(fk.udev) + ", dynamic " +
                                          s.deg(fd.udev)};
         },
         nullptr});
    out.push_back(std::move(c));
  }

  // 8.2 Longitudinal control.
  {
    Conclusion c{"8.2", "Longitudinal control",
                 "the major advantage of a longitudinal controller over travelling at constant speed is a more stable "
                 "vehicle in the corners, since the speed adapts; in speed tracking the PI is slower than the "
                 "coupled MPC (Fig. 7.2.1).",
                 {}};
    c.criteria.push_back(
        {"with the PI on the vmax profile (7.1.3, 7.1.5) zmax is lower than at a constant 10 m/s (7.3.1), for the "
         "kinematic and the dynamic lateral MPC",
         [](const Source& s) -> Check {
           const Fig kp = s.get("7.1.3", "kinematic decoupled on dynamic plant"), kc = s.get("7.3.1", "kinematic, 10 m/s");
           const Fig dp = s.get("7.1.5", "dynamic decoupled"), dc = s.get("7.3.1", "dynamic, 10 m/s");
           if (auto n = need(s, {{&kp, "7.1.3"}, {&kc, "7.3.1 kinematic 10 m/s"}, {&dp, "7.1.5"},
                                 {&dc, "7.3.1 dynamic 10 m/s"}}))
             return *n;
           return {kp.zmax < kc.zmax && dp.zmax < dc.zmax, "kinematic " + s.cm(kp.zmax) + " vs " + s.cm(kc.zmax) +
                                                               ", dynamic " + s.cm(dp.zmax) + " vs " + s.cm(dc.zmax)};
         },
         nullptr});
    auto vdev_check = [](const Source& s) -> Check {
      if (s.thesis()) return {true, "stated (Fig. 7.2.1, no numbers)"};
      const Fig kd = s.get("7.4.1", "kin. decoupled, vmax"), kc = s.get("7.4.1", "kin. coupled, vmax");
      const Fig dd = s.get("7.4.1", "dyn. decoupled, vmax"), dc = s.get("7.4.1", "dyn. coupled, vmax");
      if (auto n = need(s, {{&kd, "kin. decoupled"}, {&kc, "kin. coupled"}, {&dd, "dyn. decoupled"},
                            {&dc, "dyn. coupled"}}))
        return *n;
      return {kd.vdev > kc.vdev && dd.vdev > dc.vdev,
              "kinematic " + number_text("%.2f", kd.vdev) + " vs " + number_text("%.2f", kc.vdev) + " m/s, dynamic " +
                  number_text("%.2f", dd.vdev) + " vs " + number_text("%.2f", dc.vdev) + " m/s"};
    };
    c.criteria.push_back(
        {"the PI follows the speed reference less closely than the coupled MPC: mean |v - vref| is larger "
         "decoupled than coupled, kinematic and dynamic MPC, vmax profile (7.4.1)",
         vdev_check,
         [](const ThesisReproduction& rep) {
           Source s(&rep);
           const Fig dd = s.get("7.4.1", "dyn. decoupled, vmax"), dc = s.get("7.4.1", "dyn. coupled, vmax");
           const Fig kd = s.get("7.4.1", "kin. decoupled, vmax"), kc = s.get("7.4.1", "kin. coupled, vmax");
           std::string w;
           for (const auto& [name, dec, cou] : {std::tuple{"kinematic", kd, kc}, std::tuple{"dynamic", dd, dc}}) {
             if (dec.vdev > cou.vdev) continue;
             w += std::string(w.empty() ? "" : " ") + "The " + name + " coupled MPC trails the speed reference by " +
                  number_text("%.2f", cou.vdev) + " m/s on average, the PI by " + number_text("%.2f", dec.vdev) + " m/s.";
           }
           const double exit = corner_exit(rep);
           w += " Out of the corner (s > " + number_text("%.1f", exit) + " m) the vmax reference steps back up to the "
                "straight-road speed;";
           for (const auto& [name, dec, cou] : {std::tuple{"kinematic", kd, kc}, std::tuple{"dynamic", dd, dc}})
             if (dec.result && cou.result)
               w += std::string(" ") + name + ": " + number_text("%.2f", speed_error_after(*cou.result, exit)) +
                    " m/s of the coupled mean accrue there, " + number_text("%.2f", speed_error_after(*dec.result, exit)) +
                    " m/s of the PI's;";
           w.back() = '.';
           return w + " The PI answers the step at once with its 1 m/s² limit, while the coupled MPC weighs the "
                      "speed error against its acceleration cost over a 0.25 s horizon and accelerates more "
                      "slowly. The thesis's Fig. 7.2.1 shows the kinematic pair only.";
         }});
    out.push_back(std::move(c));
  }

  // 8.3 Coupled vs decoupled.
  {
    Conclusion c{"8.3", "Coupled vs. decoupled control",
                 "with the kinematic model, coupled and decoupled control perform very similarly (coupled: about 1 cm "
                 "lower dz, 0.1° higher udev); with the dynamic model the coupled strategy performs worse than the "
                 "decoupled one with the same lateral tuning, and its Tsol is about 2 ms longer, above Ts = 10 ms.",
                 {}};
    auto kin = [](const Source& s) {
      return std::pair{s.get("7.1.3", "kinematic decoupled on dynamic plant"), s.get("7.2.2", "kinematic coupled")};
    };
    auto dyn = [](const Source& s) {
      return std::pair{s.get("7.1.5", "dynamic decoupled"), s.get("7.2.4", "dynamic coupled")};
    };
    c.criteria.push_back({"kinematic: zmax coupled within 25 % of decoupled (7.2.2 vs 7.1.3)",
                          [kin](const Source& s) -> Check {
                            const auto [d, k] = kin(s);
                            if (auto n = need(s, {{&d, "7.1.3"}, {&k, "7.2.2"}})) return *n;
                            return {std::fabs(k.zmax - d.zmax) <= 0.25 * d.zmax,
                                    "decoupled " + s.cm(d.zmax) + ", coupled " + s.cm(k.zmax)};
                          },
                          nullptr});
    c.criteria.push_back({"kinematic: dz coupled < decoupled",
                          [kin](const Source& s) -> Check {
                            const auto [d, k] = kin(s);
                            if (auto n = need(s, {{&d, "7.1.3"}, {&k, "7.2.2"}})) return *n;
                            return {k.dz < d.dz, "decoupled " + s.cm(d.dz) + ", coupled " + s.cm(k.dz)};
                          },
                          nullptr});
    c.criteria.push_back({"kinematic: udev coupled > decoupled",
                          [kin](const Source& s) -> Check {
                            const auto [d, k] = kin(s);
                            if (auto n = need(s, {{&d, "7.1.3"}, {&k, "7.2.2"}})) return *n;
                            return {k.udev > d.udev, "decoupled " + s.deg(d.udev) + ", coupled " + s.deg(k.udev)};
                          },
                          [kin](const ThesisReproduction& rep) {
                            Source s(&rep);
                            const auto [d, k] = kin(s);
                            std::string w = "the coupled kinematic MPC steers " + number_text("%.2f", d.udev - k.udev) +
                                            "° closer to its reference on average (" + s.deg(k.udev) + " vs " +
                                            s.deg(d.udev) + "), a difference of the size the thesis reports (0.1°) "
                                            "in the other direction.";
                            if (k.vdev < d.vdev)
                              w += " It brakes into the corner with the horizon's preview of the speed drop (mean "
                                   "|v - vref| " + number_text("%.2f", k.vdev) + " against the PI's " + number_text("%.2f", d.vdev) +
                                   " m/s), so it enters slower and needs less steering correction.";
                            return w;
                          }});
    c.criteria.push_back({"dynamic: dz and zmax coupled > decoupled (7.2.4 vs 7.1.5)",
                          [dyn](const Source& s) -> Check {
                            const auto [d, k] = dyn(s);
                            if (auto n = need(s, {{&d, "7.1.5"}, {&k, "7.2.4"}})) return *n;
                            return {k.dz > d.dz && k.zmax > d.zmax, "dz " + s.len(d.dz) + " → " + s.len(k.dz) +
                                                                        ", zmax " + s.len(d.zmax) + " → " +
                                                                        s.len(k.zmax) + " cm"};
                          },
                          nullptr});
    c.criteria.push_back({"dynamic: Tsol coupled > decoupled (ours: median)",
                          [dyn](const Source& s) -> Check {
                            const auto [d, k] = dyn(s);
                            if (!d.available || !k.available) return missing("7.1.5 or 7.2.4");
                            return {k.tsol_cmp_ms > d.tsol_cmp_ms,
                                    "decoupled " + s.time(d.tsol_cmp_ms) + ", coupled " + s.time(k.tsol_cmp_ms)};
                          },
                          nullptr});
    c.criteria.push_back({"dynamic: coupled Tsol above Ts = 10 ms (mean)",
                          [dyn](const Source& s) -> Check {
                            const auto [d, k] = dyn(s);
                            if (!k.available) return missing("7.2.4");
                            return {k.tsol_mean_ms > kTsMs, "coupled " + s.time(k.tsol_mean_ms)};
                          },
                          [dyn](const ThesisReproduction& rep) {
                            Source s(&rep);
                            const auto [d, k] = dyn(s);
                            return "the generated solver of the coupled dynamic MPC takes " + s.time(k.tsol_mean_ms) +
                                   " per step on this machine (p99 " +
                                   (k.result ? number_text("%.0f", k.result->indicators.tsol.p99_us) : std::string("?")) +
                                   " µs), far below Ts; the thesis's 10.7 ms were MATLAB + CVXGEN on a 2015 PC.";
                          }});
    out.push_back(std::move(c));
  }

  // 8.4 The conservative speed profile.
  {
    Conclusion c{"8.4", "The conservative speed profile",
                 "the new speed profile, which brakes before the corner and holds its speed through it, improves the "
                 "overall path following performance (Table 7.4.1), sometimes very drastically.",
                 {}};
    for (const char* strategy : {"kin. decoupled", "kin. coupled", "dyn. decoupled", "dyn. coupled"}) {
      const std::string old_label = std::string(strategy) + ", vmax", new_label = std::string(strategy) + ", new";
      c.criteria.push_back(
          {std::string(strategy) + ": dz and zmax lower with the new profile than with vmax",
           [old_label, new_label](const Source& s) -> Check {
             const Fig o = s.get("7.4.1", old_label), n = s.get("7.4.1", new_label);
             if (auto m = need(s, {{&o, "vmax"}, {&n, "new"}})) return *m;
             return {n.dz < o.dz && n.zmax < o.zmax,
                     "dz " + s.len(o.dz) + " → " + s.len(n.dz) + ", zmax " + s.len(o.zmax) + " → " + s.len(n.zmax) + " cm"};
           },
           [old_label, new_label](const ThesisReproduction& rep) {
             Source s(&rep);
             const Fig o = s.get("7.4.1", old_label), n = s.get("7.4.1", new_label);
             std::string w;
             if (n.dz >= o.dz)
               w += "dz rises by " + number_text("%.2f", n.dz - o.dz) + " cm (" + s.cm(o.dz) + " → " + s.cm(n.dz) + ")";
             if (n.zmax >= o.zmax)
               w += std::string(w.empty() ? "" : ", ") + "zmax rises by " + number_text("%.2f", n.zmax - o.zmax) + " cm";
             if (n.dz >= o.dz && std::fabs(n.dz - o.dz) < 0.1) w += ", less than a millimetre";
             if (n.zmax < o.zmax)
               w += " while zmax falls (" + s.cm(o.zmax) + " → " + s.cm(n.zmax) + ")";
             return w + ": on our corner every strategy already follows within a few centimetres with vmax, so "
                        "what the new profile removes (the braking at the corner entry) is small against the "
                        "deviations left inside the corner.";
           }});
    }
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

std::vector<ConclusionResult> evaluate_thesis_conclusions(const ThesisReproduction& rep) {
  const Source ours(&rep), thesis(nullptr);
  std::vector<ConclusionResult> results;
  for (const Conclusion& c : make_conclusions()) {
    ConclusionResult r;
    r.id = c.id;
    r.title = c.title;
    r.claim = c.claim;
    for (const Criterion& k : c.criteria) {
      CriterionResult cr;
      cr.text = k.text;
      const Check o = k.test(ours), t = k.test(thesis);
      cr.evaluated = o.holds.has_value();
      cr.holds = o.holds.value_or(false);
      cr.evidence = o.evidence;
      cr.thesis_evaluated = t.holds.has_value();
      cr.thesis_holds = t.holds.value_or(false);
      cr.thesis_evidence = t.evidence;
      if (cr.evaluated && !cr.holds && k.why_not) cr.why_not = k.why_not(rep);
      if (cr.evaluated) {
        ++r.evaluated;
        if (cr.holds) ++r.met;
      }
      r.criteria.push_back(std::move(cr));
    }
    r.verdict = r.evaluated == 0           ? Verdict::kNotEvaluated
                : r.met == r.evaluated     ? Verdict::kConfirmed
                : r.met == 0               ? Verdict::kNotConfirmed
                                           : Verdict::kPartlyConfirmed;
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace mpcgen::sim
