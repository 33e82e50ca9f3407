#include "network/link.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "base/demand.h"
#include "base/errors.h"
#include "base/parse.h"

namespace formation {
namespace {

bool IsProbability(double p) { return p >= 0.0 && p <= 1.0; }

}  // namespace

double LossSpec::StationaryLossRate() const {
  switch (kind) {
    case Kind::kNone:
      return 0.0;
    case Kind::kBernoulli:
      return p;
    case Kind::kGilbertElliott: {
      const double total = p_good_bad + p_bad_good;
      if (total == 0.0) return loss_good;  // the chain stays in its initial (good) state
      return (p_bad_good * loss_good + p_good_bad * loss_bad) / total;
    }
  }
  return 0.0;
}

LossSpec ParseLossSpec(const std::string& spec, const std::string& what) {
  const std::string forms =
      "none, bernoulli:P[:K] or gilbert:PGB:PBG:LG:LB[:K] (probabilities in [0, 1], K a whole "
      "number: the longest burst of losses)";
  auto fail = [&](const std::string& why) {
    throw InputError(what + ": " + why + " in '" + spec + "'; expected " + forms);
  };
  const std::vector<std::string> parts = SplitOn(spec, ':');
  auto probability = [&](size_t i, const char* name) {
    const double value = ParseNumber(parts[i], what + " '" + spec + "'");
    if (!IsProbability(value)) fail(std::string(name) + " must be in [0, 1]");
    return value;
  };
  auto burst = [&](size_t i) {
    const std::string& k = parts[i];
    if (k.empty() || k.size() > 9 ||
        !std::all_of(k.begin(), k.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      fail("K must be a whole number");
    }
    return std::stoi(k);
  };
  LossSpec loss;
  loss.spec = spec;
  if (parts[0] == "none" && parts.size() == 1) {
    loss.kind = LossSpec::Kind::kNone;
  } else if (parts[0] == "bernoulli" && (parts.size() == 2 || parts.size() == 3)) {
    loss.kind = LossSpec::Kind::kBernoulli;
    loss.p = probability(1, "P");
    if (parts.size() == 3) loss.max_burst = burst(2);
  } else if (parts[0] == "gilbert" && (parts.size() == 5 || parts.size() == 6)) {
    loss.kind = LossSpec::Kind::kGilbertElliott;
    loss.p_good_bad = probability(1, "PGB");
    loss.p_bad_good = probability(2, "PBG");
    loss.loss_good = probability(3, "LG");
    loss.loss_bad = probability(4, "LB");
    if (parts.size() == 6) loss.max_burst = burst(5);
  } else {
    fail("unknown loss law");
  }
  return loss;
}

LossProcess::LossProcess(const LossSpec& spec, std::uint64_t seed) : spec_(spec), random_(seed) {}

bool LossProcess::NextLost() {
  bool lost = false;
  switch (spec_.kind) {
    case LossSpec::Kind::kNone:
      break;
    case LossSpec::Kind::kBernoulli:
      lost = random_.Uniform(0.0, 1.0) < spec_.p;
      break;
    case LossSpec::Kind::kGilbertElliott:
      // The state moves first, then the packet sees the state it was sent in.
      bad_ = random_.Uniform(0.0, 1.0) < (bad_ ? 1.0 - spec_.p_bad_good : spec_.p_good_bad);
      lost = random_.Uniform(0.0, 1.0) < (bad_ ? spec_.loss_bad : spec_.loss_good);
      break;
  }
  if (lost && spec_.max_burst >= 0 && burst_ >= spec_.max_burst) lost = false;
  burst_ = lost ? burst_ + 1 : 0;
  return lost;
}

JitterSpec ParseJitterSpec(const std::string& spec, const std::string& what) {
  const std::string forms =
      "none, uniform:LO:HI (0 <= LO <= HI) or shexp:SHIFT:MEAN:CAP (SHIFT >= 0, MEAN > 0, "
      "CAP >= SHIFT), in seconds";
  auto fail = [&](const std::string& why) {
    throw InputError(what + ": " + why + " in '" + spec + "'; expected " + forms);
  };
  const std::vector<std::string> parts = SplitOn(spec, ':');
  auto number = [&](size_t i) { return ParseNumber(parts[i], what + " '" + spec + "'"); };
  JitterSpec jitter;
  jitter.spec = spec;
  if (parts[0] == "none" && parts.size() == 1) {
    jitter.kind = JitterSpec::Kind::kNone;
  } else if (parts[0] == "uniform" && parts.size() == 3) {
    jitter.kind = JitterSpec::Kind::kUniform;
    jitter.lo = number(1);
    jitter.hi = number(2);
    if (!(jitter.lo >= 0.0)) fail("LO must be >= 0");
    if (!(jitter.hi >= jitter.lo)) fail("HI must be >= LO");
  } else if (parts[0] == "shexp" && parts.size() == 4) {
    jitter.kind = JitterSpec::Kind::kShiftedExponential;
    jitter.lo = number(1);
    jitter.mean = number(2);
    jitter.hi = number(3);
    if (!(jitter.lo >= 0.0)) fail("SHIFT must be >= 0");
    if (!(jitter.mean > 0.0)) fail("MEAN must be > 0");
    if (!(jitter.hi >= jitter.lo)) fail("CAP must be >= SHIFT");
  } else {
    fail("unknown jitter law");
  }
  return jitter;
}

JitterSampler::JitterSampler(const JitterSpec& spec, std::uint64_t seed)
    : spec_(spec), random_(seed) {}

double JitterSampler::Next() {
  switch (spec_.kind) {
    case JitterSpec::Kind::kNone:
      return 0.0;
    case JitterSpec::Kind::kUniform:
      return spec_.lo == spec_.hi ? spec_.lo : random_.Uniform(spec_.lo, spec_.hi);
    case JitterSpec::Kind::kShiftedExponential: {
      // Inverse CDF on (0, 1]: 1 - U never reaches 0.
      const double u = 1.0 - random_.Uniform(0.0, 1.0);
      return std::min(spec_.lo - spec_.mean * std::log(u), spec_.hi);
    }
  }
  return 0.0;
}

bool LinkReceiver::Offer(double stamp) {
  if (stamp <= held_stamp_) {
    ++late_;
    return false;
  }
  held_stamp_ = stamp;
  return true;
}

Link::Link(const LossSpec& loss, const JitterSpec& jitter, std::uint64_t seed)
    // Two streams from one seed, so a change of the jitter law leaves the losses as they were.
    : loss_(loss, seed), jitter_(jitter, seed ^ 0x6a09e667f3bcc908ULL) {}

namespace {
// std::push_heap keeps the largest first: "later" is larger, so the earliest arrival is on top.
template <typename P>
bool ArrivesLater(const P& a, const P& b) {
  return a.arrival != b.arrival ? a.arrival > b.arrival : a.stamp > b.stamp;
}
}  // namespace

void Link::Prime(double stamp, const PublishedState& state) {
  receiver_.Offer(stamp);
  held_ = state;
}

void Link::Send(double stamp, double latency, const PublishedState& state) {
  FORMATION_DEMAND(stamp > last_stamp_ && latency >= 0, stamp, last_stamp_, latency);
  last_stamp_ = stamp;
  ++sent_;
  if (loss_.NextLost()) {
    ++lost_;
    return;
  }
  in_flight_.push_back({stamp + latency + jitter_.Next(), stamp, state});
  std::push_heap(in_flight_.begin(), in_flight_.end(), ArrivesLater<Packet>);
}

bool Link::Deliver(double now) {
  bool changed = false;
  while (!in_flight_.empty() && in_flight_.front().arrival <= now) {
    std::pop_heap(in_flight_.begin(), in_flight_.end(), ArrivesLater<Packet>);
    const Packet& packet = in_flight_.back();
    if (receiver_.Offer(packet.stamp)) {
      held_ = packet.state;
      changed = true;
    }
    in_flight_.pop_back();
  }
  return changed;
}

double Link::Observe(double now) {
  if (!receiver_.has_packet()) return std::numeric_limits<double>::infinity();
  const double age = now - receiver_.held_stamp();
  max_age_ = std::max(max_age_, age);
  age_sum_ += age;
  ++observations_;
  return age;
}

std::string ToString(NetworkSpec::SelfTerms self_terms) {
  return self_terms == NetworkSpec::SelfTerms::kLocal ? "local" : "delayed";
}

std::vector<LinkOverride> ParseLinkOverrides(const std::string& spec,
                                             const std::vector<std::string>& drones,
                                             const std::vector<std::vector<int>>& neighbours,
                                             const std::string& what) {
  const std::string forms =
      "\"FROM->TO key=VALUE ...; ...\" with keys latency (a delay law), loss and jitter";
  auto index_of = [&](const std::string& name, const std::string& entry) {
    const auto it = std::find(drones.begin(), drones.end(), name);
    if (it == drones.end()) {
      throw InputError(what + ": entry '" + entry + "': drone '" + name +
                       "' is not in formation/drones");
    }
    return static_cast<int>(it - drones.begin());
  };
  std::vector<LinkOverride> links;
  for (const std::string& raw : SplitOn(spec, ';')) {
    const std::vector<std::string> words = SplitWords(raw);
    if (words.empty()) continue;  // a trailing ';'
    const std::string entry = raw.substr(raw.find_first_not_of(" \t\n"));
    const size_t arrow = words[0].find("->");
    if (arrow == std::string::npos || words.size() < 2) {
      throw InputError(what + ": entry '" + entry + "': expected " + forms);
    }
    LinkOverride link;
    link.from = index_of(words[0].substr(0, arrow), entry);
    link.to = index_of(words[0].substr(arrow + 2), entry);
    const std::vector<int>& heard = neighbours[link.to];
    if (std::find(heard.begin(), heard.end(), link.from) == heard.end()) {
      throw InputError(what + ": entry '" + entry + "': " + drones[link.to] + " does not hear " +
                       drones[link.from] + " (formation/neighbours)");
    }
    for (const LinkOverride& other : links) {
      if (other.from == link.from && other.to == link.to) {
        throw InputError(what + ": link " + words[0] + " is given twice");
      }
    }
    const std::string where = what + " link " + words[0];
    for (size_t w = 1; w < words.size(); ++w) {
      const size_t equals = words[w].find('=');
      const std::string key = words[w].substr(0, equals);
      const std::string value = equals == std::string::npos ? "" : words[w].substr(equals + 1);
      if (equals == std::string::npos || value.empty()) {
        throw InputError(what + ": entry '" + entry + "': expected key=VALUE, got '" + words[w] +
                         "'");
      }
      if (key == "latency" && !link.latency) {
        link.latency = ParseDelayLaw(value, where + " latency");
      } else if (key == "loss" && !link.loss) {
        link.loss = ParseLossSpec(value, where + " loss");
      } else if (key == "jitter" && !link.jitter) {
        link.jitter = ParseJitterSpec(value, where + " jitter");
      } else {
        throw InputError(what + ": entry '" + entry + "': key '" + key +
                         "' unknown or repeated; expected each of latency, loss, jitter at most "
                         "once");
      }
    }
    links.push_back(std::move(link));
  }
  return links;
}

const LinkOverride* NetworkSpec::Override(int from, int to) const {
  for (const LinkOverride& link : links) {
    if (link.from == from && link.to == to) return &link;
  }
  return nullptr;
}

LinkLaws NetworkSpec::Laws(int from, int to) const {
  const LinkOverride* own = Override(from, to);
  return {own && own->loss ? &*own->loss : &loss, own && own->jitter ? &*own->jitter : &jitter,
          own && own->latency ? &*own->latency : nullptr};
}

double LinkLaws::LatencyMax(double fleet_peak_s) const {
  return (latency ? latency->peak() : fleet_peak_s) + jitter->UpperBound();
}

double NetworkSpec::WorstLinkAge(int from, int to, double latency_peak_s) const {
  const LinkLaws laws = Laws(from, to);
  const LossSpec& l = *laws.loss;
  if (l.kind != LossSpec::Kind::kNone && l.max_burst < 0) {
    return std::numeric_limits<double>::infinity();
  }
  return WorstCaseAge(laws.LatencyMax(latency_peak_s),
                      l.kind == LossSpec::Kind::kNone ? 0 : l.max_burst, broadcast_rate_hz);
}

double WorstCaseAge(double latency_max_s, int max_burst, double rate_hz) {
  FORMATION_DEMAND(rate_hz > 0 && max_burst >= 0 && latency_max_s >= 0, rate_hz, max_burst,
                   latency_max_s);
  return latency_max_s + (max_burst + 1) / rate_hz;
}

std::optional<double> WorstCaseAge(const NetworkSpec& network, double latency_peak_s) {
  if (!network.sampled()) return std::nullopt;
  double worst = network.WorstLinkAge(-1, -1, latency_peak_s);  // the defaults' (no such link)
  for (const LinkOverride& link : network.links) {
    worst = std::max(worst, network.WorstLinkAge(link.from, link.to, latency_peak_s));
  }
  if (!std::isfinite(worst)) return std::nullopt;
  return worst;
}

double AgeExceedanceBound(double p, double threshold_s, double latency_max_s, double rate_hz,
                          double broadcasts) {
  FORMATION_DEMAND(IsProbability(p) && rate_hz > 0 && broadcasts >= 0, p, rate_hz, broadcasts);
  const double k = std::floor((threshold_s - latency_max_s) * rate_hz);
  if (!(k >= 1.0)) return 1.0;
  return std::min(1.0, broadcasts * std::pow(p, k));
}

}  // namespace formation
