#include "flight/protocol.h"

#include "base/demand.h"

namespace formation {

Eigen::Vector2d ConsensusInput(const Gains& gains, const LocalView& view) {
  const PublishedState& own = view.self.state;
  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  if (view.self_at_stamps.empty()) {
    const Eigen::Vector2d own_slot = own.position - view.self.offset;
    for (const ReceivedState& neighbour : view.neighbours) {
      u += gains.k1 * ((neighbour.state.position - neighbour.offset) - own_slot);
      u += gains.k2 * (neighbour.state.velocity - own.velocity);
    }
  } else {
    FORMATION_DEMAND(view.self_at_stamps.size() == view.neighbours.size(),
                     view.self_at_stamps.size(), view.neighbours.size());
    for (size_t j = 0; j < view.neighbours.size(); ++j) {
      const ReceivedState& neighbour = view.neighbours[j];
      const PublishedState& then = view.self_at_stamps[j];
      u += gains.k1 *
           ((neighbour.state.position - neighbour.offset) - (then.position - view.self.offset));
      u += gains.k2 * (neighbour.state.velocity - then.velocity);
    }
  }
  u -= gains.k3 * own.acceleration;
  if (view.target_velocity) u -= gains.k4 * (own.velocity - *view.target_velocity);
  return u;
}

}  // namespace formation
