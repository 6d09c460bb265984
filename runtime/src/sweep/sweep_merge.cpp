#include "mpcgen/sim/sweep/sweep_merge.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "mpcgen/sim/report/number_text.h"
#include "mpcgen/sim/sweep/sweep_spec.h"
#include "job_lines.h"

namespace mpcgen::sim::sweep {

MergeError::MergeError(const std::string& file, std::size_t line, const std::string& what)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": error: " + what) {}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

namespace {

using Json = nlohmann::json;

using Line = JobLine;

// The fields merge reads, with the JSON type each must have.
void require_field(const Line& l, const char* name, bool (Json::*is_type)() const, const char* type) {
  const auto it = l.value.find(name);
  if (it == l.value.end()) throw MergeError(l.file, l.line, std::string("the line has no '") + name + "'");
  if (!((*it).*is_type)()) throw MergeError(l.file, l.line, std::string("'") + name + "' is not " + type);
}

Line parse_line(const std::string& file, std::size_t number, const std::string& text) {
  Line l{Json(), file, number, "", 0, 0};
  try {
    l.value = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw MergeError(file, number, std::string("not a JSON line of mpcsim sweep: ") + e.what());
  }
  if (!l.value.is_object()) throw MergeError(file, number, "not a JSON object (a line of mpcsim sweep is one)");
  require_field(l, "sweep", &Json::is_string, "a string");
  require_field(l, "job", &Json::is_number_unsigned, "a job number");
  require_field(l, "jobs", &Json::is_number_unsigned, "a job count");
  for (const char* flag : {"failure", "completed", "left_road"}) require_field(l, flag, &Json::is_boolean, "true or false");
  require_field(l, "steps", &Json::is_number_integer, "a step count");
  for (const char* number_field : {"zmax_cm", "dz_cm", "udev_deg", "tsol_median_us"})
    require_field(l, number_field, &Json::is_number, "a number");
  l.sweep = l.value["sweep"].get<std::string>();
  l.job = l.value["job"].get<std::size_t>();
  l.jobs = l.value["jobs"].get<std::size_t>();
  if (l.job >= l.jobs)
    throw MergeError(file, number, "job " + std::to_string(l.job) + " of a sweep of " + std::to_string(l.jobs) + " jobs");
  return l;
}

std::string where(const Line& l) { return l.file + ":" + std::to_string(l.line); }

// The run keys (then "sweep") whose values are not the same on every line.
std::vector<std::string> varying_keys(const std::vector<Line>& lines) {
  std::vector<std::string> keys;
  std::vector<std::string> candidates{"sweep"};
  for (const std::string& k : run_keys()) candidates.push_back(k);
  for (const std::string& k : candidates) {
    const auto first = lines.front().value.find(k);
    for (const Line& l : lines) {
      const auto it = l.value.find(k);
      if ((it == l.value.end()) != (first == lines.front().value.end()) ||
          (it != l.value.end() && *it != *first)) {
        keys.push_back(k);
        break;
      }
    }
  }
  return keys;
}

std::string median_text(const char* format, double v) { return std::isnan(v) ? "-" : number_text(format, v); }

}  // namespace

std::string value_text(const Json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number()) return number_text("%g", v.get<double>());
  return v.dump();
}

std::vector<JobLine> read_job_lines(const std::vector<LinesFile>& inputs, const std::string& purpose) {
  std::vector<JobLine> lines;
  for (const LinesFile& in : inputs) {
    std::istringstream text(in.text);
    std::string row;
    for (std::size_t number = 1; std::getline(text, row); ++number)
      if (row.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(parse_line(in.file, number, row));
  }
  if (lines.empty()) throw MergeError(inputs.empty() ? "mpcsim merge" : inputs.front().file, 0, "no job lines to " + purpose);
  std::stable_sort(lines.begin(), lines.end(), [](const JobLine& a, const JobLine& b) {
    return a.sweep != b.sweep ? a.sweep < b.sweep : a.job < b.job;
  });
  return lines;
}

MergedTable merge_lines(const std::vector<LinesFile>& inputs, const std::vector<std::string>& by, bool allow_missing) {
  const std::vector<Line> lines = read_job_lines(inputs, "merge");

  MergedTable table;
  table.lines = lines.size();
  // Every sweep complete, each job once, one job count per sweep.
  for (std::size_t i = 0; i < lines.size();) {
    std::size_t end = i;
    while (end < lines.size() && lines[end].sweep == lines[i].sweep) ++end;
    const std::size_t jobs = lines[i].jobs;
    std::vector<bool> seen(jobs, false);
    for (std::size_t k = i; k < end; ++k) {
      const Line& l = lines[k];
      if (l.jobs != jobs)
        throw MergeError(l.file, l.line, "sweep " + l.sweep + " has " + std::to_string(l.jobs) + " jobs here but " +
                                             std::to_string(jobs) + " at " + where(lines[i]));
      if (seen[l.job])
        throw MergeError(l.file, l.line, "job " + std::to_string(l.job) + " of sweep " + l.sweep + " is also at " +
                                             where(lines[k - 1]));
      seen[l.job] = true;
    }
    std::vector<std::size_t> missing;
    for (std::size_t j = 0; j < jobs; ++j)
      if (!seen[j]) missing.push_back(j);
    if (!missing.empty() && !allow_missing) {
      std::string list;
      for (std::size_t m = 0; m < missing.size() && m < 10; ++m) list += (m ? ", " : "") + std::to_string(missing[m]);
      if (missing.size() > 10) list += ", ...";
      throw MergeError(lines[i].file, 0,
                       "sweep " + lines[i].sweep + ": " + std::to_string(missing.size()) + " of " +
                           std::to_string(jobs) + " jobs wrote no line (jobs " + list +
                           "): rerun them, or merge with --allow-missing");
    }
    table.sweeps.push_back(lines[i].sweep + ": " + std::to_string(end - i) + " of " + std::to_string(jobs) + " jobs");
    table.missing_jobs_total.push_back(missing.size());
    i = end;
  }

  table.keys = by.empty() ? varying_keys(lines) : by;
  for (const std::string& k : table.keys)
    for (const Line& l : lines) {
      const auto it = l.value.find(k);
      if (it == l.value.end()) throw MergeError(l.file, l.line, "--by: the line has no field '" + k + "'");
      if (it->is_structured()) throw MergeError(l.file, l.line, "--by: '" + k + "' is not a single value");
    }

  std::map<std::vector<std::string>, std::size_t> row_of;
  struct Samples { std::vector<double> zmax, dz, udev, tsol; };
  std::vector<Samples> samples;
  for (const Line& l : lines) {
    std::vector<std::string> key;
    for (const std::string& k : table.keys) key.push_back(value_text(l.value[k]));
    auto [it, added] = row_of.emplace(key, table.rows.size());
    if (added) {
      table.rows.push_back(GroupRow{});
      table.rows.back().key_values = key;
      samples.emplace_back();
    }
    GroupRow& r = table.rows[it->second];
    const Json& v = l.value;
    ++r.runs;
    r.ok += v["failure"].get<bool>() ? 0 : 1;
    r.completed += v["completed"].get<bool>() ? 1 : 0;
    r.left_road += v["left_road"].get<bool>() ? 1 : 0;
    if (v["steps"].get<long>() > 0) {
      ++r.measured;
      Samples& s = samples[it->second];
      s.zmax.push_back(v["zmax_cm"].get<double>());
      s.dz.push_back(v["dz_cm"].get<double>());
      s.udev.push_back(v["udev_deg"].get<double>());
      s.tsol.push_back(v["tsol_median_us"].get<double>());
    }
  }
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    table.rows[r].zmax_cm = median(samples[r].zmax);
    table.rows[r].dz_cm = median(samples[r].dz);
    table.rows[r].udev_deg = median(samples[r].udev);
    table.rows[r].tsol_median_us = median(samples[r].tsol);
  }
  return table;
}

std::string merged_markdown(const MergedTable& t, const std::string& command) {
  std::ostringstream md;
  md << "# Sweep results\n\n";
  if (!command.empty()) md << "Produced by `" << command << "` from " << t.lines << " job lines";
  else md << t.lines << " job lines";
  md << " (";
  for (std::size_t i = 0; i < t.sweeps.size(); ++i) md << (i ? "; " : "") << t.sweeps[i];
  md << "). *ok*: completed without leaving the road and ended on the centre line; the medians are over the runs "
        "that made at least one control step; solve time is each run's median controller step.\n\n|";
  for (const std::string& k : t.keys) md << " " << k << " |";
  md << " runs | ok | completed | left road | zmax median [cm] | dz median [cm] | udev median [deg] | solve median [us] |\n|";
  for (std::size_t i = 0; i < t.keys.size(); ++i) md << " --- |";
  md << " ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  for (const GroupRow& r : t.rows) {
    md << "|";
    for (const std::string& v : r.key_values) md << " " << v << " |";
    md << " " << r.runs << " | " << r.ok << " | " << r.completed << " | " << r.left_road << " | "
       << median_text("%.2f", r.zmax_cm) << " | " << median_text("%.2f", r.dz_cm) << " | "
       << median_text("%.3f", r.udev_deg) << " | " << median_text("%.1f", r.tsol_median_us) << " |\n";
  }
  return md.str();
}

std::string merged_csv(const MergedTable& t) {
  auto field = [](const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  auto number = [](double v) { return std::isnan(v) ? std::string() : number_text("%.6g", v); };
  std::ostringstream csv;
  for (const std::string& k : t.keys) csv << field(k) << ",";
  csv << "runs,ok,completed,left_road,measured,zmax_cm_median,dz_cm_median,udev_deg_median,tsol_median_us_median\n";
  for (const GroupRow& r : t.rows) {
    for (const std::string& v : r.key_values) csv << field(v) << ",";
    csv << r.runs << "," << r.ok << "," << r.completed << "," << r.left_road << "," << r.measured << ","
        << number(r.zmax_cm) << "," << number(r.dz_cm) << "," << number(r.udev_deg) << "," << number(r.tsol_median_us)
        << "\n";
  }
  return csv.str();
}

}  // namespace mpcgen::sim::sweep
