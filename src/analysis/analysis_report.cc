#include "analysis/analysis_report.h"

#include <cmath>
#include <cstdio>

namespace formation {

nlohmann::json ToJson(const AnalysisReport& report) {
  auto tmax = [](const std::optional<TmaxResult>& result) -> nlohmann::json {
    if (!result.has_value()) return nullptr;
    return result->t_max_s;
  };
  nlohmann::json json;
  json["spectral_abscissa"] = report.spectral_abscissa;
  json["theorem1_tmax_s"] = tmax(report.theorem1);
  json["theorem2_tmax_s"] = tmax(report.theorem2);
  json["wirtinger_tmax_s"] = tmax(report.wirtinger);
  json["smallgain_tmax_s"] = report.smallgain.has_value()
                                 ? nlohmann::json(report.smallgain->t_max_s)
                                 : nlohmann::json(nullptr);
  const bool exact = report.bound_seconds.exact.has_value() ||
                     report.exact_margin.status == DelayMarginStatus::kUnstableWithoutDelay;
  json["exact_margin_s"] = exact && std::isfinite(report.exact_margin.tau_s)
                               ? nlohmann::json(report.exact_margin.tau_s)
                               : nlohmann::json(nullptr);
  json["d"] = report.d;
  json["status"] = ToString(report.status);
  auto seconds = [](const std::optional<double>& s) {
    return s.has_value() ? nlohmann::json(*s) : nlohmann::json(nullptr);
  };
  const BoundSeconds& b = report.bound_seconds;
  json["seconds"] = {{"theorem1", seconds(b.theorem1)},
                     {"theorem2", seconds(b.theorem2)},
                     {"wirtinger", seconds(b.wirtinger)},
                     {"smallgain", seconds(b.smallgain)},
                     {"exact", seconds(b.exact)}};
  return json;
}

nlohmann::json ToJson(const AnalysisReport& report, const AnalysisSubject& subject) {
  nlohmann::json json = ToJson(report);
  if (subject.fleet.has_value()) {
    const AnalyzedFleet& fleet = *subject.fleet;
    json["model"] = fleet.model;
    json["gains"] = fleet.gains.AsArray();
    json["delay"] = fleet.delay;
    json["verdict"] = ToString(fleet.verdict);
    if (!fleet.note.empty()) json["note"] = fleet.note;
    if (fleet.network) {
      const NetworkAge& age = *fleet.network;
      const NetworkCertificate& c = age.certificate;
      json["network"] = {
          {"worst_case_age_s",
           std::isfinite(age.worst_age_s) ? nlohmann::json(age.worst_age_s) : nullptr},
          {"self_terms", ToString(age.self_terms)},
          {"channels", c.channels},
          {"certified_per_link_s", age.certified_t_s},
          {"age_margin", c.margin > 0 && std::isfinite(c.margin) ? nlohmann::json(c.margin)
                                                                 : nlohmann::json(nullptr)},
          {"certificate", ToString(c.status)},
          {"seconds", c.seconds},
          {"exceedance_per_link_hour",
           age.exceedance_per_link_hour ? nlohmann::json(*age.exceedance_per_link_hour) : nullptr}};
      if (fleet.network_spec) {  // which network was judged, named as in the run's summary
        const NetworkSpec& spec = *fleet.network_spec;
        json["network"]["broadcast_rate_hz"] = spec.broadcast_rate_hz;
        json["network"]["loss"] = spec.loss.spec;
        json["network"]["jitter"] = spec.jitter.spec;
        if (!spec.links_spec.empty()) json["network"]["link_laws"] = spec.links_spec;
      }
    }
  } else {
    json["system"] = subject.system_file;
  }
  return json;
}

namespace {
std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4f s", s);
  return text;
}
}  // namespace

void PrintReport(const AnalysisReport& report, std::ostream& out) {
  char line[160];
  std::snprintf(line, sizeof(line), "delay-stability analysis: %d states, d = %g\n",
                report.state_dimension, report.d);
  out << line;
  std::snprintf(line, sizeof(line), "  %-34s %+.4f\n", "delay-free spectral abscissa",
                report.spectral_abscissa);
  out << line;
  const DelayMarginResult& margin = report.exact_margin;
  if (!report.bound_seconds.exact.has_value() &&
      margin.status != DelayMarginStatus::kUnstableWithoutDelay) {
    std::snprintf(line, sizeof(line), "  %-34s not computed\n", "exact constant-delay margin");
  } else if (margin.status == DelayMarginStatus::kFound) {
    std::snprintf(line, sizeof(line), "  %-34s %.4f s  (root at %.4fj rad/s%s)\n",
                  "exact constant-delay margin", margin.tau_s, margin.omega_rad_s,
                  !report.margin_verified.has_value() ? ""
                  : *report.margin_verified           ? ", checked"
                                                      : ", CHECK FAILED");
  } else {
    std::snprintf(line, sizeof(line), "  %-34s %s\n", "exact constant-delay margin",
                  ToString(margin.status).c_str());
  }
  out << line;
  auto row = [&](const std::string& name, const std::optional<TmaxResult>& result) {
    if (!result.has_value()) return;
    std::snprintf(line, sizeof(line), "  %-34s %.4f s  %s%s  (%d SDPs, %.2f s)\n", name.c_str(),
                  result->t_max_s, ToString(result->status).c_str(),
                  result->capped ? " (capped)" : "", result->solves, result->seconds);
    out << line;
  };
  char name[64];
  std::snprintf(name, sizeof(name), "Theorem 1 T_max (tau' <= %g)", report.d);
  row(name, report.theorem1);
  row("Theorem 2 T_max (any tau(t))", report.theorem2);
  row("Wirtinger T_max (constant delay)", report.wirtinger);
  if (report.smallgain.has_value()) {
    const SmallGainResult& r = *report.smallgain;
    std::snprintf(line, sizeof(line),
                  "  %-34s %.4f s  %s  (scaling %s, %d Hamiltonian tests, %.2f s)\n",
                  "small-gain T_max (any tau(t))", r.t_max_s, ToString(r.status).c_str(),
                  ToString(r.scaling).c_str(), r.hamiltonian_tests, r.seconds);
    out << line;
  }
  out << "  status: " << ToString(report.status) << "\n";
}

void PrintReport(const AnalysisReport& report, const AnalysisSubject& subject, std::ostream& out) {
  PrintReport(report, out);
  if (subject.fleet.has_value() && !subject.fleet->note.empty()) {
    out << "  " << subject.fleet->note << "\n";
  }
  if (subject.fleet.has_value() && subject.fleet->network) {
    const NetworkAge& age = *subject.fleet->network;
    out << "  network: worst-case age of information ";
    if (std::isfinite(age.worst_age_s)) {
      out << Seconds(age.worst_age_s);
    } else {
      out << "unbounded (the loss has no burst cap)";
    }
    const NetworkCertificate& c = age.certificate;
    out << "\n  per-link certificate T_link " << Seconds(age.certified_t_s) << " (" << c.channels
        << " channels, self terms " << ToString(age.self_terms)
        << "), ages within it: " << ToString(c.status);
    if (c.margin > 0 && std::isfinite(c.margin)) {
      char margin[32];
      std::snprintf(margin, sizeof(margin), " (margin %.3f)", c.margin);
      out << margin;
    }
    if (age.exceedance_per_link_hour) {
      out << ", P(age > T within an hour) <= " << *age.exceedance_per_link_hour << " per link";
    }
    out << "\n";
  }
  if (subject.fleet.has_value()) {
    const AnalyzedFleet& fleet = *subject.fleet;
    const bool own = !fleet.delay_overridden && !fleet.network_overridden;
    if (fleet.network) {
      out << (own ? "verdict for the model's network" : "verdict for the network as overridden")
          << " (latency " << fleet.delay << "): " << ToString(fleet.verdict) << "\n";
    } else {
      out << (own ? "verdict for the model's delay " : "verdict for the delay ") << fleet.delay
          << ": " << ToString(fleet.verdict) << "\n";
    }
  }
}

}  // namespace formation
