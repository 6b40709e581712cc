#include "mrta/app/study_manifest.hpp"

#include "mrta/app/run_manifest.hpp"
#include "mrta/core/error.hpp"
#include "mrta/io/json_document.hpp"
#include "mrta/io/json_writer.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace mrta::app {

namespace fs = std::filesystem;

std::string cell_folder(const StudyCell& cell) {
  fs::path p = "cells";
  if (cell.values.empty()) return (p / cell.name).string();
  for (const auto& [axis, value] : cell.values) p /= axis + "=" + value;
  return p.string();
}

std::string manifest_json(const StudyDef& study, const std::vector<LoadedCell>& cells, bool timing) {
  std::ostringstream out;
  io::JsonWriter j(out, 2);
  j.begin_object().key("format").value(1).key("study").value(study.name).key("source").value(study.source);
  j.key("timing").value(timing).key("cells").begin_array();
  for (const LoadedCell& c : cells) {
    const ScenarioDef& d = c.scenario.def;
    j.begin_object().key("name").value(c.cell->name).key("values").begin_object();
    for (const auto& [axis, value] : c.cell->values) j.key(axis).value(value);
    j.end_object().key("scenario").value(c.cell->scenario).key("set").begin_array();
    for (const std::string& s : c.cell->sets) j.value(s);
    j.end_array().key("runs").value(c.runs);
    write_scenario_fields(j, d);
    j.key("folder").value(cell_folder(*c.cell)).end_object();
  }
  j.end_array().end_object();
  out << "\n";
  return out.str();
}

std::string read_manifest_text(const std::string& dir) {
  const std::string path = (fs::path(dir) / "study.json").string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "missing: not a study folder");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> read_manifest_cells(const std::string& dir) {
  const std::string path = (fs::path(dir) / "study.json").string();
  const std::string text = read_manifest_text(dir);
  // A study of 100 000 cells writes a manifest of about 40 MB: the JSON reader takes it in
  // about a second, where a YAML parser took 9 s and 1.6 GB.
  const io::JsonDocument doc = io::JsonDocument::parse(text, path);
  const io::JsonValue root = doc.root();
  auto malformed = [&](const io::JsonValue& at, const std::string& what) {
    throw InputError(path, at.line(), at.column(), "malformed manifest: " + what);
  };
  const auto cells = root.find("cells");
  if (!cells) malformed(root, "no 'cells' list");
  if (!cells->is_array()) malformed(*cells, "'cells' must be a list, got " + cells->describe());
  std::vector<std::string> names;
  names.reserve(cells->size());
  for (std::size_t i = 0; i < cells->size(); ++i) {
    const io::JsonValue cell = cells->item(i);
    const auto name = cell.find("name");
    if (!name) malformed(cell, "cells[" + std::to_string(i) + "] has no 'name'");
    if (name->kind() != io::JsonValue::Kind::String)
      malformed(*name, "cells[" + std::to_string(i) + "].name must be a string, got " + name->describe());
    names.emplace_back(name->text());
  }
  if (names.empty()) malformed(*cells, "no cells");
  return names;
}

}  // namespace mrta::app
