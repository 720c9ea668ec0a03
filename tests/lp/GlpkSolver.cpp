#include "lp/GlpkSolver.hpp"

#include "hscot/core/Tolerances.hpp"

#include <glpk.h>

#include <vector>

namespace hscot::testing {
namespace {

/// GLPK's bound type for lower ≤ · ≤ upper with ±infinity allowed (lower ≤ upper here).
int boundType(double lower, double upper) {
  const bool hasLower = lower != -kLpInfinity, hasUpper = upper != kLpInfinity;
  if (hasLower && hasUpper) return lower == upper ? GLP_FX : GLP_DB;
  if (hasLower) return GLP_LO;
  if (hasUpper) return GLP_UP;
  return GLP_FR;
}

double finiteOrZero(double value) { return value == kLpInfinity || value == -kLpInfinity ? 0.0 : value; }

class GlpkSolver final : public LpSolver {
 public:
  GlpkSolver() { glp_term_out(GLP_OFF); }

  LpResult solve(const LpProblem& p) override {
    validateLpProblem(p);
    if (hasCrossedBounds(p)) return {LpStatus::Infeasible, std::numeric_limits<double>::quiet_NaN(), {}, {}};
    const auto n = static_cast<int>(p.numVariables());
    const auto m = static_cast<int>(p.numRows());

    glp_prob* lp = glp_create_prob();
    glp_set_obj_dir(lp, p.sense == LpSense::Maximise ? GLP_MAX : GLP_MIN);
    glp_add_cols(lp, n);
    for (int j = 0; j < n; ++j) {
      glp_set_col_bnds(lp, j + 1, boundType(p.columnLower(j), p.columnUpper(j)), finiteOrZero(p.columnLower(j)),
                       finiteOrZero(p.columnUpper(j)));
      glp_set_obj_coef(lp, j + 1, p.objective(j));
    }
    std::vector<int> ia{0}, ja{0};  // GLPK arrays are 1-based
    std::vector<double> ar{0.0};
    if (m > 0) {
      glp_add_rows(lp, m);
      for (int i = 0; i < m; ++i) {
        glp_set_row_bnds(lp, i + 1, boundType(p.rowLower(i), p.rowUpper(i)), finiteOrZero(p.rowLower(i)),
                         finiteOrZero(p.rowUpper(i)));
        for (int j = 0; j < n; ++j) {
          if (p.rows(i, j) == 0.0) continue;
          ia.push_back(i + 1);
          ja.push_back(j + 1);
          ar.push_back(p.rows(i, j));
        }
      }
      glp_load_matrix(lp, static_cast<int>(ar.size()) - 1, ia.data(), ja.data(), ar.data());
    }

    glp_smcp parameters;
    glp_init_smcp(&parameters);
    parameters.msg_lev = GLP_MSG_OFF;
    parameters.presolve = GLP_OFF;
    parameters.tol_bnd = tolerance::kLpFeasibility;
    parameters.tol_dj = tolerance::kLpFeasibility;
    const int code = glp_simplex(lp, &parameters);

    LpResult result;
    if (code == 0) {
      switch (glp_get_status(lp)) {
        case GLP_OPT:
          result.status = LpStatus::Optimal;
          result.x.resize(n);
          for (int j = 0; j < n; ++j) result.x(j) = glp_get_col_prim(lp, j + 1);
          result.duals.resize(m);
          for (int i = 0; i < m; ++i) result.duals(i) = glp_get_row_dual(lp, i + 1);
          result.objective = p.objective.dot(result.x);
          break;
        case GLP_NOFEAS: result.status = LpStatus::Infeasible; break;
        case GLP_UNBND: result.status = LpStatus::Unbounded; break;
        default: break;
      }
    }
    glp_delete_prob(lp);
    return result;
  }
};

}  // namespace

std::unique_ptr<LpSolver> makeGlpkSolver() { return std::make_unique<GlpkSolver>(); }

}  // namespace hscot::testing
