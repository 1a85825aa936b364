// JSON rendering of a report; NaN (no value) is null.
#include <cmath>
#include <nlohmann/json.hpp>

#include "analysis/report/report.hpp"

namespace sarbench {

namespace {
nlohmann::ordered_json number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}
}  // namespace

std::string render_report_json(const Report& report) {
  nlohmann::ordered_json out;
  out["inputs"] = report.inputs;
  out["sections"] = nlohmann::ordered_json::array();
  for (const ReportSection& rs : report.sections) {
    nlohmann::ordered_json sec;
    sec["experiment"] =
        rs.section.experiment.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(rs.section.experiment);
    sec["group_columns"] = rs.section.by;
    sec["groups"] = nlohmann::ordered_json::array();
    for (std::size_t g = 0; g < rs.section.groups.size(); ++g) {
      const GroupSummary& s = rs.summaries[g];
      nlohmann::ordered_json j;
      j["key"] = nlohmann::ordered_json::object();
      for (std::size_t i = 0; i < rs.section.by.size(); ++i) j["key"][rs.section.by[i]] = rs.section.groups[g].key[i];
      j["n_total"] = s.counts.total;
      j["n_ok"] = s.counts.ok;
      j["n_failed"] = s.counts.failed;
      j["n_timeout"] = s.counts.timeout;
      j["n_error"] = s.counts.error;
      j["n_crash"] = s.counts.crash;
      j["n_memory"] = s.counts.memory;
      j["success_rate"] = s.counts.success_rate();
      j["metrics"] = nlohmann::ordered_json::object();
      for (const MetricSummary& m : s.metrics)
        j["metrics"][m.metric] = {{"n", m.n},
                                  {"median", number(m.median)},
                                  {"q1", number(m.q1)},
                                  {"q3", number(m.q3)},
                                  {"mean", number(m.mean)},
                                  {"sd", number(m.sd)},
                                  {"ci95", {number(m.ci95.low), number(m.ci95.high)}},
                                  {"min", number(m.min)},
                                  {"max", number(m.max)}};
      sec["groups"].push_back(j);
    }
    sec["references"] = nlohmann::ordered_json::array();
    for (const ReferenceComparison& c : rs.references)
      sec["references"].push_back({{"group", c.group},
                                   {"source", c.source},
                                   {"note", c.note},
                                   {"metric", c.metric},
                                   {"reference", c.reference},
                                   {"n", c.n},
                                   {"measured_median", number(c.measured)},
                                   {"deviation_pct", number(c.deviation_pct)}});
    out["sections"].push_back(sec);
  }
  return out.dump(2) + "\n";
}

}  // namespace sarbench
