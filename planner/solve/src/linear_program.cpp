#include "poplar/solve/linear_program.h"

#include <glpk.h>

namespace poplar::planner {

struct LinearProgram::Problem {
    glp_prob* lp = glp_create_prob();
    glp_smcp parm;
    ~Problem() { glp_delete_prob(lp); }
};

namespace {

int glpkBound(LinearProgram::Bound bound) {
    switch (bound) {
        case LinearProgram::Bound::kFree:
            return GLP_FR;
        case LinearProgram::Bound::kLower:
            return GLP_LO;
        case LinearProgram::Bound::kUpper:
            return GLP_UP;
        case LinearProgram::Bound::kDouble:
            return GLP_DB;
        case LinearProgram::Bound::kFixed:
            return GLP_FX;
    }
    return GLP_FR;
}

int column1(std::size_t column) { return static_cast<int>(column) + 1; }  // GLPK numbers from 1

}  // namespace

LinearProgram::LinearProgram(std::size_t columns) : problem_(std::make_unique<Problem>()) {
    glp_set_obj_dir(problem_->lp, GLP_MAX);
    if (columns > 0) glp_add_cols(problem_->lp, static_cast<int>(columns));
    for (std::size_t j = 0; j < columns; ++j) glp_set_col_bnds(problem_->lp, column1(j), GLP_LO, 0.0, 0.0);
    glp_init_smcp(&problem_->parm);
    problem_->parm.msg_lev = GLP_MSG_OFF;
    problem_->parm.presolve = GLP_OFF;  // GLPK 5.0's presolver misreports some infeasible LPs as optimal
}

LinearProgram::~LinearProgram() = default;

void LinearProgram::setColumnBounds(std::size_t column, Bound bound, double lo, double hi) {
    glp_set_col_bnds(problem_->lp, column1(column), glpkBound(bound), lo, hi);
}

void LinearProgram::setObjective(std::size_t column, double coefficient) {
    glp_set_obj_coef(problem_->lp, column1(column), coefficient);
}

void LinearProgram::addRow(const std::vector<double>& coefficients, Bound bound, double lo, double hi) {
    const int row = glp_add_rows(problem_->lp, 1);
    glp_set_row_bnds(problem_->lp, row, glpkBound(bound), lo, hi);
    std::vector<int> index{0};  // GLPK reads from position 1
    std::vector<double> value{0.0};
    for (std::size_t j = 0; j < coefficients.size(); ++j)
        if (coefficients[j] != 0.0) index.push_back(column1(j)), value.push_back(coefficients[j]);
    glp_set_mat_row(problem_->lp, row, static_cast<int>(index.size()) - 1, index.data(), value.data());
}

bool LinearProgram::solve() {
    return glp_simplex(problem_->lp, &problem_->parm) == 0 && glp_get_status(problem_->lp) == GLP_OPT;
}

bool LinearProgram::solveScaled() {
    const int terminal = glp_term_out(GLP_OFF);  // both report on the terminal whatever msg_lev says
    glp_scale_prob(problem_->lp, GLP_SF_AUTO);
    glp_adv_basis(problem_->lp, 0);
    glp_term_out(terminal);
    problem_->parm.meth = GLP_DUALP;
    const bool solved = solve();
    problem_->parm.meth = GLP_PRIMAL;
    return solved;
}

double LinearProgram::value(std::size_t column) const { return glp_get_col_prim(problem_->lp, column1(column)); }

}  // namespace poplar::planner
