// Nelder-Mead on a box: the derivative-free minimiser of the design's searches over log k
// (decay_search.h: the spectral abscissa; gain_design.h: the small-gain certificate).
//
// Standard coefficients (reflection 1, expansion 2, contraction 1/2, shrink 1/2); trial points
// are projected onto [lo, hi]^4. The first simplex is u0 plus `step` along each axis (minus step
// where plus would leave the box). When the simplex collapses (largest vertex distance from the
// best, per coordinate, below collapse_diameter) it either restarts around the best point seen
// with twice the step (at most 4), or the search ends, as restarts allows.
#ifndef FORMATION_SRC_DESIGN_NELDER_MEAD_H_
#define FORMATION_SRC_DESIGN_NELDER_MEAD_H_

#include <array>
#include <functional>
#include <limits>

namespace formation {

using Point4 = std::array<double, 4>;

struct NelderMeadOptions {
  double lo = -std::numeric_limits<double>::infinity();  // the box, per coordinate
  double hi = std::numeric_limits<double>::infinity();
  double step = 0.5;
  double collapse_diameter = 1e-6;
  int restarts = std::numeric_limits<int>::max();  // after this many collapses: stop
};

struct NelderMeadResult {
  Point4 best{};  // the best point evaluated
  double best_value = std::numeric_limits<double>::infinity();
  int evaluations = 0;
  bool collapsed = false;  // ended by a collapse with no restart left
};

// Minimises f from u0 (projected onto the box) until done() (checked before every step) or the
// collapse rule ends it.
NelderMeadResult MinimiseNelderMead(const std::function<double(const Point4&)>& f, Point4 u0,
                                    const NelderMeadOptions& options,
                                    const std::function<bool()>& done);

}  // namespace formation

#endif  // FORMATION_SRC_DESIGN_NELDER_MEAD_H_
