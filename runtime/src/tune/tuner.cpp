#include "mpcgen/sim/tune/tuner.h"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>

#include "mpcgen/sim/control/closed_loop.h"
#include "mpcgen/sim/report/number_text.h"
#include "mpcgen/sim/sweep/indexed_jobs.h"
#include "mpcgen/sim/sweep/sweep_job.h"
#include "mpcgen/sim/vehicle/plant.h"

namespace mpcgen::sim::tune {

ScenarioEvaluator::ScenarioEvaluator(const TuneSpec& spec, const VariantRegistry& registry, unsigned threads)
    : spec_(spec), registry_(registry), threads_(std::max(1u, threads)) {
  for (const sweep::SweepJob& job : spec.scenarios.jobs) {
    roads_.push_back(sweep::job_road(job.settings));
    vehicles_.push_back(sweep::job_vehicle(job.settings));
  }
}

Evaluation ScenarioEvaluator::evaluate(const std::vector<double>& weights) const {
  if (weights.size() != spec_.tuned.size()) throw std::invalid_argument("evaluate: wrong number of weights");
  std::vector<NamedWeight> all = spec_.fixed;
  for (std::size_t i = 0; i < weights.size(); ++i) all.push_back({spec_.tuned[i].name, weights[i]});
  const std::size_t n = spec_.scenarios.jobs.size();
  std::vector<Indicators> results(n);
  std::vector<std::string> errors(n);
  sweep::run_indexed_jobs(n, threads_, [&](std::size_t k) {
    try {
      const sweep::RunSettings& s = spec_.scenarios.jobs[k].settings;
      const VehicleParams& params = vehicles_[k];
      std::unique_ptr<Controller> controller = registry_.create(s.variant);
      std::unique_ptr<Plant> plant = make_plant(parse_plant_kind(s.plant), params);
      Scenario scenario = sweep::job_scenario(s, params);
      apply_weights(all, spec_.file, *controller, scenario.pi);
      results[k] = run_closed_loop(roads_[k], *plant, *controller, scenario, params).indicators;
    } catch (const std::exception& e) {
      errors[k] = "scenario " + std::to_string(k) + ": " + e.what();
    }
  });
  for (const std::string& e : errors)
    if (!e.empty()) throw std::runtime_error(e);

  Evaluation e;
  e.weights = weights;
  e.runs = static_cast<int>(n);
  double indicator_sum = 0.0;
  for (const Indicators& i : results) {  // job order: the sum does not depend on the scheduling
    e.failures += i.failure() ? 1 : 0;
    e.zmax_cm += i.zmax_cm / n;
    e.dz_cm += i.dz_cm / n;
    e.udev_deg += i.udev_deg / n;
    indicator_sum += spec_.objective.zmax * i.zmax_cm + spec_.objective.dz * i.dz_cm + spec_.objective.udev * i.udev_deg;
  }
  e.objective = spec_.objective.failure_penalty * e.failures + indicator_sum / n;
  if (!std::isfinite(e.objective)) e.objective = std::numeric_limits<double>::max();
  return e;
}

namespace {

// What NLopt's objective callback sees.
struct SearchState {
  const ScenarioEvaluator* evaluator;
  const std::function<void(const Evaluation&, const Evaluation&)>* on_evaluation;
  TuneResult* result;
  std::string phase;
  std::map<std::vector<double>, Evaluation> cache;  // NLopt may ask for a point twice (the start)
};

Evaluation record(SearchState& st, const std::vector<double>& weights) {
  auto it = st.cache.find(weights);
  Evaluation e = it != st.cache.end() ? it->second : st.evaluator->evaluate(weights);
  if (it == st.cache.end()) st.cache.emplace(weights, e);
  e.index = static_cast<int>(st.result->history.size());
  e.phase = st.phase;
  st.result->history.push_back(e);
  if (e.objective < st.result->history[st.result->best].objective) st.result->best = st.result->history.size() - 1;
  if (*st.on_evaluation) (*st.on_evaluation)(e, st.result->history[st.result->best]);
  return e;
}

double objective_callback(const std::vector<double>& log_weights, std::vector<double>& gradient, void* data) {
  (void)gradient;  // derivative-free algorithms only
  SearchState& st = *static_cast<SearchState*>(data);
  std::vector<double> weights(log_weights.size());
  for (std::size_t i = 0; i < weights.size(); ++i) weights[i] = std::pow(10.0, log_weights[i]);
  return record(st, weights).objective;
}

std::string result_text(nlopt::result r) {
  switch (r) {
    case nlopt::MAXEVAL_REACHED: return "evaluation budget used";
    case nlopt::XTOL_REACHED: return "converged (weights change by less than 1e-4 in log10)";
    case nlopt::FTOL_REACHED: return "converged (objective)";
    case nlopt::STOPVAL_REACHED: return "reached the stop value";
    case nlopt::SUCCESS: return "success";
    default: return "NLopt result " + std::to_string(static_cast<int>(r));
  }
}

}  // namespace

TuneResult run_tuning(const TuneSpec& spec, const VariantRegistry& registry, unsigned threads,
                      const std::function<void(const Evaluation&, const Evaluation&)>& on_evaluation) {
  const ScenarioEvaluator evaluator(spec, registry, threads);
  TuneResult result;
  SearchState st{&evaluator, &on_evaluation, &result, "start", {}};
  std::vector<double> start;
  for (const TunedWeight& w : spec.tuned) start.push_back(w.start);
  record(st, start);

  nlopt::srand(spec.seed);  // the randomised algorithms (CRS2, ISRES, ESCH, DIRECT_L_RAND)
  const std::size_t n = spec.tuned.size();
  std::vector<double> lower(n), upper(n);
  for (std::size_t i = 0; i < n; ++i) {
    lower[i] = std::log10(spec.tuned[i].lowest);
    upper[i] = std::log10(spec.tuned[i].highest);
  }
  for (const OptimiserPhase& phase : spec.phases) {
    st.phase = phase.algorithm;
    nlopt::opt opt(phase.algorithm.c_str(), static_cast<unsigned>(n));
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    opt.set_min_objective(objective_callback, &st);
    opt.set_maxeval(phase.evaluations);
    opt.set_xtol_abs(1e-4);
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i)
      x[i] = std::clamp(std::log10(result.history[result.best].weights[i]), lower[i], upper[i]);
    double value = 0.0;
    std::string note;
    try {
      note = result_text(opt.optimize(x, value));
    } catch (const nlopt::roundoff_limited&) {
      note = "stopped by round-off";
    } catch (const nlopt::forced_stop&) {
      throw;
    }
    result.notes.push_back(phase.algorithm + ": " + note);
  }
  return result;
}

std::string history_csv(const TuneSpec& spec, const TuneResult& result) {
  std::string out = "evaluation,phase";
  for (const TunedWeight& w : spec.tuned) out += "," + w.name;
  out += ",runs,failures,zmax_cm,dz_cm,udev_deg,objective,best_objective\n";
  double best = std::numeric_limits<double>::infinity();
  for (const Evaluation& e : result.history) {
    best = std::min(best, e.objective);
    out += std::to_string(e.index) + "," + e.phase;
    for (double w : e.weights) out += "," + number_text("%.9g", w);
    out += "," + std::to_string(e.runs) + "," + std::to_string(e.failures) + "," + number_text("%.6g", e.zmax_cm) + "," +
           number_text("%.6g", e.dz_cm) + "," + number_text("%.6g", e.udev_deg) + "," + number_text("%.9g", e.objective) +
           "," + number_text("%.9g", best) + "\n";
  }
  return out;
}

LinePlot history_plot(const TuneSpec& spec, const TuneResult& result) {
  LinePlot plot;
  plot.title = "mpcsim tune " + spec.name + ": " + spec.variant + " on " + std::to_string(spec.scenarios.jobs.size()) +
               " scenarios";
  plot.x_label = "evaluation";
  plot.y_label = "log10 objective";
  PlotSeries each{"objective", {}, {}, {70, 130, 180}, 1, 0};
  PlotSeries best{"best so far", {}, {}, {200, 40, 40}, 2, 0};
  double lowest = std::numeric_limits<double>::infinity();
  for (const Evaluation& e : result.history) {
    lowest = std::min(lowest, e.objective);
    const double floor = 1e-12;  // log10 of an objective of 0
    each.x.push_back(e.index);
    each.y.push_back(std::log10(std::max(e.objective, floor)));
    best.x.push_back(e.index);
    best.y.push_back(std::log10(std::max(lowest, floor)));
  }
  plot.series = {each, best};
  return plot;
}

WeightsFile tuned_weights(const TuneSpec& spec, const TuneResult& result) {
  WeightsFile out;
  out.variant = spec.variant;
  const Evaluation& best = result.history[result.best];
  for (std::size_t i = 0; i < spec.tuned.size(); ++i) out.weights.push_back({spec.tuned[i].name, best.weights[i]});
  for (const NamedWeight& w : spec.fixed) out.weights.push_back({w.name, w.value});
  return out;
}

}  // namespace mpcgen::sim::tune
