#include "analysis/switching_lmi.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace formation {

namespace {

void CheckModes(std::span<const DelaySystem> modes, const std::string& where) {
  if (modes.empty()) throw std::invalid_argument(where + ": need at least one mode");
  for (size_t m = 0; m < modes.size(); ++m) {
    const DelaySystem& mode = modes[m];
    if (mode.A.size() == 0 || mode.A.rows() != mode.A.cols() || mode.B.rows() != mode.A.rows() ||
        mode.B.cols() != mode.A.cols() || !mode.A.allFinite() || !mode.B.allFinite()) {
      throw std::invalid_argument(where + ": mode " + std::to_string(m) +
                                  ": A, B must be square, of one size and finite");
    }
    if (mode.size() != modes[0].size()) {
      throw std::invalid_argument(where + ": mode " + std::to_string(m) + " has state dimension " +
                                  std::to_string(mode.size()) + ", mode 0 has " +
                                  std::to_string(modes[0].size()));
    }
  }
}

// The margin SDP's first block (-Omega - t I, block diagonal with `count` blocks of `size`) as
// `count` separate blocks: the same SDP with CSDP's block structure.
void SplitOmegaBlock(int count, int size, SdpProblem* sdp) {
  std::vector<AffineSymmetricMatrix> blocks;
  blocks.reserve(sdp->blocks.size() - 1 + count);
  for (int m = 0; m < count; ++m) blocks.emplace_back(size);
  for (const LmiEntry& e : sdp->blocks.front().entries()) {
    const int m = e.row / size;
    if (e.col / size != m) throw std::logic_error("SplitOmegaBlock: entry off the diagonal blocks");
    blocks[m].Add(e.var, e.row - m * size, e.col - m * size, e.value);
  }
  for (size_t b = 1; b < sdp->blocks.size(); ++b) blocks.push_back(std::move(sdp->blocks[b]));
  sdp->blocks = std::move(blocks);
}

}  // namespace

std::string ToString(SwitchingLmiStatus status) {
  switch (status) {
    case SwitchingLmiStatus::kCertified:
      return "certified";
    case SwitchingLmiStatus::kNotCertified:
      return "not_certified";
    case SwitchingLmiStatus::kSolverFailed:
      return "solver_failed";
  }
  return "unknown";
}

HomogeneousLmi SwitchingTheorem2Omega(std::span<const DelaySystem> modes, double t) {
  CheckModes(modes, "SwitchingTheorem2Omega");
  const int block = 2 * modes[0].size();
  const int count = static_cast<int>(modes.size());
  HomogeneousLmi joint;
  for (int m = 0; m < count; ++m) {
    HomogeneousLmi lmi = Theorem2Omega(modes[m], t);  // variables P, Rt: the same for every mode
    if (m == 0) {
      joint.vars = lmi.vars;
      joint.positive = lmi.positive;
      joint.omega = AffineSymmetricMatrix(block * count);
    }
    for (const LmiEntry& e : lmi.omega.entries()) {
      joint.omega.Add(e.var, e.row + m * block, e.col + m * block, e.value);
    }
  }
  return joint;
}

SwitchingLmiResult SolveSwitchingLmi(std::span<const DelaySystem> modes, double t,
                                     const SdpOptions& options) {
  CheckModes(modes, "SolveSwitchingLmi");
  if (!(t > 0.0) || !std::isfinite(t)) {
    throw std::invalid_argument("SolveSwitchingLmi: need T > 0 finite");
  }
  const auto start = std::chrono::steady_clock::now();
  const int count = static_cast<int>(modes.size());
  const HomogeneousLmi lmi = SwitchingTheorem2Omega(modes, t);
  MarginSdp margin_sdp = BuildMarginSdp(lmi);
  SplitOmegaBlock(count, 2 * modes[0].size(), &margin_sdp.sdp);
  auto matrices_of = [&](const Eigen::VectorXd& y) {
    LyapunovMatrices m;
    m.P = lmi.vars.Value(0, y);
    m.R = t * lmi.vars.Value(1, y);  // R = T Rt
    return m;
  };
  // The verdict on shared matrices: every mode's dense check, and the smallest margin.
  auto judge = [&](const LyapunovMatrices& matrices, SwitchingLmiResult* result) {
    result->mode_checks.clear();
    result->normalized_margin = std::numeric_limits<double>::infinity();
    bool all_certified = true;
    result->reason.clear();
    for (int m = 0; m < count; ++m) {
      CertificateCheck check = CheckCertificate(modes[m], DelayLmi::kTheorem2, t, 0.0, matrices);
      result->normalized_margin = std::min(result->normalized_margin, check.normalized_margin);
      if (!check.certified && all_certified) {
        result->reason = "mode " + std::to_string(m) + ": " + check.reason;
      }
      all_certified = all_certified && check.certified;
      result->mode_checks.push_back(std::move(check));
    }
    if (all_certified && !(result->normalized_margin > kMarginTolerance)) {
      result->reason = "margin " + std::to_string(result->normalized_margin) + " below tolerance";
    }
    return all_certified && result->normalized_margin > kMarginTolerance;
  };
  SdpOptions sdp_options = options;
  sdp_options.stop_early = [&](const Eigen::VectorXd& sdp_y) {
    if (!(margin_sdp.Margin(sdp_y) > kMarginTolerance)) return false;
    SwitchingLmiResult candidate;
    return judge(matrices_of(margin_sdp.FullY(sdp_y)), &candidate);
  };
  const SdpResult sdp = SolveSdp(margin_sdp.sdp, sdp_options);
  SwitchingLmiResult result;
  result.t = t;
  result.sdp_status = sdp.status;
  result.margin = margin_sdp.Margin(sdp.y);
  result.matrices = matrices_of(margin_sdp.FullY(sdp.y));
  if (judge(result.matrices, &result)) {
    result.status = SwitchingLmiStatus::kCertified;
  } else {
    result.status = sdp.status == SdpStatus::kFailed ? SwitchingLmiStatus::kSolverFailed
                                                     : SwitchingLmiStatus::kNotCertified;
    result.reason += " (solver: " + ToString(sdp.status) + ")";
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::vector<DelaySystem> SwitchingConsensusModes(std::span<const Topology> topologies,
                                                 const Gains& gains) {
  if (topologies.empty()) {
    throw std::invalid_argument("SwitchingConsensusModes: need at least one topology");
  }
  std::vector<DelaySystem> modes;
  modes.reserve(topologies.size());
  for (size_t m = 0; m < topologies.size(); ++m) {
    if (topologies[m].size() != topologies[0].size()) {
      throw std::invalid_argument("SwitchingConsensusModes: topology " + std::to_string(m) +
                                  " has " + std::to_string(topologies[m].size()) +
                                  " drones, topology 0 has " +
                                  std::to_string(topologies[0].size()));
    }
    modes.push_back(ReducedConsensusSystem(topologies[m], gains));
  }
  return modes;
}

SwitchingLmiResult SolveSwitchingConsensusLmi(std::span<const Topology> topologies,
                                              const Gains& gains, double t,
                                              const SdpOptions& options) {
  const std::vector<DelaySystem> modes = SwitchingConsensusModes(topologies, gains);
  return SolveSwitchingLmi(modes, t, options);
}

TmaxResult FindSwitchingTmax(std::span<const DelaySystem> modes, const TmaxOptions& options) {
  CheckModes(modes, "FindSwitchingTmax");
  double scale = 0.0;
  for (const DelaySystem& mode : modes) {
    if (!StableWithoutDelay(mode)) {
      TmaxResult result;
      result.status = TmaxStatus::kUnstableWithoutDelay;
      result.rejected_s = 0.0;
      return result;
    }
    scale = std::max(scale, mode.A.norm() + mode.B.norm());  // Frobenius >= spectral
  }
  auto oracle = [&](double t) {
    const SwitchingLmiResult solution = SolveSwitchingLmi(modes, t, options.sdp);
    TmaxTrial trial;
    trial.margin = solution.margin;
    trial.certified = solution.certified();
    trial.solver_failed = solution.status == SwitchingLmiStatus::kSolverFailed;
    return trial;
  };
  return SearchTmax(oracle, options, scale > 0.0 ? 1.0 / scale : 1.0);
}

}  // namespace formation
