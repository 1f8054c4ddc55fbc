// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): a multi-level CS-RBF implicit function and its evaluation.
#ifndef rvCSRBFModel_h
#define rvCSRBFModel_h

#include "rvCellGrid.h"
#include "rvJet.h"

#include <cstddef>
#include <vector>

namespace rv
{

/**
 * One level k of the fit: centres c_i with unit normals n_i, coefficients lambda_i and a common support
 * radius sigma_k. Its contribution is a partition-of-unity blend of the local linear approximations
 * g_i(x) = s n_i . (x - c_i) plus a sum of CS-RBFs (the paper's Section 2):
 *
 *   O_k(x) = sum_i g_i(x) phi_i(x) / (delta + sum_j phi_j(x))  +  sum_i lambda_i phi_i(x),
 *   phi_i(x) = psi(|x - c_i| / sigma_k),
 *
 * with psi the normalised Wendland C^4 kernel (rvWendland.h), s the model's GradientScale and delta the
 * model's BlendFloor. The normalised blend reproduces a plane exactly whatever the sampling, which an
 * unnormalised sum (g_i + lambda_i) phi_i does not: its weight follows the local point density, and
 * irregular sampling then shows up as ripples in the third derivatives. delta (small against the
 * dozens of overlapping kernels near the data) keeps O_k C^4 where the level's support ends, instead of
 * jumping from ~g to 0. Centres are kept sorted by grid bucket (see CellGrid), the order in which they
 * are stored and written.
 */
struct CSRBFLevel
{
  double SupportRadius = 0.0;
  // (BigVectors: huge pages; see rvUninitializedAllocator.h)
  BigVector<double> Centers;      ///< 3 per centre
  BigVector<double> Normals;      ///< 3 per centre, unit length
  BigVector<double> Coefficients; ///< lambda_i, one per centre
  CellGrid Grid;                    ///< neighbour grid of radius SupportRadius over Centers

  std::size_t GetNumberOfCenters() const { return this->Coefficients.size(); }
};

/**
 * F(x) = BaseValue + sum_{k=1..n} O_k(x): the fitted implicit function, in the coordinates of the input
 * data. Sign convention: F < 0 inside, F > 0 outside, grad F points outwards along the data normals;
 * BaseValue = +1 is F far from the data.
 *
 * GradientScale s is the factor that makes F identical to the paper's function in its normalised frame
 * (bounding cube of diagonal 20 sqrt 3): s = 20 / (input bounding-cube edge). With it, F's values are
 * lengths of that normalised frame, whatever the input's units.
 *
 * Evaluation is read-only and re-entrant: any number of threads may evaluate concurrently.
 */
class CSRBFModel
{
public:
  double BaseValue = 1.0;
  double GradientScale = 1.0;
  double BlendFloor = 0.01;
  std::vector<CSRBFLevel> Levels;

  /**
   * Appends a level with the given centres and normals (coefficients zero). The centres are reordered by
   * bucket; the permutation (sorted position j holds input centre order[j]) is returned so callers can
   * reorder per-centre data of their own.
   */
  BigVector<std::size_t> AddLevel(
    double supportRadius, const std::vector<double>& centers, const std::vector<double>& normals);
  /// The same for n centres and normals (3 doubles each) given by pointers.
  BigVector<std::size_t> AddLevel(
    double supportRadius, const double* centers, const double* normals, std::size_t n);

  int GetNumberOfLevels() const { return static_cast<int>(this->Levels.size()); }
  std::size_t GetNumberOfCenters() const;

  /// Levels used when numLevels <= 0 or > n: all of them.
  int ClampLevels(int numLevels) const
  {
    const int n = this->GetNumberOfLevels();
    return (numLevels <= 0 || numLevels > n) ? n : numLevels;
  }

  /// F_numLevels(x) (numLevels <= 0: all levels).
  double EvaluateValue(const double x[3], int numLevels = 0) const;

  /// O_k(x) alone (k 0-based); EvaluateValue is BaseValue plus these, summed from k = 0 up.
  double EvaluateLevelValue(int k, const double x[3]) const;

  /**
   * The fit's values (right-hand sides and the running sums of the solved levels): the same O_k and
   * F_numLevels, from AccumulateLevelValues (faster for values alone, rounded differently from
   * EvaluateLevelValue / EvaluateValue in the last bits). FitValue sums the levels from k = 0 up and
   * adds BaseValue last, as the serial fit's running sums do, so partitioned and serial fits agree
   * bitwise.
   */
  double FitLevelValue(int k, const double x[3]) const;
  double FitValue(const double x[3], int numLevels) const;

  /// Value and derivatives up to `order` (0..4) of F_numLevels at x.
  void EvaluateJet(const double x[3], int order, Jet& jet, int numLevels = 0) const;

  /// Value and derivatives of one level's O_k alone, added to `acc`.
  void AccumulateLevel(int level, const double x[3], int order, Jet& acc) const;
};

} // namespace rv

#endif
