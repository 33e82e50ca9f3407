#include "network/network.h"

#include <algorithm>
#include <cmath>

#include "base/demand.h"
#include "base/errors.h"
#include "base/parse.h"

namespace formation {
namespace {

constexpr double kDefaultSin2Rate = 2.0;

}  // namespace

DelayLaw ParseDelayLaw(const std::string& spec, const std::string& what) {
  const std::string forms =
      "none, const:T, sin2:PEAK[:RATE] or random:PEAK:RATE:SEED (seconds, T and PEAK >= 0, "
      "RATE > 0, SEED a whole number)";
  auto fail = [&](const std::string& why) -> DelayLaw {
    throw InputError(what + ": " + why + " in '" + spec + "'; expected " + forms);
  };
  const std::vector<std::string> parts = SplitOn(spec, ':');
  DelayLaw law;
  law.spec_ = spec;
  auto number = [&](size_t i) { return ParseNumber(parts[i], what + " '" + spec + "'"); };
  if (parts[0] == "none" && parts.size() == 1) {
    law.kind_ = DelayLaw::Kind::kNone;
  } else if (parts[0] == "const" && parts.size() == 2) {
    law.kind_ = DelayLaw::Kind::kConstant;
    law.peak_ = number(1);
  } else if (parts[0] == "sin2" && (parts.size() == 2 || parts.size() == 3)) {
    law.kind_ = DelayLaw::Kind::kSin2;
    law.peak_ = number(1);
    law.rate_ = parts.size() == 3 ? number(2) : kDefaultSin2Rate;
    if (!(law.rate_ > 0)) fail("RATE must be > 0");
  } else if (parts[0] == "random" && parts.size() == 4) {
    law.kind_ = DelayLaw::Kind::kRandom;
    law.peak_ = number(1);
    law.rate_ = number(2);
    if (!(law.rate_ > 0)) fail("RATE must be > 0");
    const std::string& seed = parts[3];
    if (seed.empty() || seed.size() > 19 ||
        !std::all_of(seed.begin(), seed.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      fail("SEED must be a whole number");
    }
    law.seed_ = std::stoull(seed);
  } else {
    fail("unknown delay law");
  }
  if (!(law.peak_ >= 0)) fail("the delay must be >= 0");
  return law;
}

double DelayLaw::rate_bound() const {
  switch (kind_) {
    case Kind::kSin2:
      return peak_ * rate_;
    case Kind::kRandom:
      return rate_;
    default:
      return 0.0;
  }
}

DelaySampler::DelaySampler(const DelayLaw& law) : law_(law), random_(law.seed()) {}

double DelaySampler::Tau(double t) {
  const double peak = law_.peak(), rate = law_.rate();
  switch (law_.kind()) {
    case DelayLaw::Kind::kNone:
      return 0.0;
    case DelayLaw::Kind::kConstant:
      return peak;
    case DelayLaw::Kind::kSin2: {
      const double s = std::sin(rate * t);
      return peak * s * s;
    }
    case DelayLaw::Kind::kRandom: {
      const double u = std::max(t, 0.0) / kRandomKnotPeriod;
      const size_t k = static_cast<size_t>(u);
      if (knots_.empty()) knots_.push_back(0.5 * peak);
      const double step = rate * kRandomKnotPeriod;
      while (knots_.size() < k + 2) {
        const double next = knots_.back() + step * random_.Uniform(-1.0, 1.0);
        knots_.push_back(std::clamp(next, 0.0, peak));
      }
      const double w = u - static_cast<double>(k);
      return (1.0 - w) * knots_[k] + w * knots_[k + 1];
    }
  }
  return 0.0;
}

StateHistory::StateHistory(int drones, double period, double max_delay)
    : drones_(drones),
      period_(period),
      capacity_(static_cast<long>(std::ceil(max_delay / period)) + 3),
      ring_(capacity_ * drones) {
  FORMATION_DEMAND(drones > 0 && period > 0 && max_delay >= 0, drones, period, max_delay);
}

void StateHistory::Publish(const std::vector<PublishedState>& states) {
  FORMATION_DEMAND(static_cast<int>(states.size()) == drones_, states.size(), drones_);
  if (published_ == 0) initial_ = states;
  std::copy(states.begin(), states.end(), ring_.begin() + (published_ % capacity_) * drones_);
  ++published_;
}

const PublishedState& StateHistory::Entry(long k, int drone) const {
  FORMATION_DEMAND(k >= 0 && k < published_ && k > published_ - 1 - capacity_, k, published_,
                   capacity_);
  return ring_[(k % capacity_) * drones_ + drone];
}

namespace {

PublishedState Lerp(const PublishedState& a, const PublishedState& b, double w) {
  PublishedState out;
  out.position = (1.0 - w) * a.position + w * b.position;
  out.velocity = (1.0 - w) * a.velocity + w * b.velocity;
  out.acceleration = (1.0 - w) * a.acceleration + w * b.acceleration;
  return out;
}

}  // namespace

PublishedState StateHistory::At(int drone, double s) const {
  FORMATION_DEMAND(published_ > 0, published_);
  if (s <= 0.0) return initial_[drone];
  const double u = s / period_;
  long k = static_cast<long>(std::floor(u));
  if (k >= published_ - 1) return Entry(published_ - 1, drone);
  const double w = u - static_cast<double>(k);
  return Lerp(Entry(k, drone), Entry(k + 1, drone), w);
}

void StateHistory::AtAll(double s, std::vector<PublishedState>& out) const {
  FORMATION_DEMAND(published_ > 0, published_);
  out.resize(drones_);
  if (s <= 0.0) {
    std::copy(initial_.begin(), initial_.end(), out.begin());
    return;
  }
  const double u = s / period_;
  long k = static_cast<long>(std::floor(u));
  if (k >= published_ - 1) {
    const PublishedState* latest = &Entry(published_ - 1, 0);
    std::copy(latest, latest + drones_, out.begin());
    return;
  }
  const double w = u - static_cast<double>(k);
  const PublishedState* a = &Entry(k, 0);
  const PublishedState* b = &Entry(k + 1, 0);
  for (int i = 0; i < drones_; ++i) out[i] = Lerp(a[i], b[i], w);
}

}  // namespace formation
