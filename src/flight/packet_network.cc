#include "flight/packet_network.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "base/split_mix64.h"

namespace formation {

PacketNetwork::PacketNetwork(const Fleet& fleet, const NetworkSpec& network, const DelayLaw& delay,
                             double reach)
    : fleet_(fleet),
      network_(network),
      delay_(delay),
      history_(fleet.size(), fleet.model->opt.timestep, reach),
      broadcast_stride_(
          std::lround(1.0 / (network.broadcast_rate_hz * fleet.model->opt.timestep))) {}

void PacketNetwork::Rebuild(const FleetMode& mode, const FlightFrame& frame, double tau) {
  std::vector<Link> links;
  std::vector<int> from, begin;
  std::vector<std::optional<DelaySampler>> latency;
  std::vector<ReceivedState> received;
  const bool first = mode_version_ < 0;
  // The old links by (sender, receiver), to carry over.
  std::map<std::pair<int, int>, int> old;
  for (int i = 0; i < fleet_.size() && !first; ++i) {
    for (int l = begin_[i]; l < begin_[i + 1]; ++l) old[{from_[l], i}] = l;
  }
  std::vector<char> kept(links_.size(), 0);
  for (int i = 0; i < fleet_.size(); ++i) {
    begin.push_back(static_cast<int>(links.size()));
    for (int j : mode.topology.neighbours[i]) {
      const auto it = old.find({j, i});
      if (it != old.end()) {
        const int l = it->second;
        kept[l] = 1;
        links.push_back(std::move(links_[l]));
        latency.push_back(std::move(latency_[l]));
      } else {
        // The initial links are seeded by their index (as before schedules existed); a link made
        // in flight by its pair, so its draws do not depend on the order of repairs.
        const std::uint64_t salt =
            first ? 0x9e3779b97f4a7c15ULL * (links.size() + 1)
                  : 0xd1b54a32d192ed03ULL * (static_cast<std::uint64_t>(j) * fleet_.size() + i + 1);
        SplitMix64 mix(network_.seed ^ salt);
        const LinkLaws laws = network_.Laws(j, i);
        links.emplace_back(*laws.loss, *laws.jitter, mix.Next());
        latency.push_back(laws.latency ? std::optional(DelaySampler(*laws.latency)) : std::nullopt);
        if (first) {
          links.back().Prime(0.0, frame.published[j]);
        } else {
          const double stamp = std::max(0.0, frame.t - tau);
          links.back().Prime(stamp, history_.At(j, stamp));
        }
      }
      from.push_back(j);
      received.push_back({{}, mode.offsets[j]});
    }
  }
  begin.push_back(static_cast<int>(links.size()));
  for (int i = 0; i < fleet_.size() && !first; ++i) {
    for (int l = begin_[i]; l < begin_[i + 1]; ++l) {
      if (kept[l]) continue;
      const Link& link = links_[l];
      retired_.push_back({from_[l], i, link.sent(), link.lost(), link.receiver().late(),
                          link.max_age(), link.mean_age()});
    }
  }
  links_ = std::move(links);
  from_ = std::move(from);
  begin_ = std::move(begin);
  latency_ = std::move(latency);
  received_ = std::move(received);
  self_at_stamps_.assign(links_.size(), {});
  mode_version_ = frame.mode_version;
}

void PacketNetwork::Step(FlightFrame& frame) {
  history_.Publish(frame.published);
  const double t = frame.t;
  const double tau = delay_.Tau(t);
  const FleetMode& mode = *frame.mode;
  if (frame.mode_version != mode_version_) Rebuild(mode, frame, tau);
  if (frame.step > 0 && frame.step % broadcast_stride_ == 0) {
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
    frame.views[i] = {{self, mode.offsets[i]},
                      received.subspan(begin_[i], count),
                      std::nullopt,
                      self_at_stamps.subspan(begin_[i], count)};
    frame.network[i] = {aoi, lost};
  }
  frame.tau = oldest;
}

void PacketNetwork::Finish(RunSummary& summary) const {
  summary.links = retired_;
  for (int i = 0; i < fleet_.size(); ++i) {
    for (int l = begin_[i]; l < begin_[i + 1]; ++l) {
      const Link& link = links_[l];
      summary.links.push_back({from_[l], i, link.sent(), link.lost(), link.receiver().late(),
                               link.max_age(), link.mean_age()});
    }
  }
}

}  // namespace formation
