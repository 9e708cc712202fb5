#include "tuner/identify_result.h"

#include <iterator>

#include <ceres/version.h>
#include <fmt/format.h>

namespace twbmr {
namespace {

const char* MethodName(IdentifyMethod m) {
  return m == IdentifyMethod::kEquationError ? "equation_error" : "multiple_shooting";
}

// YAML double-quoted scalar.
std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string FormatIdentifyYaml(const IdentifyResult& r, const IdentifyProvenance& p) {
  fmt::memory_buffer out;
  auto o = std::back_inserter(out);
  fmt::format_to(o, "# Plant parameters identified by twbmr identify{}.\n", r.interrupted ? " (INTERRUPTED: best so far)" : "");
  fmt::format_to(o, "parameters:\n");
  for (const ParameterEstimate& e : r.estimates) {
    fmt::format_to(o, "  {}: {{value: {}, std: {}}}\n", kPlantParamNames[e.param], e.value, e.std);
  }
  fmt::format_to(o, "initial: {{");
  for (std::size_t i = 0; i < r.estimates.size(); ++i) {
    fmt::format_to(o, "{}{}: {}", i ? ", " : "", kPlantParamNames[r.estimates[i].param], r.estimates[i].initial);
  }
  fmt::format_to(o, "}}\n");
  fmt::format_to(o, "correlation:\n  names: [");
  for (std::size_t i = 0; i < r.estimates.size(); ++i) fmt::format_to(o, "{}{}", i ? ", " : "", kPlantParamNames[r.estimates[i].param]);
  fmt::format_to(o, "]\n  matrix:\n");
  for (int i = 0; i < r.correlation.rows(); ++i) {
    fmt::format_to(o, "    - [");
    for (int j = 0; j < r.correlation.cols(); ++j) fmt::format_to(o, "{}{:.6f}", j ? ", " : "", r.correlation(i, j));
    fmt::format_to(o, "]\n");
  }
  fmt::format_to(o, "fit:\n  method: {}\n  residuals: {}\n  iterations: {}\n  termination: {}\n", MethodName(r.method),
                 r.residuals, r.iterations, r.termination);
  fmt::format_to(o, "  initial_cost: {}\n  final_cost: {}\n  condition: {}\n  covariance: {}\n  std_scale: {}\n",
                 r.initial_cost, r.final_cost, r.condition, r.covariance, r.std_scale);
  fmt::format_to(o, "  rms: {{");
  for (std::size_t c = 0; c < r.channels.size(); ++c) fmt::format_to(o, "{}{}: {}", c ? ", " : "", r.channels[c], r.rms[c]);
  fmt::format_to(o, "}}\ninterrupted: {}\n", r.interrupted ? "true" : "false");
  fmt::format_to(o, "warnings:{}\n", r.warnings.empty() ? " []" : "");
  for (const std::string& w : r.warnings) fmt::format_to(o, "  - {}\n", Quote(w));
  fmt::format_to(o, "plant: {{");
  for (int i = 0; i < kNumPlantParams; ++i) {
    fmt::format_to(o, "{}{}: {}", i ? ", " : "", kPlantParamNames[i], PlantParamAt(r.plant, i));
  }
  fmt::format_to(o, "}}\n");
  fmt::format_to(o, "job: {}\njob_hash: {}\nlog: {}\nlog_hash: {}\n", Quote(p.job_file), p.job_hash, Quote(p.log_file), p.log_hash);
  fmt::format_to(o, "versions: {{twbmr: {}, ceres: {}}}\n", TWBMR_VERSION, CERES_VERSION_STRING);
  return fmt::to_string(out);
}

std::string FormatEstimatesTable(const IdentifyResult& r) {
  std::string s = "| parameter | initial | estimate | std | relative std |\n|---|---:|---:|---:|---:|\n";
  for (const ParameterEstimate& e : r.estimates) {
    s += fmt::format("| {} | {:.6g} | {:.6g} | {:.3g} | {} |\n", kPlantParamNames[e.param], e.initial, e.value, e.std,
                     e.RelativeStd());
  }
  return s;
}

}  // namespace twbmr
