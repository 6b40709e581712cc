#include "mrta/app/run_summary.hpp"

#include "mrta/app/study_tables.hpp"
#include "mrta/core/error.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace mrta::app {

namespace {

struct Columns {
  std::size_t group = 0, makespan = 0, completed = 0, aborted = 0, rounds = 0, bid_ms = 0, solve_ms = 0;
};

std::size_t column(const std::vector<std::string>& names, const std::string& name, const std::string& path) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw InputError(path, 1, 1, "has no `" + name + "` column");
  return static_cast<std::size_t>(it - names.begin());
}

double number(const std::vector<std::string>& fields, std::size_t at, const std::string& path, int line) {
  double v = 0;
  const std::string& f = at < fields.size() ? fields[at] : std::string();
  const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec != std::errc() || end != f.data() + f.size() || f.empty())
    throw InputError(path, line, 1, "not a number in column " + std::to_string(at + 1) + ": '" + f + "'");
  return v;
}

struct Group {
  std::vector<double> makespans, completions;
  std::size_t runs = 0, aborted = 0;
  bool all_finished = true;
  double rounds = 0, ms = 0;
};

double mean_of(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / static_cast<double>(v.size());
}

double sd_of(const std::vector<double>& v, double mean) {
  if (v.size() < 2) return 0;
  double s = 0;
  for (double x : v) s += (x - mean) * (x - mean);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

std::vector<SummaryRow> summarise_runs(const std::string& csv_text, const std::string& group, const std::string& path) {
  std::istringstream in(csv_text);
  std::string line;
  if (!std::getline(in, line)) return {};
  const std::vector<std::string> names = split_csv_line(line);
  const Columns c{
      column(names, group, path),     column(names, "makespan_steps", path), column(names, "tasks_completed", path),
      column(names, "aborted", path), column(names, "rounds", path),         column(names, "bid_ms", path),
      column(names, "solve_ms", path)};
  std::vector<std::string> order;
  std::map<std::string, Group> groups;
  for (int number_of_line = 2; std::getline(in, line); ++number_of_line) {
    if (line.empty()) continue;
    const std::vector<std::string> f = split_csv_line(line);
    const std::string key = c.group < f.size() ? f[c.group] : std::string();
    auto [it, added] = groups.try_emplace(key);
    if (added) order.push_back(key);
    Group& g = it->second;
    ++g.runs;
    const bool aborted = c.aborted < f.size() && f[c.aborted] == "true";
    g.aborted += aborted ? 1 : 0;
    const bool finished = !aborted && c.makespan < f.size() && !f[c.makespan].empty();
    g.all_finished = g.all_finished && finished;
    if (finished) g.makespans.push_back(number(f, c.makespan, path, number_of_line));
    g.completions.push_back(number(f, c.completed, path, number_of_line));
    // bid_ms and solve_ms are the run's means per round: weighted by its rounds, so that the
    // group's figure is a mean over all its rounds.
    const double run_rounds = number(f, c.rounds, path, number_of_line);
    g.rounds += run_rounds;
    g.ms += run_rounds * (number(f, c.bid_ms, path, number_of_line) + number(f, c.solve_ms, path, number_of_line));
  }
  std::vector<SummaryRow> rows;
  for (const std::string& key : order) {
    const Group& g = groups.at(key);
    SummaryRow r;
    r.name = key;
    r.runs = g.runs;
    r.aborted = g.aborted;
    r.makespan = g.all_finished;
    const std::vector<double>& metric = g.all_finished ? g.makespans : g.completions;
    r.mean = mean_of(metric);
    r.sd = sd_of(metric, r.mean);
    r.median = median_of(metric);
    r.ms_per_round = g.rounds > 0 ? g.ms / g.rounds : 0;
    rows.push_back(r);
  }
  return rows;
}

std::string summary_table(const std::vector<SummaryRow>& rows, const std::string& group_title, bool timing) {
  std::vector<std::vector<std::string>> cells = {{group_title, "runs", "metric", "mean", "sd", "median", "ms/round"}};
  for (const SummaryRow& r : rows)
    cells.push_back({r.name, std::to_string(r.runs),
                     r.makespan ? "makespan" : "completed (" + std::to_string(r.aborted) + " aborted)",
                     fixed(r.mean, 1), fixed(r.sd, 1), fixed(r.median, 1), timing ? fixed(r.ms_per_round, 3) : "-"});
  std::vector<std::size_t> width(cells.front().size(), 0);
  for (const auto& row : cells)
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  std::string out;
  for (const auto& row : cells) {
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) {
      const std::string pad(width[i] - row[i].size(), ' ');
      const bool words = i == 0 || i == 2;  // names and the metric left, numbers right
      line += (i == 0 ? "" : "  ") + (words ? row[i] + pad : pad + row[i]);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += "  " + line + "\n";
  }
  return out;
}

}  // namespace mrta::app
