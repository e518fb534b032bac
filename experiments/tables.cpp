#include "tables.hpp"

#include <cstdio>
#include <sstream>

namespace m2m {

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string density_key(double d) {
  std::ostringstream out;
  out << d;
  return out.str();
}

// The paper's number for a table row, or "" (config.paper[map][density][method]).
std::string paper_value(const nlohmann::json& results, const nlohmann::json& t) {
  const nlohmann::json* p = &results["config"]["paper"];
  for (const std::string& k : {t["map"].get<std::string>(), density_key(t["density"].get<double>()),
                               t["method"].get<std::string>()}) {
    if (!p->is_object() || !p->contains(k)) return "";
    p = &(*p)[k];
  }
  return p->is_number() ? fixed(p->get<double>(), 2) : "";
}

}  // namespace

std::string format_tables(const nlohmann::json& results, const std::string& format) {
  std::ostringstream out;
  const bool csv = format == "csv";
  const nlohmann::json& tables = results["tables"];
  bool any_paper = false;
  for (const auto& t : tables) any_paper |= !paper_value(results, t).empty();
  if (csv) {
    out << "map,density,agents,method,runs,throughput_mean,throughput_median,throughput_std,"
           "alloc_ms_mean,alloc_ms_std"
        << (any_paper ? ",paper_throughput" : "") << "\n";
  } else {
    out << "| map | density | agents | method | runs | throughput/min mean | median | std | "
           "alloc ms mean | alloc ms std |"
        << (any_paper ? " paper |" : "") << "\n";
    out << "|---|---|---|---|---|---|---|---|---|---|" << (any_paper ? "---|" : "") << "\n";
  }
  for (const auto& t : tables) {
    const auto& th = t["throughput_per_min"];
    const auto& al = t["alloc_time_s"];
    const std::vector<std::string> cells = {t["map"].get<std::string>(),
                                            density_key(t["density"].get<double>()),
                                            std::to_string(t["agents"].get<int>()),
                                            t["method"].get<std::string>(),
                                            std::to_string(t["runs"].get<int>()),
                                            fixed(th["mean"].get<double>(), 2),
                                            fixed(th["median"].get<double>(), 2),
                                            fixed(th["std"].get<double>(), 2),
                                            fixed(1e3 * al["mean"].get<double>(), 3),
                                            fixed(1e3 * al["std"].get<double>(), 3)};
    std::string row;
    for (std::size_t i = 0; i < cells.size(); ++i)
      row += (csv ? (i ? "," : "") : "| ") + cells[i] + (csv ? "" : " ");
    if (any_paper) row += (csv ? "," : "| ") + paper_value(results, t) + (csv ? "" : " ");
    out << row << (csv ? "" : "|") << "\n";
  }
  return out.str();
}

}  // namespace m2m
