#include "analysis/sdp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <new>
#include <stdexcept>

extern "C" {
#include <csdp/declarations.h>
}

#include "analysis/blas_threads.h"

namespace formation {

AffineSymmetricMatrix::AffineSymmetricMatrix(int size, bool diagonal)
    : size_(size), diagonal_(diagonal || size == 1) {
  if (size < 1) throw std::invalid_argument("AffineSymmetricMatrix: size must be >= 1");
}

void AffineSymmetricMatrix::Add(int var, int row, int col, double value) {
  if (row > col) std::swap(row, col);
  if (row < 0 || col >= size_) throw std::invalid_argument("AffineSymmetricMatrix: index range");
  if (var < LmiEntry::kConstant) throw std::invalid_argument("AffineSymmetricMatrix: bad var");
  if (diagonal_ && row != col) {
    throw std::invalid_argument("AffineSymmetricMatrix: off-diagonal entry in a diagonal block");
  }
  if (!std::isfinite(value)) throw std::invalid_argument("AffineSymmetricMatrix: non-finite");
  if (value == 0.0) return;
  entries_.push_back({var, row, col, value});
  merged_ = false;
}

void AffineSymmetricMatrix::AddIdentity(int var, double value) {
  for (int i = 0; i < size_; ++i) Add(var, i, i, value);
}

const std::vector<LmiEntry>& AffineSymmetricMatrix::entries() const {
  if (!merged_) {
    std::sort(entries_.begin(), entries_.end(), [](const LmiEntry& a, const LmiEntry& b) {
      if (a.var != b.var) return a.var < b.var;
      if (a.col != b.col) return a.col < b.col;
      return a.row < b.row;
    });
    std::vector<LmiEntry> merged;
    merged.reserve(entries_.size());
    for (const LmiEntry& e : entries_) {
      if (!merged.empty() && merged.back().var == e.var && merged.back().row == e.row &&
          merged.back().col == e.col) {
        merged.back().value += e.value;
      } else {
        merged.push_back(e);
      }
    }
    merged.erase(std::remove_if(merged.begin(), merged.end(),
                                [](const LmiEntry& e) { return e.value == 0.0; }),
                 merged.end());
    entries_ = std::move(merged);
    merged_ = true;
  }
  return entries_;
}

Eigen::MatrixXd AffineSymmetricMatrix::Evaluate(const Eigen::VectorXd& y) const {
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(size_, size_);
  for (const LmiEntry& e : entries()) {
    const double coefficient = e.var == LmiEntry::kConstant ? 1.0 : y(e.var);
    f(e.row, e.col) += coefficient * e.value;
    if (e.row != e.col) f(e.col, e.row) += coefficient * e.value;
  }
  return f;
}

int AffineSymmetricMatrix::MaxVar() const {
  int max_var = -1;
  for (const LmiEntry& e : entries()) max_var = std::max(max_var, e.var);
  return max_var;
}

std::string ToString(SdpStatus status) {
  switch (status) {
    case SdpStatus::kSolved:
      return "solved";
    case SdpStatus::kReducedAccuracy:
      return "reduced_accuracy";
    case SdpStatus::kInfeasible:
      return "infeasible";
    case SdpStatus::kUnbounded:
      return "unbounded";
    case SdpStatus::kFailed:
      return "failed";
    case SdpStatus::kStoppedEarly:
      return "stopped_early";
  }
  return "unknown";
}

namespace {

std::mutex csdp_mutex;

// The running solve's early-stop hook (guarded by csdp_mutex).
struct ExitHook {
  const std::function<bool(const Eigen::VectorXd&)>* stop_early = nullptr;
  bool stopped = false;
  std::exception_ptr error;
};
ExitHook exit_hook;

template <typename T>
T* Allocate(size_t count) {
  // CSDP frees these with free(): allocate with malloc.
  void* memory = std::calloc(count, sizeof(T));
  if (memory == nullptr) throw std::bad_alloc();
  return static_cast<T*>(memory);
}

void Validate(const SdpProblem& problem) {
  if (problem.num_vars < 1) throw std::invalid_argument("SolveSdp: no decision variables");
  if (problem.objective.size() != problem.num_vars) {
    throw std::invalid_argument("SolveSdp: objective size != num_vars");
  }
  if (!problem.objective.allFinite()) throw std::invalid_argument("SolveSdp: objective");
  if (problem.blocks.empty()) throw std::invalid_argument("SolveSdp: no blocks");
  std::vector<bool> used(problem.num_vars, false);
  for (const AffineSymmetricMatrix& block : problem.blocks) {
    for (const LmiEntry& e : block.entries()) {
      if (e.var >= problem.num_vars) throw std::invalid_argument("SolveSdp: var out of range");
      if (e.var >= 0) used[e.var] = true;
    }
  }
  for (int k = 0; k < problem.num_vars; ++k) {
    if (!used[k]) {
      throw std::invalid_argument("SolveSdp: variable " + std::to_string(k) +
                                  " appears in no block");
    }
  }
}

// Everything sdp() needs besides the problem, allocated and freed like easy_sdp() does.
struct Workspace {
  blockmatrix work1{}, work2{}, work3{}, bestx{}, bestz{}, cholxinv{}, cholzinv{}, zi{}, dz{}, dx{};
  std::vector<double> workvec[8], diag_o, rhs, dy, dy1, fp, besty, o;
  std::vector<sparseblock*> byblocks;
  constraintmatrix fill{nullptr};
  bool have_fill = false;

  Workspace(int n, int k, const blockmatrix& c) {
    alloc_mat(c, &work1);
    alloc_mat(c, &work2);
    alloc_mat(c, &work3);
    alloc_mat_packed(c, &bestx);
    alloc_mat_packed(c, &bestz);
    alloc_mat_packed(c, &cholxinv);
    alloc_mat_packed(c, &cholzinv);
    alloc_mat(c, &zi);
    alloc_mat(c, &dz);
    alloc_mat(c, &dx);
    const size_t big = static_cast<size_t>(std::max(n, k)) + 1;
    for (auto& v : workvec) v.assign(big, 0.0);
    diag_o.assign(big, 0.0);
    rhs.assign(k + 1, 0.0);
    dy.assign(k + 1, 0.0);
    dy1.assign(k + 1, 0.0);
    fp.assign(k + 1, 0.0);
    besty.assign(k + 1, 0.0);
    const size_t ldam = (k % 2 == 0) ? k + 1 : k;
    o.assign(ldam * ldam, 0.0);
    byblocks.assign(c.nblocks + 1, nullptr);
  }
  ~Workspace() {
    free_mat(work1);
    free_mat(work2);
    free_mat(work3);
    free_mat_packed(bestx);
    free_mat_packed(bestz);
    free_mat_packed(cholxinv);
    free_mat_packed(cholzinv);
    free_mat(zi);
    free_mat(dz);
    free_mat(dx);
    if (have_fill) {
      sparseblock* p = fill.blocks;
      while (p != nullptr) {
        free(p->entries);
        free(p->iindices);
        free(p->jindices);
        sparseblock* old = p;
        p = p->next;
        free(old);
      }
    }
  }
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;
};

// The problem in CSDP's data structures; freed with free_prob().
struct CsdpProblem {
  int n = 0;  // total matrix dimension
  int k = 0;  // number of constraints (= decision variables)
  blockmatrix c{};
  double* a = nullptr;
  constraintmatrix* constraints = nullptr;
  blockmatrix x{}, z{};
  double* y = nullptr;

  ~CsdpProblem() {
    // free_prob frees C, a, constraints, X, y, Z; X/y/Z may still be empty.
    free_prob(n, k, c, a, constraints, x, y, z);
  }
};

void BuildCsdpProblem(const SdpProblem& problem, CsdpProblem* out) {
  const int num_blocks = static_cast<int>(problem.blocks.size());
  out->k = problem.num_vars;
  out->c.nblocks = num_blocks;
  out->c.blocks = Allocate<blockrec>(num_blocks + 1);
  out->n = 0;
  for (int b = 1; b <= num_blocks; ++b) {
    const AffineSymmetricMatrix& block = problem.blocks[b - 1];
    blockrec& rec = out->c.blocks[b];
    rec.blocksize = block.size();
    out->n += block.size();
    if (block.diagonal()) {
      rec.blockcategory = DIAG;
      rec.data.vec = Allocate<double>(block.size() + 1);
    } else {
      rec.blockcategory = MATRIX;
      rec.data.mat = Allocate<double>(static_cast<size_t>(block.size()) * block.size());
    }
  }
  out->a = Allocate<double>(out->k + 1);
  for (int i = 1; i <= out->k; ++i) out->a[i] = problem.objective(i - 1);
  out->constraints = Allocate<constraintmatrix>(out->k + 1);  // calloc: blocks = NULL

  // C = -F0; the constraint blocks A_k = F_k, as linked lists (one sparseblock per block in
  // which y_k appears). Blocks are visited in reverse so each list ends up in block order.
  for (int b = num_blocks; b >= 1; --b) {
    const AffineSymmetricMatrix& block = problem.blocks[b - 1];
    const std::vector<LmiEntry>& entries = block.entries();
    blockrec& rec = out->c.blocks[b];
    const int size = block.size();
    size_t e = 0;
    for (; e < entries.size() && entries[e].var == LmiEntry::kConstant; ++e) {
      const LmiEntry& entry = entries[e];
      if (rec.blockcategory == DIAG) {
        rec.data.vec[entry.row + 1] = -entry.value;
      } else {
        rec.data.mat[ijtok(entry.row + 1, entry.col + 1, size)] = -entry.value;
        rec.data.mat[ijtok(entry.col + 1, entry.row + 1, size)] = -entry.value;
      }
    }
    while (e < entries.size()) {
      const int var = entries[e].var;
      size_t end = e;
      while (end < entries.size() && entries[end].var == var) ++end;
      const int count = static_cast<int>(end - e);
      sparseblock* sb = Allocate<sparseblock>(1);
      sb->entries = Allocate<double>(count + 1);
      sb->iindices = Allocate<int>(count + 1);
      sb->jindices = Allocate<int>(count + 1);
      sb->numentries = count;
      sb->blocknum = b;
      sb->blocksize = size;
      sb->constraintnum = var + 1;
      sb->issparse = 1;
      for (int q = 1; q <= count; ++q) {
        const LmiEntry& entry = entries[e + q - 1];
        sb->iindices[q] = entry.row + 1;
        sb->jindices[q] = entry.col + 1;
        sb->entries[q] = entry.value;
      }
      sb->next = out->constraints[var + 1].blocks;
      sb->nextbyblock = nullptr;
      out->constraints[var + 1].blocks = sb;
      e = end;
    }
  }
}

// The set-up easy_sdp() does before calling sdp(): sparsity flags, cross links by block,
// byblocks, fill, sorted entries.
void PrepareConstraints(CsdpProblem* p, Workspace* w) {
  const int k = p->k;
  for (int i = 1; i <= k; ++i) {
    for (sparseblock* sb = p->constraints[i].blocks; sb != nullptr; sb = sb->next) {
      const double ne = sb->numentries;
      const double bs = sb->blocksize;
      sb->issparse = ((1.0 * k * k * ne * ne) > 0.125 * (1.0 * k * bs * bs * bs) && ne > 5) ? 0 : 1;
      if (p->c.blocks[sb->blocknum].blockcategory == DIAG) sb->issparse = 1;
      sb->nextbyblock = nullptr;
    }
  }
  // Cross-link each block's sparseblocks across constraints, in constraint order.
  std::vector<sparseblock*> last(p->c.nblocks + 1, nullptr);
  for (int i = 1; i <= k; ++i) {
    for (sparseblock* sb = p->constraints[i].blocks; sb != nullptr; sb = sb->next) {
      if (last[sb->blocknum] == nullptr) {
        w->byblocks[sb->blocknum] = sb;
      } else {
        last[sb->blocknum]->nextbyblock = sb;
      }
      last[sb->blocknum] = sb;
    }
  }
  makefill(k, p->c, p->constraints, &w->fill, w->work1, 0);
  w->have_fill = true;
  sort_entries(k, p->c, p->constraints);
}

}  // namespace

// CSDP's stdout, renamed in our private copy of its archive: a hidden pointer, so that the
// non-PIC archive can link into a shared object (the Python module).
extern "C" {
__attribute__((visibility("hidden"))) std::FILE* formation_csdp_stdout = stdout;
}

// CSDP's user_exit(), renamed in our private copy of its archive (the archive's own no-op
// definition is weakened there). Called by sdp() at the start of every iteration; a return of 2
// or more stops it with "success" (0) and the current iterate.
extern "C" int formation_csdp_user_exit(int /*n*/, int k, blockmatrix /*C*/, double* /*a*/,
                                        double /*dobj*/, double /*pobj*/,
                                        double /*constant_offset*/,
                                        constraintmatrix* /*constraints*/, blockmatrix /*X*/,
                                        double* y, blockmatrix /*Z*/, paramstruc /*params*/) {
  if (exit_hook.stop_early == nullptr || !*exit_hook.stop_early) return 0;
  try {
    const Eigen::VectorXd iterate = Eigen::Map<const Eigen::VectorXd>(y + 1, k);
    if ((*exit_hook.stop_early)(iterate)) {
      exit_hook.stopped = true;
      return 2;
    }
  } catch (...) {
    exit_hook.error = std::current_exception();
    return 2;
  }
  return 0;
}

SdpResult SolveSdp(const SdpProblem& problem, const SdpOptions& options) {
  Validate(problem);
  const auto start = std::chrono::steady_clock::now();
  SdpResult result;
  PinBlasThreads();  // CSDP calls the system BLAS/LAPACK
  std::lock_guard<std::mutex> lock(csdp_mutex);
  CsdpProblem p;
  BuildCsdpProblem(problem, &p);
  initsoln(p.n, p.k, p.c, p.a, p.constraints, &p.x, &p.y, &p.z);
  {
    Workspace w(p.n, p.k, p.c);
    PrepareConstraints(&p, &w);
    paramstruc params;
    params.axtol = options.axtol;
    params.atytol = options.atytol;
    params.objtol = options.objtol;
    params.pinftol = options.pinftol;
    params.dinftol = options.dinftol;
    params.maxiter = options.maxiter;
    params.minstepfrac = options.minstepfrac;
    params.maxstepfrac = options.maxstepfrac;
    params.minstepp = options.minstepp;
    params.minstepd = options.minstepd;
    params.usexzgap = options.usexzgap;
    params.tweakgap = options.tweakgap;
    params.affine = options.affine;
    params.perturbobj = options.perturbobj;
    params.fastmode = options.fastmode;
    double pobj = 0.0;
    double dobj = 0.0;
    exit_hook = ExitHook{&options.stop_early, false, nullptr};
    result.csdp_code =
        sdp(p.n, p.k, p.c, p.a, 0.0, p.constraints, w.byblocks.data(), w.fill, p.x, p.y, p.z,
            w.cholxinv, w.cholzinv, &pobj, &dobj, w.work1, w.work2, w.work3, w.workvec[0].data(),
            w.workvec[1].data(), w.workvec[2].data(), w.workvec[3].data(), w.workvec[4].data(),
            w.workvec[5].data(), w.workvec[6].data(), w.workvec[7].data(), w.diag_o.data(), w.bestx,
            w.besty.data(), w.bestz, w.zi, w.o.data(), w.rhs.data(), w.dz, w.dx, w.dy.data(),
            w.dy1.data(), w.fp.data(), options.printlevel, params);
  }
  const ExitHook hook = exit_hook;
  exit_hook = ExitHook{};
  if (hook.error) std::rethrow_exception(hook.error);
  result.y.resize(p.k);
  for (int i = 0; i < p.k; ++i) result.y(i) = p.y[i + 1];
  result.objective = problem.objective.dot(result.y);
  switch (result.csdp_code) {
    case 0:
      result.status = SdpStatus::kSolved;
      break;
    case 1:
      result.status = SdpStatus::kUnbounded;  // CSDP: primal infeasible = our (dual) unbounded
      break;
    case 2:
      result.status = SdpStatus::kInfeasible;  // CSDP: dual infeasible = our LMIs infeasible
      break;
    case 3:
      result.status = SdpStatus::kReducedAccuracy;
      break;
    default:
      result.status = SdpStatus::kFailed;
  }
  if (hook.stopped) result.status = SdpStatus::kStoppedEarly;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace formation
