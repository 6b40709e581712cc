#include "mrta/app/compare.hpp"

#include "mrta/app/commands.hpp"
#include "mrta/core/error.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace mrta::app {

namespace {

// Which way runs.csv's own metrics improve; any other column needs --better.
const std::map<std::string, Better>& known_directions() {
  static const std::map<std::string, Better> table = {
      {"tasks_completed", Better::kHigher}, {"cache_hits", Better::kHigher},        {"makespan_steps", Better::kLower},
      {"steps_simulated", Better::kLower},  {"distance_travelled", Better::kLower}, {"bid_ms", Better::kLower},
      {"solve_ms", Better::kLower},         {"tasks_unreachable", Better::kLower},  {"planner_calls", Better::kLower},
      {"solver_fallbacks", Better::kLower}, {"liveness_rounds", Better::kLower},    {"replans", Better::kLower},
  };
  return table;
}

// A variant's value of a group or label column: "folder", a cell axis or a describing column.
std::string value_of(const CompareVariant& v, const std::string& column) {
  return column == "folder" ? v.folder : v.describes(column);
}

bool has_column(const CompareVariant& v, const std::string& column) {
  if (column == "folder") return true;
  return std::any_of(v.describe.begin(), v.describe.end(), [&](const auto& kv) { return kv.first == column; });
}

// Default groups: scenario and map, each when some folder holds more than one value of it.
std::vector<std::string> default_by(const std::vector<CompareVariant>& variants) {
  std::vector<std::string> by;
  for (const char* column : {"scenario", "map"}) {
    std::map<std::string, std::set<std::string>> per_folder;
    for (const CompareVariant& v : variants) per_folder[v.folder].insert(value_of(v, column));
    if (std::any_of(per_folder.begin(), per_folder.end(), [](const auto& f) { return f.second.size() > 1; }))
      by.emplace_back(column);
  }
  return by;
}

// The fewest columns that tell the variants apart: in the order cell axes, method, depth,
// scenario, map, folder, a column is kept when it separates variants the kept ones do not.
std::vector<std::string> label_columns(const std::vector<const CompareVariant*>& members) {
  std::vector<std::string> columns;
  for (const CompareVariant* v : members)
    for (const auto& kv : v->describe)
      if (std::find(columns.begin(), columns.end(), kv.first) == columns.end()) columns.push_back(kv.first);
  columns.emplace_back("folder");
  std::vector<std::string> kept;
  std::size_t distinct = 1;
  for (const std::string& c : columns) {
    std::set<std::vector<std::string>> seen;
    for (const CompareVariant* v : members) {
      std::vector<std::string> values;
      values.reserve(kept.size() + 1);
      for (const std::string& k : kept) values.push_back(value_of(*v, k));
      values.push_back(value_of(*v, c));
      seen.insert(values);
    }
    if (seen.size() > distinct) {
      kept.push_back(c);
      distinct = seen.size();
    }
  }
  return kept;
}

// A value as labels show it: a folder by its last name, an empty value as "-".
std::string shown(const CompareVariant& v, const std::string& column) {
  if (column == "folder") {
    const std::filesystem::path p = std::filesystem::path(v.folder).lexically_normal();
    const std::string name = (p.has_filename() ? p : p.parent_path()).filename().string();
    return name.empty() ? v.folder : name;
  }
  const std::string value = value_of(v, column);
  return value.empty() ? "-" : value;
}

// "6" when one column tells the variants apart, "depth=6, solver=NAME" when several do.
std::string label(const CompareVariant& v, const std::vector<std::string>& columns) {
  if (columns.size() == 1) return shown(v, columns.front());
  std::string out;
  for (const std::string& c : columns) out += (out.empty() ? "" : ", ") + c + "=" + shown(v, c);
  return out.empty() ? shown(v, "folder") : out;
}

// The metric of one row: nullopt for an empty field; a non-number is an InputError.
std::optional<double> metric_value(const CompareVariant& v, const CompareRow& row, int column) {
  const std::string& f = row.fields[static_cast<std::size_t>(column)];
  if (f.empty()) return std::nullopt;
  double x = 0;
  const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), x);
  if (ec != std::errc() || end != f.data() + f.size() || !std::isfinite(x))
    throw InputError(v.path, row.line, 0,
                     "column " + v.header[static_cast<std::size_t>(column)] + ": not a number: '" + f + "'");
  return x;
}

int metric_column(const CompareVariant& v, const std::string& metric) {
  const int column = v.column(metric);
  if (column < 0) {
    std::string list;
    for (const std::string& h : v.header) list += (list.empty() ? "" : ", ") + h;
    throw InputError(v.path, 1, 0, "no column '" + metric + "' (--metric); the columns are " + list);
  }
  return column;
}

// makespan_steps when every run of the group has one, else tasks_completed.
std::string default_metric(const std::vector<const CompareVariant*>& members) {
  for (const CompareVariant* v : members) {
    const int column = metric_column(*v, "makespan_steps");
    for (const CompareRow& row : v->rows)
      if (row.fields[static_cast<std::size_t>(column)].empty()) return "tasks_completed";
  }
  return "makespan_steps";
}

Better direction(const std::string& metric, const std::string& better) {
  if (better == "lower") return Better::kLower;
  if (better == "higher") return Better::kHigher;
  if (!better.empty()) throw InputError("--better", "must be lower or higher, got '" + better + "'");
  const auto it = known_directions().find(metric);
  if (it == known_directions().end())
    throw InputError("--metric",
                     "which way '" + metric + "' improves is not known: add --better lower or --better higher");
  return it->second;
}

CompareRowResult compare_pair(const CompareVariant& ref, const CompareVariant& v, const std::string& metric,
                              Better better) {
  const int ref_column = metric_column(ref, metric);
  const int column = metric_column(v, metric);
  std::map<std::uint64_t, const CompareRow*> by_seed;
  for (const CompareRow& row : ref.rows) by_seed.emplace(row.seed, &row);
  CompareRowResult r;
  r.variant = &v;
  std::vector<double> a;
  std::vector<double> b;
  std::size_t shared = 0;
  for (const CompareRow& row : v.rows) {
    const auto it = by_seed.find(row.seed);
    if (it == by_seed.end()) continue;
    ++shared;
    const std::optional<double> x = metric_value(ref, *it->second, ref_column);
    const std::optional<double> y = metric_value(v, row, column);
    if (!x || !y) {
      ++r.missing;
      continue;
    }
    a.push_back(*x);
    b.push_back(*y);
  }
  if (shared == 0)
    throw InputError(v.path, (v.cell.empty() ? std::string() : "cell " + v.cell + ": ") + "no seed in common with " +
                                 ref.path + (ref.cell.empty() ? std::string() : " cell " + ref.cell) +
                                 ", the reference: no runs to pair (were they made with other seeds?)");
  r.unpaired = ref.rows.size() + v.rows.size() - 2 * shared;
  r.stats = compare_paired(a, b, better);
  return r;
}

std::string number(double x) {
  if (std::isnan(x)) return "-";
  char buf[64];
  const double a = std::fabs(x);
  std::snprintf(buf, sizeof buf, a >= 100 ? "%.1f" : a >= 1 ? "%.2f" : "%.3g", x);
  std::string s(buf);
  if (s.front() == '-' && std::strtod(s.c_str(), nullptr) == 0) s.erase(0, 1);
  return s;
}

std::string pad(const std::string& s, std::size_t width, bool right) {
  if (s.size() >= width) return s;
  return right ? std::string(width - s.size(), ' ') + s : s + std::string(width - s.size(), ' ');
}

// Rows of cells as aligned text: the first column left-aligned, the others right-aligned.
std::string aligned(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width;
  for (const auto& row : rows)
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (width.size() <= i) width.push_back(0);
      width[i] = std::max(width[i], row[i].size());
    }
  std::string out;
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t i = 0; i < row.size(); ++i) line += (i ? "  " : "") + pad(row[i], width[i], i > 0);
    out += line + "\n";
  }
  return out;
}

}  // namespace

CLI::App* add_compare(CLI::App& app, CompareArgs& a) {
  auto* c = app.add_subcommand("compare", "Paired comparison of result folders on the runs that share a seed");
  c->add_option("dirs", a.dirs, "Output folders of mrtasim run or study (a study folder: one variant per cell)")
      ->required();
  c->add_option("--metric", a.metric,
                "runs.csv column (default: makespan_steps, or tasks_completed where a run has no makespan)");
  c->add_option("--better", a.better, "lower | higher: which way the metric improves (default: known for runs.csv)");
  c->add_option("--by", a.by,
                "Compare within groups of these columns or study axes (default: scenario, map where a folder "
                "holds several)");
  return c;
}

std::vector<CompareGroup> compare_variants(const std::vector<CompareVariant>& variants, const CompareArgs& args,
                                           std::vector<std::string>& notes) {
  const std::vector<std::string> by = args.by.empty() ? default_by(variants) : args.by;
  for (const std::string& column : by)
    for (const CompareVariant& v : variants)
      if (!has_column(v, column))
        throw InputError("--by", "'" + column + "' is neither a study axis nor a column of " + v.path +
                                     " (use folder, scenario, map, method, depth or an axis)");
  std::vector<std::vector<std::pair<std::string, std::string>>> keys;
  std::vector<std::vector<const CompareVariant*>> members;
  for (const CompareVariant& v : variants) {
    std::vector<std::pair<std::string, std::string>> key;
    key.reserve(by.size());
    for (const std::string& column : by) key.emplace_back(column, value_of(v, column));
    const auto it = std::find(keys.begin(), keys.end(), key);
    if (it == keys.end()) {
      keys.push_back(key);
      members.push_back({&v});
    } else {
      members[static_cast<std::size_t>(it - keys.begin())].push_back(&v);
    }
  }
  std::vector<CompareGroup> groups;
  for (std::size_t g = 0; g < keys.size(); ++g) {
    std::string key_text;
    for (const auto& [column, value] : keys[g]) key_text += (key_text.empty() ? "" : " ") + column + "=" + value;
    if (members[g].size() < 2) {
      notes.push_back("group " + (key_text.empty() ? std::string("of all runs") : key_text) +
                      " has one variant only: nothing to compare it with");
      continue;
    }
    CompareGroup group;
    group.key = keys[g];
    group.label_columns = label_columns(members[g]);
    group.metric = args.metric.empty() ? default_metric(members[g]) : args.metric;
    for (const CompareVariant* v : members[g]) metric_column(*v, group.metric);  // every folder has it
    group.better = direction(group.metric, args.better);
    group.reference = members[g].front();
    for (std::size_t i = 1; i < members[g].size(); ++i)
      group.rows.push_back(compare_pair(*group.reference, *members[g][i], group.metric, group.better));
    groups.push_back(std::move(group));
  }
  if (groups.empty())
    throw InputError(variants.front().path,
                     "nothing to compare: give two or more result folders, or a study "
                     "folder with two or more cells in a group");
  return groups;
}

std::string compare_table(const std::vector<CompareGroup>& groups) {
  std::ostringstream out;
  out << "Paired on shared seeds; difference = variant - reference; 95% CI: percentile bootstrap of the mean "
         "difference ("
      << kBootstrapResamples << " resamples, mt19937_64 seed " << kBootstrapSeed << ").\n";
  for (const CompareGroup& g : groups) {
    std::string key;
    for (const auto& [column, value] : g.key) key += (key.empty() ? "" : " ") + column + "=" + value;
    out << "\n";
    if (!key.empty()) out << "group: " << key << "\n";
    out << "metric: " << g.metric << " (" << (g.better == Better::kLower ? "lower" : "higher")
        << " is better; wins = runs in which the variant is better)\n"
        << "reference: " << label(*g.reference, g.label_columns) << " (" << g.reference->rows.size() << " runs)\n";
    std::vector<std::vector<std::string>> rows{
        {"variant", "pairs", "ref mean", "mean", "difference", "diff %", "95% CI", "wins", "ties", "losses"}};
    for (const CompareRowResult& r : g.rows) {
      const PairedComparison& s = r.stats;
      rows.push_back({label(*r.variant, g.label_columns), std::to_string(s.n), number(s.reference_mean),
                      number(s.variant_mean), number(s.mean_difference), number(s.relative_difference),
                      s.n ? "[" + number(s.ci_low) + ", " + number(s.ci_high) + "]" : "-", std::to_string(s.wins),
                      std::to_string(s.ties), std::to_string(s.losses)});
    }
    out << aligned(rows);
  }
  return out.str();
}

int compare_command(const CompareArgs& args) {
  std::vector<CompareVariant> variants;
  for (const std::string& dir : args.dirs)
    for (CompareVariant& v : read_compare_folder(dir)) variants.push_back(std::move(v));
  std::vector<std::string> notes;
  const std::vector<CompareGroup> groups = compare_variants(variants, args, notes);
  for (const CompareGroup& g : groups)
    for (const CompareRowResult& r : g.rows) {
      const std::string who = label(*r.variant, g.label_columns);
      if (r.unpaired)
        notes.push_back(who + ": " + std::to_string(r.unpaired) + " run(s) without a partner seed left out");
      if (r.missing)
        notes.push_back(who + ": " + std::to_string(r.missing) + " pair(s) with an empty " + g.metric + " left out");
    }
  std::cout << compare_table(groups);
  for (const std::string& n : notes) std::cerr << "note: " << n << "\n";
  return kExitOk;
}

}  // namespace mrta::app
