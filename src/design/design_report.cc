#include "design/design_report.h"

#include <cstdarg>
#include <cstdio>

#include "design/model_gains.h"

namespace formation {
namespace {

nlohmann::json GainsJson(const Gains& g) { return {g.k1, g.k2, g.k3, g.k4}; }

std::string StopReason(const DesignStartReport& s) {
  if (s.ipopt_status.empty()) return "";
  if (s.stalled) return "objective_stalled";
  if (s.timed_out) return "time_limit";
  return "ipopt";
}

nlohmann::json MarginJson(const DelayMarginResult& m) {
  if (m.status == DelayMarginStatus::kFound) return m.tau_s;
  if (m.status == DelayMarginStatus::kUnstableWithoutDelay) return 0.0;
  return nullptr;
}

[[gnu::format(printf, 2, 3)]] void Print(std::ostream& out, const char* format, ...) {
  char line[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(line, sizeof line, format, args);
  va_end(args);
  out << line;
}

int SearchEvaluations(const GainDesignResult& r) {
  int total = 0;
  for (const DesignStartReport& s : r.starts) total += s.search_evaluations;
  return total;
}

std::string Short(const Gains& g) {
  char text[96];
  std::snprintf(text, sizeof text, "%.4g %.4g %.4g %.4g", g.k1, g.k2, g.k3, g.k4);
  return text;
}

}  // namespace

nlohmann::json ToJson(const GainDesignResult& r, const GainDesignOptions& o) {
  nlohmann::json j;
  const bool ok = r.status == GainDesignStatus::kDesignedAndCertified;
  j["status"] = ToString(r.status);
  j["message"] = r.message;
  j["gains"] = ok ? GainsJson(r.gains) : nlohmann::json(nullptr);
  const bool small_gain = o.bound == DesignBound::kSmallGain;
  j["bound"] = ToString(o.bound);
  if (small_gain) {
    j["smallgain_tmax_s"] = ok ? r.certificate.small_gain.t_max_s : 0.0;
    j["search_evaluations"] = SearchEvaluations(r);
  } else {
    j["theorem1_tmax_s"] = ok ? r.certificate.tmax.t_max_s : 0.0;
  }
  j["spectral_abscissa"] = ok ? nlohmann::json(r.certificate.spectral_abscissa) : nullptr;
  j["decay_rate"] = ok ? nlohmann::json(-r.certificate.spectral_abscissa) : nullptr;
  j["exact_margin_s"] = ok ? MarginJson(r.certificate.exact_margin) : nullptr;
  j["ipopt_status"] = r.ipopt_status;
  j["stop_reason"] = r.best_start >= 0 ? StopReason(r.starts[r.best_start]) : "";
  j["iterations"] = r.iterations;
  j["total_iterations"] = r.total_iterations;
  j["ipopt_seconds"] = r.ipopt_seconds;
  j["wall_s"] = r.wall_s;
  j["d"] = o.d;
  j["min_decay"] = o.min_decay;
  j["gain_bounds"] = {o.bounds.lo, o.bounds.hi};
  j["best_start"] = r.best_start;
  nlohmann::json starts = nlohmann::json::array();
  for (const DesignStartReport& s : r.starts) {
    nlohmann::json e;
    e["start_gains"] = GainsJson(s.start);
    e["start_decay_rate"] = s.start_decay;
    e["draws"] = s.draws;
    e["phase1"] = s.phase1;
    if (s.phase1) {
      e["phase1_evaluations"] = s.phase1_evaluations;
      e["phase1_decay_rate"] = s.phase1_decay;
    }
    e["start_t_s"] = s.start_t_s;
    e["ipopt_status"] = s.ipopt_status;
    e["stop_reason"] = StopReason(s);
    e["iterations"] = s.iterations;
    e["ipopt_seconds"] = s.ipopt_seconds;
    e["ipopt_t_s"] = s.ipopt_t_s;
    if (small_gain) {
      e["search_evaluations"] = s.search_evaluations;
      e["search_t_s"] = s.search_t_s;
    }
    e["outcome"] = ToString(s.outcome);
    if (s.has_certificate()) {
      e["gains"] = GainsJson(s.certificate.gains);
      e[small_gain ? "smallgain_tmax_s" : "theorem1_tmax_s"] = s.certificate.t_max_s();
      e["spectral_abscissa"] = s.certificate.spectral_abscissa;
      e["exact_margin_s"] = MarginJson(s.certificate.exact_margin);
    }
    starts.push_back(e);
  }
  j["starts"] = starts;
  return j;
}

nlohmann::json ToJson(const GainDesignResult& result, const GainDesignOptions& options,
                      const DesignSubject& subject) {
  nlohmann::json json = ToJson(result, options);
  json["model"] = subject.model;
  if (!subject.written_model.empty()) json["written_model"] = subject.written_model;
  return json;
}

void PrintReport(const GainDesignResult& r, const GainDesignOptions& o,
                 const DesignSubject& subject, std::ostream& out) {
  const bool small_gain = o.bound == DesignBound::kSmallGain;
  char bound[32];
  if (small_gain) {
    std::snprintf(bound, sizeof bound, "bound smallgain");
  } else {
    std::snprintf(bound, sizeof bound, "d = %g", o.d);
  }
  Print(out, "%s: %s (%s, min decay %g /s, gains in [%g, %g], %d start%s)\n",
        subject.fleet_name.c_str(), ToString(r.status).c_str(), bound, o.min_decay, o.bounds.lo,
        o.bounds.hi, o.starts, o.starts == 1 ? "" : "s");
  if (r.status == GainDesignStatus::kDesignedAndCertified) {
    const GainCertificate& c = r.certificate;
    Print(out, "  gains k1..k4             %s\n", FormatGainsField(r.gains).c_str());
    if (small_gain) {
      Print(out,
            "  small-gain T_max         %.4f s (any tau(t); guaranteed H-inf test at these "
            "gains, %s scaling)\n",
            c.small_gain.t_max_s, ToString(c.small_gain.scaling).c_str());
    } else {
      Print(out, "  theorem1 T_max           %.4f s (CSDP bisection at these gains)\n",
            c.tmax.t_max_s);
    }
    if (c.exact_margin.status == DelayMarginStatus::kFound) {
      Print(out, "  exact constant margin    %.4f s\n", c.exact_margin.tau_s);
    } else {
      out << "  exact constant margin    none (stable for every constant delay)\n";
    }
    Print(out, "  spectral abscissa        %.4f /s (decay rate %.4f /s)\n", c.spectral_abscissa,
          -c.spectral_abscissa);
  } else {
    out << "  " << r.message << "\n";
  }
  if (small_gain) {
    const int best = r.best_start >= 0 ? r.starts[r.best_start].search_evaluations : 0;
    Print(out, "  search                   Nelder-Mead, %d certificates (all starts %d)\n", best,
          SearchEvaluations(r));
  } else {
    Print(out, "  ipopt                    %s, %d iterations (all runs %d, %.1f s)\n",
          r.ipopt_status.empty() ? "not run" : r.ipopt_status.c_str(), r.iterations,
          r.total_iterations, r.ipopt_seconds);
  }
  Print(out, "  wall time                %.1f s\n", r.wall_s);
  Print(out, "  %-5s %-28s %-28s %-10s %s\n", "start", "from", "to (rounded)", "T_max [s]",
        "outcome");
  for (size_t s = 0; s < r.starts.size(); ++s) {
    const DesignStartReport& e = r.starts[s];
    char t_max[32] = "-";
    if (e.has_certificate()) {
      std::snprintf(t_max, sizeof(t_max), "%.4f", e.certificate.t_max_s());
    }
    Print(out, "  %-5zu %-28s %-28s %-10s %s\n", s, Short(e.start).c_str(),
          e.has_certificate() ? FormatGainsField(e.certificate.gains).c_str() : "-", t_max,
          ToString(e.outcome).c_str());
  }
  if (!subject.written_model.empty()) out << "  wrote " << subject.written_model << "\n";
}

}  // namespace formation
