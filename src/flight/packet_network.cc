#include "flight/packet_network.h"

#include <algorithm>
#include <cmath>

#include "base/split_mix64.h"

namespace formation {

PacketNetwork::PacketNetwork(const Fleet& fleet, const NetworkSpec& network, const DelayLaw& delay,
                             double reach)
    : fleet_(fleet),
      network_(network),
      delay_(delay),
      history_(fleet.size(), fleet.model->opt.timestep, reach),
      broadcast_stride_(
          std::lround(1.0 / (network.broadcast_rate_hz * fleet.model->opt.timestep))) {
  for (int i = 0; i < fleet.size(); ++i) {
    begin_.push_back(static_cast<int>(links_.size()));
    for (int j : fleet.topology.neighbours[i]) {
      SplitMix64 mix(network.seed ^ (0x9e3779b97f4a7c15ULL * (links_.size() + 1)));
      const LinkLaws laws = network.Laws(j, i);
      links_.emplace_back(*laws.loss, *laws.jitter, mix.Next());
      latency_.push_back(laws.latency ? std::optional(DelaySampler(*laws.latency)) : std::nullopt);
      from_.push_back(j);
      received_.push_back({{}, fleet.offsets[j]});
    }
  }
  begin_.push_back(static_cast<int>(links_.size()));
  self_at_stamps_.resize(links_.size());
}

void PacketNetwork::Step(FlightFrame& frame) {
  history_.Publish(frame.published);
  const double t = frame.t;
  const double tau = delay_.Tau(t);
  if (frame.step == 0) {
    for (size_t l = 0; l < links_.size(); ++l) links_[l].Prime(0.0, frame.published[from_[l]]);
  } else if (frame.step % broadcast_stride_ == 0) {
    for (size_t l = 0; l < links_.size(); ++l) {
      const double latency = latency_[l] ? latency_[l]->Tau(t) : tau;
      links_[l].Send(t, latency, frame.published[from_[l]]);
    }
  }
  frame.network.resize(fleet_.size());
  const std::span<const ReceivedState> received(received_);
  const std::span<const PublishedState> self_at_stamps(self_at_stamps_);
  double oldest = 0.0;
  for (int i = 0; i < fleet_.size(); ++i) {
    double aoi = 0.0;
    std::int64_t lost = 0;
    double newest = begin_[i] < begin_[i + 1] ? -INFINITY : t - tau;
    for (int l = begin_[i]; l < begin_[i + 1]; ++l) {
      Link& link = links_[l];
      link.Deliver(t);
      aoi = std::max(aoi, link.Observe(t));
      const double stamp = link.receiver().held_stamp();
      received_[l].state = link.held();
      self_at_stamps_[l] = history_.At(i, stamp);
      newest = std::max(newest, stamp);
      lost += link.lost();
    }
    oldest = std::max(oldest, aoi);
    const PublishedState self = network_.self_terms == NetworkSpec::SelfTerms::kLocal
                                    ? frame.published[i]
                                    : history_.At(i, newest);
    const size_t count = begin_[i + 1] - begin_[i];
    frame.views[i] = {{self, fleet_.offsets[i]},
                      received.subspan(begin_[i], count),
                      std::nullopt,
                      self_at_stamps.subspan(begin_[i], count)};
    frame.network[i] = {aoi, lost};
  }
  frame.tau = oldest;
}

void PacketNetwork::Finish(RunSummary& summary) const {
  for (int i = 0; i < fleet_.size(); ++i) {
    for (int l = begin_[i]; l < begin_[i + 1]; ++l) {
      const Link& link = links_[l];
      summary.links.push_back({from_[l], i, link.sent(), link.lost(), link.receiver().late(),
                               link.max_age(), link.mean_age()});
    }
  }
}

}  // namespace formation
