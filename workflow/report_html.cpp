#include "workflow/report_html.hpp"

#include <cstdio>
#include <sstream>

namespace rootdem::workflow {

using nlohmann::json;

namespace {

// The page is written from whatever report.json holds: a part that a run or a skipped check left
// out reads as null (shown as "–"), never as the undefined value of a missing key.
const json& get(const json& j, const std::string& key) {
  static const json none;
  if (!j.is_object()) return none;
  const auto it = j.find(key);
  return it == j.end() ? none : *it;
}

template <class T>
T value_or(const json& j, const std::string& key, T fallback) {
  const json& v = get(j, key);
  if (v.is_null()) return fallback;
  try {
    return v.get<T>();
  } catch (const json::type_error&) {
    return fallback;
  }
}

std::string value_or(const json& j, const std::string& key, const char* fallback) {
  return value_or<std::string>(j, key, fallback);
}

const json& item(const json& a, std::size_t i) {
  static const json none;
  return a.is_array() && i < a.size() ? a[i] : none;
}

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

std::string num(const json& v, int digits = 4) {
  if (!v.is_number()) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v.get<double>());
  return buf;
}

std::string text(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

std::string mean_ci_text(const json& s, int digits = 4) {
  if (!s.is_object() || !get(s, "mean").is_number()) return "–";
  std::string out = num(get(s, "mean"), digits);
  const json& lo = item(get(s, "ci95"), 0);
  const json& hi = item(get(s, "ci95"), 1);
  if (lo.is_number() && hi.is_number()) out += " ± " + num(json(0.5 * (hi.get<double>() - lo.get<double>())), digits);
  return out + " (n = " + std::to_string(value_or(s, "n", 0)) + ")";
}

const char* kStyle = R"(body{font-family:sans-serif;max-width:1100px;margin:2em auto;color:#222;line-height:1.4}
table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left;font-size:90%}
th{background:#f2f2f2}.pass{color:#176f2c;font-weight:bold}.fail{color:#b00020;font-weight:bold}.skip{color:#777}
img{max-width:100%;border:1px solid #ddd}figure{margin:1.5em 0}figcaption{font-size:90%;color:#444}
code{background:#f4f4f4;padding:0 3px})";

// The page head, what was reproduced, quick mode and overrides.
void write_intro(std::ostringstream& h, const json& r) {
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>rootdem validation report</title><style>"
    << kStyle << "</style></head><body>\n";
  h << "<h1>rootdem validation report</h1>\n<p>Reproduction of Nakashima et al., <em>A model of root elongation by "
       "dynamic contact interaction</em>: 2D DEM of a root growing through soil, rendered and measured with the same "
       "image analysis as photographs. Generated "
    << esc(value_or(r, "generated_utc", "")) << " in " << num(get(r, "total_wall_time_s"), 0) << " s; cases <code>"
    << esc(value_or(r, "cases", "")) << "</code>, " << value_or(r, "seeds", 0) << " seeds per case.</p>\n";
  if (value_or(r, "quick", false)) {
    h << "<p><strong>Quick mode</strong> (for CI): a coarser, shorter run of the same scenes: a bed half the "
         "paper's width (100 mm, 14,129 disks, same depth) settled for 0.5 s instead of 1.0 s, "
         "and five frames instead of Table 2's sixteen; growth keeps the paper's 0.20 s. Overrides: <code>";
    for (const auto& o : get(r, "overrides")) h << esc(o.get<std::string>()) << " ";
    h << "</code>. The narrow box's side walls are 50 mm from "
         "the root: the figures are indicative only.</p>\n";
  } else if (!get(r, "overrides").empty()) {
    h << "<p>Overrides: <code>";
    for (const auto& o : get(r, "overrides")) h << esc(o.get<std::string>()) << " ";
    h << "</code></p>\n";
  }
}

// The verdict and every check, by kind; the photo pipeline per root.
void write_checks(std::ostringstream& h, const json& r) {
  h << "<h2>Verdict: " << esc(value_or(r, "verdict", "")) << "</h2>\n<p><strong>" << esc(value_or(r, "summary", ""))
    << "</strong> (exit status " << value_or(r, "exit_status", -1) << "). Validation checks decide on the ensemble's 95 % "
       "confidence interval; each fails a deliberately wrong variant in the test suite (its negative control). "
       "A skipped check is never a pass: it is either not requested or inconclusive.</p>\n";
  for (const char* kind : {"validation", "consistency", "calibrated"}) {
    const bool cal = std::string(kind) == "calibrated";
    h << "<h3>" << (cal ? "Calibrated quantities (a free constant was tuned on them: shown, never passed or failed)"
                        : std::string(kind) == "validation" ? "Validation (nothing was tuned on these)"
                                                            : "Consistency (internal agreement)")
      << "</h3>\n<table><tr><th>name</th><th>value</th><th>95 % CI</th><th>n</th><th>" << (cal ? "target" : "accepted")
      << "</th><th>margin</th><th>result</th><th>paper</th><th>what</th></tr>\n";
    for (const auto& c : get(r, "checks")) {
      if (value_or(c, "kind", "") != kind) continue;
      const bool skip = value_or(c, "skipped", false);
      const bool pass = get(c, "passed").is_boolean() && get(c, "passed").get<bool>();
      std::string accepted;
      const std::string cmp = value_or(c, "comparison", "");
      if (cal && c.contains("target")) accepted = num(item(get(c, "target"), 0), 1) + " to " + num(item(get(c, "target"), 1), 1);
      else if (cmp.rfind("ci95 low >", 0) == 0) accepted = "CI above " + num(get(c, "expected"));
      else if (cmp.rfind("ci95 within", 0) == 0) accepted = "CI within " + num(get(c, "expected")) + " ± " + num(get(c, "tolerance"));
      else if (cmp.rfind("value within", 0) == 0) accepted = num(get(c, "expected")) + " ± " + num(get(c, "tolerance"));
      else accepted = "≤ " + num(get(c, "expected"));
      const std::string ci = get(c, "ci95").is_array() ? "[" + num(item(get(c, "ci95"), 0), 5) + ", " + num(item(get(c, "ci95"), 1), 5) + "]" : "–";
      const std::string result = skip ? (value_or(c, "inconclusive", false) ? "inconclusive: " : "not requested: ") + esc(value_or(c, "skip_reason", ""))
                                 : cal ? "shown" : pass ? "pass" : "FAIL";
      h << "<tr><td><code>" << esc(value_or(c, "name", "")) << "</code></td><td>" << num(get(c, "value"), 5) << "</td><td>" << ci
        << "</td><td>" << value_or(c, "n", 0) << "</td><td>" << accepted << "</td><td>" << num(get(c, "margin"), 5) << "</td><td class=\""
        << (skip ? "skip" : cal ? "skip" : pass ? "pass" : "fail") << "\">" << result << "</td><td>"
        << (c.contains("paper") ? num(get(c, "paper")) : "–") << "</td><td>" << esc(value_or(c, "description", ""));
      if (c.contains("negative_control")) h << "<br><small>negative control: " << esc(get(c, "negative_control").get<std::string>()) << "</small>";
      h << "</td></tr>\n";
    }
    h << "</table>\n";
  }
  if (r.contains("penetrometer")) {
    const json& p = get(r, "penetrometer");
    h << "<h3>Penetrometer</h3>\n<p>Probes driven at " << num(get(p, "root_speed_mm_s"), 0)
      << " mm/s (the roots' mean tip speed) through the uniform scene's beds, the same seeds as the roots. The growth "
         "spring's largest push is " << num(get(p, "growth_spring_max_force_N"), 3) << " N (" << num(get(p, "growth_spring_end_force_N"), 3)
      << " N left when an element completes).</p>\n<table><tr><th>probe</th><th>runs</th><th>depth slope of tip resistance (N/mm), mean [95 % CI]</th></tr>\n";
    for (const auto& q : get(p, "probes")) {
      const json& st = get(q, "slopes");
      h << "<tr><td>" << esc(value_or(q, "label", "")) << "</td><td>" << value_or(q, "runs", 0) << "</td><td>" << num(get(st, "mean"), 6);
      if (get(st, "ci95").is_array()) h << " [" << num(item(get(st, "ci95"), 0), 6) << ", " << num(item(get(st, "ci95"), 1), 6) << "]";
      h << "</td></tr>\n";
    }
    h << "</table>\n";
    if (p.contains("ratio_to_cap_reaction")) {
      const json& q = get(p, "ratio_to_cap_reaction");
      h << "<p>Resistance of the standard probe over the root's cap reaction, per bed, mean over "
        << num(get(q, "from_depth_mm"), 0) << "–" << num(get(q, "to_depth_mm"), 0)
        << " mm: " << mean_ci_text(get(q, "stats"), 2) << "; for real roots "
        << num(item(get(q, "literature_range"), 0), 0) << "–" << num(item(get(q, "literature_range"), 1), 0) << " ("
        << esc(value_or(q, "literature", "")) << ").</p>\n";
    }
  }
  if (r.contains("photo_pipeline_vs_mask") && !get(get(r, "photo_pipeline_vs_mask"), "runs").empty()) {
    h << "<p>Photo pipeline minus exact mask, per root:";
    for (const auto& p : get(get(r, "photo_pipeline_vs_mask"), "runs"))
      h << " " << esc(value_or(p, "case", "")) << " seed " << value_or(p, "seed", 0) << ": " << num(get(p, "difference")) << ";";
    h << " (the check takes their mean, the pipelines' bias).</p>\n";
  }
}

// The D table with the paper's values, the ensembles' headline numbers.
void write_dimensions(std::ostringstream& h, const json& r) {
  h << "<h2>Box-counting dimension D</h2>\n<p>Simulation: ensemble mean ± 95 % CI (Student t over seeds) of each "
       "final root's exact mask, thinned and box-counted; photographs: D ± 95 % CI of the fit. Paper values from "
       "Results 2 and Discussion 3.1.</p>\n<table><tr><th>root</th><th>source</th><th>D</th><th>paper</th></tr>\n";
  for (const auto& row : get(r, "dimension_table")) {
    std::string d = mean_ci_text(row);
    if (value_or(row, "source", "") == "photo" && get(row, "ci95").is_array())
      d = num(get(row, "mean")) + " [" + num(item(get(row, "ci95"), 0)) + ", " + num(item(get(row, "ci95"), 1)) + "]";
    if (value_or(row, "source", "") == "paper") d = "–";
    h << "<tr><td>" << esc(value_or(row, "what", "")) << "</td><td>" << esc(value_or(row, "source", "")) << "</td><td>" << d
      << "</td><td>" << num(get(row, "paper")) << "</td></tr>\n";
  }
  h << "</table>\n";

  if (r.contains("ensembles")) {
    h << "<h2>Ensembles</h2>\n<table><tr><th>case</th><th>runs</th><th>root length (mm)</th><th>tip depth (mm)</th>"
         "<th>tip depth at 0.20 s (mm)</th><th>tortuosity top / bottom</th><th>cap-reaction slope (N/mm)</th>"
         "<th>wall time (s)</th></tr>\n";
    for (auto it = get(r, "ensembles").begin(); it != get(r, "ensembles").end(); ++it) {
      const json& e = *it;
      const json& s = get(e, "stats");
      std::size_t reused = 0;
      for (const auto& run : get(e, "runs")) reused += value_or(run, "reused", false) ? 1 : 0;
      h << "<tr><td>" << esc(it.key()) << "</td><td>" << value_or(e, "finished", 0) << " of " << get(e, "runs").size()
        << " finished (" << reused << " reused)</td><td>" << mean_ci_text(get(s, "root_length_mm"), 1) << "</td><td>"
        << mean_ci_text(get(s, "tip_depth_mm"), 1) << "</td><td>" << mean_ci_text(get(s, "tip_depth_at_0.20s_mm"), 1)
        << "</td><td>" << mean_ci_text(get(s, "tortuosity_top"), 3) << " / "
        << mean_ci_text(get(s, "tortuosity_bottom"), 3) << "</td><td>"
        << mean_ci_text(get(s, "cap_reaction_depth_slope_N_per_mm"), 6) << "</td><td>" << num(get(e, "wall_time_s"), 0)
        << "</td></tr>\n";
    }
    h << "</table>\n<p>Each run's files (summary.json, timeseries.csv, root.csv, root.rsml, frames/) are in "
         "<code>ensembles/&lt;case&gt;/runs/&lt;id&gt;/</code>; <code>ensembles/&lt;case&gt;/sweep.csv</code> tabulates them.</p>\n";
  }
}

// The figures, then the studies' charts and numbers.
void write_figures(std::ostringstream& h, const json& r) {
  h << "<h2>Figures</h2>\n";
  for (const auto& f : get(r, "figures"))
    h << "<figure><img src=\"" << esc(value_or(f, "file", "")) << "\" alt=\"" << esc(value_or(f, "file", "")) << "\"><figcaption>"
      << esc(value_or(f, "caption", "")) << "</figcaption></figure>\n";

  if (!get(r, "photos").empty()) {
    h << "<h2>Photographs</h2>\n<table><tr><th>image</th><th>D [95 % CI]</th><th>hand-trace D</th><th>length</th><th>status</th></tr>\n";
    for (const auto& p : get(r, "photos")) {
      std::string d = "–";
      if (get(p, "fractal_dimension").is_number())
        d = num(get(p, "fractal_dimension")) + " [" + num(item(get(p, "fractal_dimension_ci95"), 0)) + ", " + num(item(get(p, "fractal_dimension_ci95"), 1)) + "]";
      const std::string len = get(p, "length_mm").is_number() ? num(get(p, "length_mm"), 1) + " mm" : num(get(p, "length_px"), 0) + " px";
      h << "<tr><td>" << esc(value_or(p, "image", "")) << "</td><td>" << d << "</td><td>"
        << (p.contains("trace_fractal_dimension") ? num(get(p, "trace_fractal_dimension")) : "–") << "</td><td>" << len
        << "</td><td>" << esc(value_or(p, "status", "")) << "</td></tr>\n";
    }
    h << "</table>\n";
  }

  if (r.contains("studies")) {
    const json& s = get(r, "studies");
    h << "<h2>Studies</h2>\n<p>From <code>" << esc(value_or(s, "dir", "")) << "</code> (written by <code>rootdem study</code>).</p>\n";
    for (const char* k : {"stability", "speed_accuracy"})
      if (s.contains(k)) {
        h << "<h3>" << k << ".json</h3>\n<table>";
        for (auto it = get(get(s, k), "headline").begin(); it != get(get(s, k), "headline").end(); ++it)
          h << "<tr><td><code>" << esc(it.key()) << "</code></td><td>" << esc(text(*it)) << "</td></tr>";
        h << "</table>\n";
      }
    for (const auto& f : get(s, "figures"))
      h << "<figure><img src=\"" << esc(value_or(f, "file", "")) << "\"><figcaption>" << esc(value_or(f, "caption", ""))
        << "</figcaption></figure>\n";
  }
}

// Versions, machine, scenes and the wall time of each stage.
void write_provenance(std::ostringstream& h, const json& r) {
  h << "<h2>Provenance</h2>\n<table>";
  const json& p = get(r, "provenance");
  h << "<tr><td>rootdem</td><td>" << esc(value_or(p, "rootdem_version", "")) << " (" << esc(value_or(p, "rootdem_commit", ""))
    << ")</td></tr>";
  for (auto it = get(p, "libraries").begin(); it != get(p, "libraries").end(); ++it)
    h << "<tr><td>" << esc(it.key()) << "</td><td>" << esc(text(*it)) << "</td></tr>";
  for (auto it = get(p, "machine").begin(); it != get(p, "machine").end(); ++it)
    h << "<tr><td>machine " << esc(it.key()) << "</td><td>" << esc(text(*it)) << "</td></tr>";
  if (r.contains("scenes"))
    for (auto it = get(r, "scenes").begin(); it != get(r, "scenes").end(); ++it)
      h << "<tr><td>scene " << esc(it.key()) << "</td><td><code>" << esc(it->value("path", "")) << "</code> (fnv1a64 "
        << esc(it->value("fnv1a64", "")) << "), seeds 1–" << value_or(r, "seeds", 0) << "</td></tr>";
  h << "</table>\n<h3>Wall time of each stage</h3>\n<table>";
  for (const auto& s : get(r, "stages"))
    h << "<tr><td>" << esc(value_or(s, "stage", "")) << "</td><td>" << num(get(s, "wall_time_s"), 1) << " s</td></tr>";
  h << "</table>\n<p>Everything above is also in <code>report.json</code>.</p>\n</body></html>\n";
}

}  // namespace

std::string report_html(const json& r) {
  std::ostringstream h;
  write_intro(h, r);
  write_checks(h, r);
  write_dimensions(h, r);
  write_figures(h, r);
  write_provenance(h, r);
  return h.str();
}

}  // namespace rootdem::workflow
