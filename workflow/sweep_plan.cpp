#include "workflow/sweep_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <toml++/toml.h>

#include "common/atomic_file.hpp"
#include "common/binary_io.hpp"
#include "common/error.hpp"

namespace rootdem::workflow {

namespace fs = std::filesystem;

namespace {

std::string where(const fs::path& file, const toml::node& n) {
  return file.string() + ":" + std::to_string(n.source().begin.line);
}

// A TOML literal for one value, as `--set` takes it.
std::string literal(const toml::node& n, const fs::path& file) {
  if (n.is_string()) return "\"" + *n.value<std::string>() + "\"";
  if (n.is_boolean()) return *n.value<bool>() ? "true" : "false";
  if (n.is_integer()) return std::to_string(*n.value<std::int64_t>());
  if (n.is_floating_point()) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", *n.value<double>());
    std::string s = buf;
    if (s.find_first_of(".eE") == std::string::npos) s += ".0";
    return s;
  }
  if (n.is_array()) {
    std::string s = "[";
    const auto& a = *n.as_array();
    for (std::size_t k = 0; k < a.size(); ++k) s += (k ? ", " : "") + literal(*a.get(k), file);
    return s + "]";
  }
  throw InputError(where(file, n) + ": sweep value must be a number, string, boolean or array");
}

std::vector<std::string> values_of(const std::string& key, const toml::node& n, const fs::path& file) {
  std::vector<std::string> out;
  if (const auto* arr = n.as_array()) {
    if (arr->empty()) throw InputError(where(file, n) + ": [parameters] \"" + key + "\" has no values");
    for (const auto& e : *arr) out.push_back(literal(e, file));
    return out;
  }
  if (const auto* t = n.as_table()) {
    for (const auto& [k, v] : *t)
      if (k != "start" && k != "stop" && k != "count" && k != "step")
        throw InputError(where(file, v) + ": unknown key '" + std::string(k.str()) + "' in range of \"" + key +
                         "\", allowed start, stop, count or step");
    const auto start = t->get("start") ? t->get("start")->value<double>() : std::nullopt;
    const auto stop = t->get("stop") ? t->get("stop")->value<double>() : std::nullopt;
    if (!start || !stop) throw InputError(where(file, n) + ": range of \"" + key + "\" needs start and stop");
    std::size_t count = 0;
    if (const auto* c = t->get("count")) {
      const auto v = c->value<std::int64_t>();
      if (!v || *v < 1 || *v > 10000) throw InputError(where(file, *c) + ": count out of range, allowed 1–10000");
      count = static_cast<std::size_t>(*v);
    } else if (const auto* st = t->get("step")) {
      const auto v = st->value<double>();
      if (!v || !(*v > 0)) throw InputError(where(file, *st) + ": step must be > 0");
      count = static_cast<std::size_t>(std::floor((*stop - *start) / *v + 1e-9)) + 1;
      if (count > 10000) throw InputError(where(file, *st) + ": range has more than 10000 values");
    } else {
      throw InputError(where(file, n) + ": range of \"" + key + "\" needs count or step");
    }
    for (std::size_t k = 0; k < count; ++k) {
      const double v = count == 1 ? *start : *start + (*stop - *start) * double(k) / double(count - 1);
      toml::value<double> node(v);
      out.push_back(literal(node, file));
    }
    return out;
  }
  return {literal(n, file)};
}

std::string run_id(std::uint64_t seed, const std::vector<SceneOverride>& params) {
  std::string text;
  for (const auto& p : params) text += p.key + "=" + p.value + ";";
  char id[40];
  std::snprintf(id, sizeof id, "s%llu-%08llx", static_cast<unsigned long long>(seed),
                static_cast<unsigned long long>(fnv1a64(text.data(), text.size()) & 0xffffffffull));
  return id;
}

// The node of one TOML literal ("0.5", "[0.0, 0.03]", "\"text\"") added to `table` under `key`.
void insert_literal(toml::table& table, const std::string& key, const std::string& literal) {
  toml::table parsed;
  try {
    parsed = toml::parse("value = " + literal);
  } catch (const toml::parse_error& e) {
    throw InputError("override " + key + " = " + literal + ": not a TOML value (" + std::string(e.description()) + ")");
  }
  parsed["value"].node()->visit([&](const auto& node) { table.insert_or_assign(key, node); });
}

}  // namespace

std::vector<SceneOverride> SweepPlan::assignments(const SweepRun& run) const {
  std::vector<SceneOverride> all = overrides;
  all.insert(all.end(), run.parameters.begin(), run.parameters.end());
  all.push_back({"scene.seed", std::to_string(run.seed)});
  return all;
}

SweepPlan load_sweep(const fs::path& path) {
  toml::table root;
  try {
    root = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    throw InputError(path.string() + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  SweepPlan plan;
  plan.file = path;
  for (const auto& [k, v] : root)
    if (k != "sweep" && k != "parameters" && k != "overrides")
      throw InputError(where(path, v) + ": unknown key '" + std::string(k.str()) + "' (allowed [sweep], [parameters], [overrides])");
  const toml::table* sweep = root["sweep"].as_table();
  if (!sweep) throw InputError(path.string() + ": missing [sweep] table");
  for (const auto& [k, v] : *sweep)
    if (k != "scene" && k != "seeds" && k != "name")
      throw InputError(where(path, v) + ": unknown key '" + std::string(k.str()) + "' in [sweep] (allowed scene, seeds, name)");
  const auto scene = (*sweep)["scene"].value<std::string>();
  if (!scene) throw InputError(path.string() + ": [sweep] scene = \"...\" is required");
  plan.scene = fs::path(*scene).is_absolute() ? fs::path(*scene) : path.parent_path() / *scene;
  if (!fs::exists(plan.scene)) throw InputError(path.string() + ": [sweep] scene " + plan.scene.string() + " not found");
  plan.name = (*sweep)["name"].value_or(path.stem().string());
  std::vector<std::uint64_t> seeds{1};
  if (const toml::node* s = sweep->get("seeds")) {
    seeds.clear();
    if (const auto n = s->value<std::int64_t>(); n && s->is_integer()) {
      if (*n < 1 || *n > 100000) throw InputError(where(path, *s) + ": [sweep] seeds out of range, allowed 1–100000");
      for (std::int64_t k = 1; k <= *n; ++k) seeds.push_back(static_cast<std::uint64_t>(k));
    } else if (const auto* arr = s->as_array()) {
      for (const auto& e : *arr) {
        const auto v = e.value<std::int64_t>();
        if (!v || *v < 0) throw InputError(where(path, e) + ": [sweep] seeds must be non-negative integers");
        seeds.push_back(static_cast<std::uint64_t>(*v));
      }
    } else {
      throw InputError(where(path, *s) + ": [sweep] seeds must be a count or a list of integers");
    }
  }
  if (const toml::table* o = root["overrides"].as_table())
    for (const auto& [k, v] : *o) plan.overrides.push_back({std::string(k.str()), literal(v, path)});
  std::vector<std::vector<std::string>> values;
  if (const toml::table* p = root["parameters"].as_table())
    for (const auto& [k, v] : *p) {
      plan.parameter_keys.emplace_back(k.str());
      values.push_back(values_of(std::string(k.str()), v, path));
    }
  // Cross product, last parameter fastest, seeds innermost.
  std::vector<std::size_t> idx(values.size(), 0);
  for (bool more = true; more;) {
    std::vector<SceneOverride> params;
    for (std::size_t p = 0; p < values.size(); ++p) params.push_back({plan.parameter_keys[p], values[p][idx[p]]});
    for (auto seed : seeds) plan.runs.push_back({run_id(seed, params), seed, params});
    more = false;
    for (std::size_t p = values.size(); p-- > 0;) {
      if (++idx[p] < values[p].size()) {
        more = true;
        break;
      }
      idx[p] = 0;
    }
  }
  // Refuse a bad key or value before any run starts: read each distinct parameter set once.
  std::vector<std::string> checked;
  for (const auto& run : plan.runs) {
    std::string sig;
    for (const auto& a : run.parameters) sig += a.key + "=" + a.value + ";";
    if (std::find(checked.begin(), checked.end(), sig) != checked.end()) continue;
    checked.push_back(sig);
    try {
      load_scene(plan.scene, plan.assignments(run));
    } catch (const InputError& e) {
      throw InputError(path.string() + ": run " + run.id + ": " + e.what());
    }
  }
  return plan;
}

void write_sweep_file(const fs::path& path, const SweepFile& sweep) {
  toml::table overrides;
  for (const auto& [key, literal] : sweep.overrides) insert_literal(overrides, key, literal);
  const toml::table doc{{"sweep", toml::table{{"name", sweep.name}, {"scene", sweep.scene.string()}, {"seeds", sweep.seeds}}},
                        {"overrides", std::move(overrides)}};
  std::ostringstream text;
  text << "# " << sweep.comment << "\n" << doc << "\n";
  write_file_atomic(path, text.str());
}

}  // namespace rootdem::workflow
