#pragma once
/// \file
/// A small linear program, maximised with GLPK's primal simplex: the one GLPK wrapper of poplar (the front's
/// mixtures and the paper tables' weight margins). No GLPK type appears here.

#include <cstddef>
#include <memory>
#include <vector>

namespace poplar::planner {

class LinearProgram {
  public:
    /// The bounds of a column or a row: free, >= lo, <= hi, lo..hi, or = lo.
    enum class Bound { kFree, kLower, kUpper, kDouble, kFixed };

    /// A maximisation over `columns` variables, each >= 0, with objective 0 and no rows.
    explicit LinearProgram(std::size_t columns);
    ~LinearProgram();
    LinearProgram(const LinearProgram&) = delete;
    LinearProgram& operator=(const LinearProgram&) = delete;

    void setColumnBounds(std::size_t column, Bound bound, double lo, double hi = 0.0);
    void setObjective(std::size_t column, double coefficient);
    /// Adds the row sum_j coefficients[j] x_j within the bounds (one coefficient per column; zeros are skipped).
    void addRow(const std::vector<double>& coefficients, Bound bound, double lo, double hi = 0.0);

    /// Runs the simplex method from the current basis; true when it found an optimum.
    bool solve();
    /// For a near-singular problem that solve() could not finish: scales it, starts from a fresh basis and runs
    /// the dual simplex then the primal one; true when that found an optimum.
    bool solveScaled();
    /// Column `column`'s value in the last solution.
    double value(std::size_t column) const;

  private:
    struct Problem;
    std::unique_ptr<Problem> problem_;
};

}  // namespace poplar::planner
