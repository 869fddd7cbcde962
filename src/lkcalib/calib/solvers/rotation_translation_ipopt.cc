#include "lkcalib/calib/solvers/rotation_translation_ipopt.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <mutex>
#include <string>

#include "lkcalib/calib/pose_compression.h"
#include "lkcalib/calib/solvers/linear.h"

namespace lkcalib {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// h = [h11 h12 h13 h21 h22 h23 h31 h32 h33] (row-major H); column k of H, h_k, is the
// entries k, 3 + k, 6 + k.
constexpr Index kColumn1[3] = {0, 3, 6};
constexpr Index kColumn2[3] = {1, 4, 7};

// f(h) = (||A h - b||^2 + constant) * scale, the sum of squared residuals of Eq. (5)
// in its compressed form (pose_compression.h),
// divided by its value at the start, so that Ipopt's tolerances are relative ones
// whatever the size and noise of the data.
class ConstrainedHProblem : public Ipopt::TNLP {
 public:
  ConstrainedHProblem(const std::vector<PoseObservation>& observations,
                      const RigidTransform& initial)
      : initial_(initial) {
    // The residual form ||A h - b||^2 + constant, not h^T Q h - 2 c^T h + s, whose
    // cancellation would limit the objective to ~1e-12 relative precision.
    system_ = BuildLinearSystem(observations);
    num_points_ = CountPoints(observations);
    quadratic_ = system_.matrix.transpose() * system_.matrix;
    constant_ = 0.0;
    for (const PoseObservation& pose : observations) constant_ += CompressPose(pose).constant;
    // Floor: a start that is already exact (mean squared residual 1e-20 m^2) stays finite.
    scale_ = 1.0 / std::max(SumOfSquares(StartingH()), 1e-20 * num_points_);
  }

  double SumOfSquares(const Eigen::Matrix<double, 9, 1>& h) const {
    return (system_.matrix * h - system_.rhs).squaredNorm() + constant_;
  }

  Eigen::Matrix<double, 9, 1> StartingH() const {
    Eigen::Matrix<double, 9, 1> h;
    for (int row = 0; row < 3; ++row) {
      h(3 * row + 0) = initial_.rotation(row, 0);
      h(3 * row + 1) = initial_.rotation(row, 1);
      h(3 * row + 2) = initial_.translation(row);
    }
    return h;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = 9;
    m = 3;
    nnz_jac_g = 3 + 3 + 6;
    nnz_h_lag = 45;  // dense lower triangle of the 9x9 Hessian
    index_style = TNLP::C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = -2e19;
      x_u[i] = 2e19;
    }
    // g = (|h1|^2, |h2|^2, h1 . h2) = (1, 1, 0)
    const Number targets[3] = {1.0, 1.0, 0.0};
    for (Index k = 0; k < m; ++k) g_l[k] = g_u[k] = targets[k];
    return true;
  }

  bool get_starting_point(Index /*n*/, bool init_x, Number* x, bool init_z, Number* /*z_L*/,
                          Number* /*z_U*/, Index /*m*/, bool init_lambda,
                          Number* /*lambda*/) override {
    if (!init_x || init_z || init_lambda) return false;
    Eigen::Map<Eigen::Matrix<double, 9, 1>> start(x);
    start = StartingH();
    return true;
  }

  bool eval_f(Index /*n*/, const Number* x, bool /*new_x*/, Number& obj_value) override {
    const Eigen::Map<const Eigen::Matrix<double, 9, 1>> h(x);
    obj_value = SumOfSquares(h) * scale_;
    return true;
  }

  bool eval_grad_f(Index /*n*/, const Number* x, bool /*new_x*/, Number* grad_f) override {
    const Eigen::Map<const Eigen::Matrix<double, 9, 1>> h(x);
    Eigen::Map<Eigen::Matrix<double, 9, 1>> gradient(grad_f);
    gradient = 2.0 * scale_ * (system_.matrix.transpose() * (system_.matrix * h - system_.rhs));
    return true;
  }

  bool eval_g(Index /*n*/, const Number* x, bool /*new_x*/, Index /*m*/, Number* g) override {
    g[0] = g[1] = g[2] = 0.0;
    for (int k = 0; k < 3; ++k) {
      g[0] += x[kColumn1[k]] * x[kColumn1[k]];
      g[1] += x[kColumn2[k]] * x[kColumn2[k]];
      g[2] += x[kColumn1[k]] * x[kColumn2[k]];
    }
    return true;
  }

  bool eval_jac_g(Index /*n*/, const Number* x, bool /*new_x*/, Index /*m*/, Index /*nele_jac*/,
                  Index* i_row, Index* j_col, Number* values) override {
    if (values == nullptr) {
      Index e = 0;
      for (int k = 0; k < 3; ++k, ++e) {
        i_row[e] = 0;
        j_col[e] = kColumn1[k];
      }
      for (int k = 0; k < 3; ++k, ++e) {
        i_row[e] = 1;
        j_col[e] = kColumn2[k];
      }
      for (int k = 0; k < 3; ++k, ++e) {
        i_row[e] = 2;
        j_col[e] = kColumn1[k];
      }
      for (int k = 0; k < 3; ++k, ++e) {
        i_row[e] = 2;
        j_col[e] = kColumn2[k];
      }
      return true;
    }
    Index e = 0;
    for (int k = 0; k < 3; ++k) values[e++] = 2.0 * x[kColumn1[k]];
    for (int k = 0; k < 3; ++k) values[e++] = 2.0 * x[kColumn2[k]];
    for (int k = 0; k < 3; ++k) values[e++] = x[kColumn2[k]];
    for (int k = 0; k < 3; ++k) values[e++] = x[kColumn1[k]];
    return true;
  }

  bool eval_h(Index /*n*/, const Number* /*x*/, bool /*new_x*/, Number obj_factor, Index /*m*/,
              const Number* lambda, bool /*new_lambda*/, Index /*nele_hess*/, Index* i_row,
              Index* j_col, Number* values) override {
    Index e = 0;
    for (Index row = 0; row < 9; ++row) {
      for (Index col = 0; col <= row; ++col, ++e) {
        if (values == nullptr) {
          i_row[e] = row;
          j_col[e] = col;
          continue;
        }
        double value = obj_factor * 2.0 * quadratic_(row, col) * scale_;
        // |h1|^2 and |h2|^2 contribute 2 lambda on their diagonals; h1 . h2 couples
        // entry k of h1 with entry k of h2 (the pairs (3k, 3k + 1)).
        if (row == col && row % 3 == 0) value += 2.0 * lambda[0];
        if (row == col && row % 3 == 1) value += 2.0 * lambda[1];
        if (row % 3 == 1 && col == row - 1) value += lambda[2];
        values[e] = value;
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index /*n*/, const Number* x,
                         const Number* /*z_L*/, const Number* /*z_U*/, Index /*m*/,
                         const Number* /*g*/, const Number* /*lambda*/, Number obj_value,
                         const Ipopt::IpoptData* /*ip_data*/,
                         Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    status_ = status;
    solution_ = Eigen::Map<const Eigen::Matrix<double, 9, 1>>(x);
    objective_ = obj_value;
  }

  Ipopt::SolverReturn status() const { return status_; }
  const Eigen::Matrix<double, 9, 1>& solution() const { return solution_; }
  double sum_of_squares() const { return objective_ / scale_; }

 private:
  RigidTransform initial_;
  int num_points_ = 1;
  LinearSystem system_;
  Eigen::Matrix<double, 9, 9> quadratic_;  // A^T A, for the Hessian
  double constant_ = 0.0;
  double scale_ = 1.0;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  Eigen::Matrix<double, 9, 1> solution_ = Eigen::Matrix<double, 9, 1>::Zero();
  double objective_ = 0.0;
};

std::string StatusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Ipopt: optimal solution found";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Ipopt: solved to acceptable level";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Ipopt: maximum iterations exceeded";
    case Ipopt::Infeasible_Problem_Detected:
      return "Ipopt: infeasible problem";
    case Ipopt::Restoration_Failed:
      return "Ipopt: restoration failed";
    default:
      return "Ipopt: failed with status " + std::to_string(static_cast<int>(status));
  }
}

}  // namespace

namespace {

SolverOutcome Solve(const std::vector<PoseObservation>& observations,
                    const RigidTransform& initial_depth_from_laser, const SolverOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Ipopt::SmartPtr<ConstrainedHProblem> problem =
      new ConstrainedHProblem(observations, initial_depth_from_laser);
  // Debian's Ipopt solves its linear systems with sequential MUMPS, whose Fortran state is
  // global: two Ipopt applications alive at once crash (seen in a 2-thread sweep). One at a
  // time in this process, from creation to destruction (the lock outlives `app`); the
  // other solvers run in parallel.
  static std::mutex mumps_mutex;
  const std::lock_guard<std::mutex> lock(mumps_mutex);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  // Limited-memory BFGS rarely reaches this on these ill-conditioned problems (the
  // translation along the laser's z axis is weakly observed); it then stops at Ipopt's
  // "acceptable" level and reports converged = false with that message.
  app->Options()->SetNumericValue("tol", 1e-10);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-12);
  app->Options()->SetStringValue("nlp_scaling_method", "none");  // the objective is scaled above
  // Quasi-Newton needs more iterations than Newton on the same problem.
  app->Options()->SetIntegerValue("max_iter", options.rt_ipopt.exact_hessian
                                                  ? options.max_iterations
                                                  : 5 * options.max_iterations);
  app->Options()->SetStringValue("hessian_approximation",
                                 options.rt_ipopt.exact_hessian ? "exact" : "limited-memory");
  SolverResult result;
  result.method = "rt-ipopt";
  Ipopt::ApplicationReturnStatus status = app->Initialize();
  if (status == Ipopt::Solve_Succeeded) {
    status = app->OptimizeTNLP(problem);
    if (Ipopt::IsValid(app->Statistics())) result.iterations = app->Statistics()->IterationCount();
  }
  const Eigen::Matrix<double, 9, 1>& h = problem->solution();
  const Eigen::Matrix3d h_matrix =
      Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(h.data());
  result.depth_from_laser = LinearSolver::TransformFromH(h_matrix);
  result.final_cost = 0.5 * problem->sum_of_squares();
  result.converged = status == Ipopt::Solve_Succeeded;
  result.message = StatusName(status);
  if (status != Ipopt::Solve_Succeeded && status != Ipopt::Solved_To_Acceptable_Level) {
    result.depth_from_laser = initial_depth_from_laser;
  }
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return SolverOutcome::Success(std::move(result));
}

}  // namespace

SolverSpec RotationTranslationIpoptSolverSpec() {
  return {"rt-ipopt",
          "R & t opt. (Ipopt, H)",
          3,
          "6 unknowns; a laser line in a plane gives 2 equations",
          /*needs_initial=*/true,
          /*needs_depth_camera=*/false,
          &Solve};
}

}  // namespace lkcalib
