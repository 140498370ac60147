#pragma once
// AndersonAcceleration: type-II Anderson acceleration of a fixed-point
// iteration s ← G(s) (Walker & Ni 2011), as used for ADMM by Zhang, Peng,
// Ouyang and Deng, "Accelerating ADMM for Efficient Simulation and
// Optimization" (2019). Beyond the paper's solver (§4.2.4).
//
// With f_k = G(s_k) − s_k and the last m differences ΔG, ΔF, the next state is
//   s_{k+1} = G(s_k) − ΔG·θ,   θ = argmin ‖f_k − ΔF·θ‖.
// The differences live in a ring buffer (in float: they are only used to
// choose θ and to combine steps, and halving them halves the history's
// memory and the step's traffic) and their Gram matrix gains one row per
// step, so a step streams the history once: for the state of an ADMM
// iteration (positions and duals, ~0.5M doubles at 15k vertices) the vector
// kernels, not the m × m solve, are the cost, and they run in parallel.
//
// The safeguard (fall back to the plain step when the residual grows) is
// decided in step(), whose one pass also measures the residual; the caller
// reruns G.

#include <Eigen/Core>

#include <limits>
#include <vector>

namespace wm {

class AndersonAcceleration {
 public:
  static constexpr int kMaxMemory = 8;

  // dim: the state's size; memory m in [1, kMaxMemory]; threads ≤ 0: OpenMP's default.
  AndersonAcceleration(Eigen::Index dim, int memory, int threads = 0);

  // Forgets the history and takes s as the current state s_k.
  void restart(const Eigen::VectorXd& s);

  struct Step {
    double residual = 0;        // ‖G(s_k) − s_k‖²
    bool extrapolated = false;  // s_{k+1} is not the plain step G(s_k)
    bool refused = false;       // the safeguard refused s_k (below)
  };

  // Records g = G(s_k) and overwrites it with s_{k+1} (accelerated when there
  // is history and the least-squares problem is well posed; else g itself,
  // the plain step). The residual ‖G(s_k) − s_k‖² is measured in the same
  // pass over the state. The safeguard: when it exceeds `refuseAbove` (the
  // caller's residual of the last state it accepted, after an extrapolated
  // s_k), s_k is refused: g becomes G(s_{k−1}), the plain step taken
  // before, and the history starts again from it; the caller runs G on it.
  Step step(Eigen::VectorXd& g, double refuseAbove = std::numeric_limits<double>::infinity());

  // Replaces entries [offset, offset + count) of the state last handed out,
  // for a caller that corrects the extrapolated state (e.g. a collision
  // projection) before running G on it.
  void overwriteCurrent(Eigen::Index offset, const double* values, Eigen::Index count);

  // G(s) of the last step: the plain step the safeguard returns to.
  const Eigen::VectorXd& lastPlainStep() const { return prevG_; }
  Eigen::Index dimension() const { return dim_; }
  int memory() const { return memory_; }
  int threads() const { return threads_; }
  bool hasLastPlainStep() const { return havePrev_; }
  int stored() const { return stored_; }

 private:
  Eigen::Index dim_;
  int memory_, threads_;
  Eigen::VectorXd current_;            // s_k (the state last handed out)
  Eigen::VectorXd prevG_, prevF_;      // G(s_{k−1}), f_{k−1}
  bool havePrev_ = false;
  std::vector<Eigen::VectorXf> dG_, dF_;  // ΔG, ΔF in float: at 230k vertices m = 5 of each is 300 MB instead of 600
  Eigen::MatrixXd gram_;               // ΔFᵀΔF over the stored columns
  int stored_ = 0, head_ = 0;
};

}  // namespace wm
