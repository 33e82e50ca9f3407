#include "analysis/delay_system.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "analysis/dense_eigen.h"
#include "analysis/eigen_solvers.h"
#include "base/errors.h"

namespace formation {
namespace {

void CheckConsensusPreconditions(const Topology& topology, const Gains& gains, int min_n) {
  const int n = topology.size();
  if (n < min_n) {
    throw std::invalid_argument("consensus system: need at least " + std::to_string(min_n) +
                                " drones, got " + std::to_string(n));
  }
  if (static_cast<int>(topology.informed.size()) != n) {
    throw std::invalid_argument("consensus system: informed has " +
                                std::to_string(topology.informed.size()) + " entries, expected " +
                                std::to_string(n));
  }
  for (int i = 0; i < n; ++i) {
    for (int j : topology.neighbours[i]) {
      if (j < 0 || j >= n || j == i) {
        throw std::invalid_argument("consensus system: drone " + std::to_string(i) +
                                    " has invalid neighbour " + std::to_string(j));
      }
    }
  }
  for (double k : gains.AsArray()) {
    if (!std::isfinite(k)) throw std::invalid_argument("consensus system: non-finite gain");
  }
}

// The acceleration rows' blocks: -(k2 L + k4 H) and -k3 I.
Eigen::MatrixXd VelocityFeedback(const Topology& topology, const Gains& gains) {
  return -(gains.k2 * InNeighbourLaplacian(topology) + gains.k4 * InformedMatrix(topology));
}

std::string Describe(const nlohmann::json& value) {
  std::string text = value.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return std::string(value.type_name()) + " " + text;
}

Eigen::MatrixXd MatrixField(const nlohmann::json& json, const char* key,
                            const std::string& source) {
  const std::string where = source + ": field \"" + key + "\"";
  if (!json.contains(key)) {
    throw InputError(where + " is missing; expected a square matrix as an array of rows");
  }
  const nlohmann::json& rows = json.at(key);
  if (!rows.is_array() || rows.empty()) {
    throw InputError(where + ": expected a non-empty array of rows, got " + Describe(rows));
  }
  const int num_rows = static_cast<int>(rows.size());
  int num_cols = -1;
  Eigen::MatrixXd matrix;
  for (int i = 0; i < num_rows; ++i) {
    const nlohmann::json& row = rows[i];
    const std::string row_where = where + " row " + std::to_string(i);
    if (!row.is_array() || row.empty()) {
      throw InputError(row_where + ": expected a non-empty array of numbers, got " + Describe(row));
    }
    if (num_cols < 0) {
      num_cols = static_cast<int>(row.size());
      matrix.resize(num_rows, num_cols);
    } else if (static_cast<int>(row.size()) != num_cols) {
      throw InputError(row_where + ": has " + std::to_string(row.size()) + " entries, expected " +
                       std::to_string(num_cols) + " like row 0");
    }
    for (int j = 0; j < num_cols; ++j) {
      if (!row[j].is_number()) {
        throw InputError(row_where + " entry " + std::to_string(j) + ": expected a number, got " +
                         Describe(row[j]));
      }
      const double value = row[j].get<double>();
      if (!std::isfinite(value)) {
        throw InputError(row_where + " entry " + std::to_string(j) +
                         ": expected a finite number, got " + row[j].dump());
      }
      matrix(i, j) = value;
    }
  }
  return matrix;
}

}  // namespace

DelaySystem FullConsensusSystem(const Topology& topology, const Gains& gains) {
  CheckConsensusPreconditions(topology, gains, 1);
  const int n = topology.size();
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  DelaySystem system{Eigen::MatrixXd::Zero(3 * n, 3 * n), Eigen::MatrixXd::Zero(3 * n, 3 * n)};
  system.A.block(0, n, n, n) = identity;
  system.A.block(n, 2 * n, n, n) = identity;
  system.B.block(2 * n, 0, n, n) = -gains.k1 * InNeighbourLaplacian(topology);
  system.B.block(2 * n, n, n, n) = VelocityFeedback(topology, gains);
  system.B.block(2 * n, 2 * n, n, n) = -gains.k3 * identity;
  return system;
}

DelaySystem ReducedConsensusSystem(const Topology& topology, const Gains& gains) {
  CheckConsensusPreconditions(topology, gains, 2);
  const int n = topology.size();
  const int m = 3 * n - 1;
  // z = [delta (n-1); v (n); a (n)].
  const int v0 = n - 1;
  const int a0 = 2 * n - 1;
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(n - 1, n);  // delta = E xt
  e.col(0).setConstant(-1.0);
  e.rightCols(n - 1).setIdentity();
  const Eigen::MatrixXd laplacian = InNeighbourLaplacian(topology);
  DelaySystem system{Eigen::MatrixXd::Zero(m, m), Eigen::MatrixXd::Zero(m, m)};
  system.A.block(0, v0, n - 1, n) = e;
  system.A.block(v0, a0, n, n).setIdentity();
  system.B.block(a0, 0, n, n - 1) = -gains.k1 * laplacian.rightCols(n - 1);  // -k1 L S
  system.B.block(a0, v0, n, n) = VelocityFeedback(topology, gains);
  system.B.block(a0, a0, n, n) = -gains.k3 * Eigen::MatrixXd::Identity(n, n);
  return system;
}

double SpectralAbscissa(const DelaySystem& system) {
  int info = 0;
  const Eigen::VectorXcd eig = DenseEigenvalues(Eigen::MatrixXd(system.A + system.B), &info);
  if (info == 0) return eig.real().maxCoeff();
  return EigenEigenvalues(Eigen::MatrixXd(system.A + system.B)).real().maxCoeff();
}

bool StableWithoutDelay(const DelaySystem& system) {
  return SpectralAbscissa(system) < -1e-9 * (1.0 + (system.A + system.B).norm());
}

void ValidateDelaySystem(const DelaySystem& system, const std::string& source) {
  if (system.A.size() == 0) throw InputError(source + ": field \"A\" is empty");
  if (system.A.rows() != system.A.cols()) {
    throw InputError(source + ": field \"A\": expected a square matrix, got " +
                     std::to_string(system.A.rows()) + "x" + std::to_string(system.A.cols()));
  }
  if (system.B.rows() != system.A.rows() || system.B.cols() != system.A.cols()) {
    throw InputError(source + ": field \"B\": expected " + std::to_string(system.A.rows()) + "x" +
                     std::to_string(system.A.cols()) + " like \"A\", got " +
                     std::to_string(system.B.rows()) + "x" + std::to_string(system.B.cols()));
  }
  if (!system.A.allFinite()) throw InputError(source + ": field \"A\" has non-finite entries");
  if (!system.B.allFinite()) throw InputError(source + ": field \"B\" has non-finite entries");
}

DelaySystem DelaySystemFromJson(const nlohmann::json& json, const std::string& source) {
  if (!json.is_object()) {
    throw InputError(source + ": expected an object {\"A\": [[...]], \"B\": [[...]]}, got " +
                     Describe(json));
  }
  DelaySystem system{MatrixField(json, "A", source), MatrixField(json, "B", source)};
  ValidateDelaySystem(system, source);
  return system;
}

DelaySystem LoadDelaySystemJson(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InputError(path + ": cannot open the delay-system file");
  std::stringstream text;
  text << file.rdbuf();
  nlohmann::json json;
  try {
    json = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::out_of_range& error) {  // e.g. 1e999
    throw InputError(path +
                     ": a number is out of range (expected finite numbers): " + error.what());
  } catch (const nlohmann::json::exception& error) {
    throw InputError(path + ": not valid JSON: " + error.what());
  }
  return DelaySystemFromJson(json, path);
}

}  // namespace formation
