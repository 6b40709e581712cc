#include "mrta/app/plugins_listing.hpp"

#include "mrta/allocation/methods.hpp"
#include "mrta/allocation/winner_solver.hpp"
#include "mrta/io/text_format.hpp"
#include "mrta/planning/planners.hpp"

#include <algorithm>
#include <iostream>
#include <sstream>

namespace mrta::app {

namespace {

std::string type_name(const ParamSpec& p) {
  switch (p.type) {
    case ParamType::Integer:
      return "integer";
    case ParamType::Real:
      return "real";
    case ParamType::Boolean:
      return "true | false";
    case ParamType::Choice: {
      std::string s;
      for (const std::string& c : p.choices) s += (s.empty() ? "" : " | ") + c;
      return s.empty() ? "name" : s;
    }
  }
  return "";
}

std::string range(const ParamSpec& p) {
  if (p.type != ParamType::Integer && p.type != ParamType::Real) return "";
  const auto num = [&](double v) { return v >= 1e300 ? std::string("inf") : io::format_number(v); };
  return "[" + num(p.lo) + ", " + num(p.hi) + "]";
}

// " (default)" for the registry's default entry, " (fallback)" for `fallback` (if any).
template <class Factory>
std::string role(const Registry<Factory>& r, const std::string& name, const std::string& fallback) {
  std::string out;
  if (name == r.default_name()) out += " (default)";
  if (name == fallback) out += " (fallback)";
  return out;
}

template <class Factory>
void list_text(std::ostream& out, const Registry<Factory>& r, const std::string& title,
               const std::string& fallback = {}) {
  out << title << ":\n";
  for (const auto& e : r.entries()) {
    out << "  " << e.name << "  " << e.description << role(r, e.name, fallback) << "\n";
    for (const ParamSpec& p : e.params) {
      out << "      " << p.key << " = " << p.fallback << "  (" << type_name(p);
      if (!range(p).empty()) out << " in " << range(p);
      out << ")  " << p.doc << "\n";
    }
    for (const ColumnSpec& c : e.columns)
      out << "      column " << c.name << (c.scope == FigureScope::Round ? " (per round)" : " (per agent)") << "  "
          << c.doc << "\n";
  }
}

// Text for a Markdown table cell: a `|` in it (an enum's choices) would end the cell.
std::string md_cell(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '|') out += '\\';
    out += ch;
  }
  return out;
}

// The entries' table, then (for a non-empty `noun`) their parameters' and columns' tables,
// each only when some entry has one.
template <class Factory>
void list_markdown(std::ostream& out, const Registry<Factory>& r, const std::string& title, const std::string& noun,
                   const std::string& fallback = {}) {
  out << "| " << title << " | what it is |\n|---|---|\n";
  for (const auto& e : r.entries())
    out << "| `" << e.name << "` | " << md_cell(e.description) << role(r, e.name, fallback) << " |\n";
  if (noun.empty()) return;
  const auto any = [&](auto has) { return std::any_of(r.entries().begin(), r.entries().end(), has); };
  if (any([](const auto& e) { return !e.params.empty(); })) {
    out << "\n| " << noun << " | key | type | default | range | meaning |\n|---|---|---|---|---|---|\n";
    for (const auto& e : r.entries())
      for (const ParamSpec& p : e.params)
        out << "| `" << e.name << "` | `" << p.key << "` | " << md_cell(type_name(p)) << " | `" << p.fallback << "` | "
            << md_cell(range(p)) << " | " << md_cell(p.doc) << " |\n";
  }
  if (!any([](const auto& e) { return !e.columns.empty(); })) return;
  out << "\n| " << noun << " | rounds.csv column | per | meaning |\n|---|---|---|---|\n";
  for (const auto& e : r.entries())
    for (const ColumnSpec& c : e.columns)
      out << "| `" << e.name << "` | `" << c.name << "` | " << (c.scope == FigureScope::Round ? "round" : "agent")
          << " | " << md_cell(c.doc) << " |\n";
}

}  // namespace

std::string plugins_listing(bool markdown) {
  std::ostringstream out;
  if (markdown) {
    list_markdown(out, allocation::methods(), "`auction.method`", "method");
    out << "\n";
    list_markdown(out, allocation::solvers(), "`auction.solver`", "", allocation::fallback_solver());
    out << "\n";
    list_markdown(out, planning::planners(), "`auction.planner`", "planner");
  } else {
    list_text(out, allocation::methods(), "allocation methods (auction.method)");
    list_text(out, allocation::solvers(), "winner solvers (auction.solver)", allocation::fallback_solver());
    list_text(out, planning::planners(), "planners (auction.planner)");
  }
  return out.str();
}

int methods_command(bool markdown) {
  std::cout << plugins_listing(markdown);
  return 0;
}

}  // namespace mrta::app
