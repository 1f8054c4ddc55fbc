// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): the coarse levels of a CS-RBF model sampled on grids and
// Taylor-expanded to the points where the model is evaluated.
#ifndef rvSampledLevels_h
#define rvSampledLevels_h

#include "rvCSRBFModel.h"
#include "rvExecution.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rv
{

struct SampledLevelsParameters
{
  /// Grid spacing of a sampled level k: its support radius sigma_k over this.
  double SamplesPerRadius = 24.0;
  /// A level is sampled only if it needs at most this many samples per evaluation point (finer
  /// levels cost more to sample than to sum directly).
  double MaximumSamplesPerPoint = 0.25;
};

/**
 * Evaluating F at many points near a surface repeats the work of the coarse levels: a level of support
 * sigma_k varies on the scale sigma_k, yet every point sums its ~150 centres in support anew. Here
 * each coarse level O_k is evaluated to 4th order once per cell of a grid of spacing
 * h_k ~ sigma_k / SamplesPerRadius, at the cell centres c of the cells holding the given points, and a
 * point x in such a cell gets O_k's jet from c's by Taylor expansion (ShiftJet). The k-th derivative
 * of O_k is then off by O(|x - c|^(5 - k)) times O_k's 5th derivatives, ~ sigma_k^-2 times its third
 * derivatives for the third: with |x - c| <= (sqrt 3 / 2) h_k, a relative error of about
 * (0.87 / SamplesPerRadius)^2 / 2 of that level's own third derivatives (0.07 % at the default 24;
 * TestCSRBFFunction compares it with the direct evaluation). The 4th derivatives of
 * a sample come from central differences of third ones (see LevelJet in the .cxx).
 *
 * Which levels: the grid spacings are h_f 2^(f - k) for the finest sampled level f, so the grids nest;
 * f is the finest level below the last evaluated one whose grid needs at most MaximumSamplesPerPoint
 * samples per point, and every coarser level is sampled too. Because re-expanding a 4th-degree Taylor
 * polynomial about another centre is exact, each finest cell stores the sum of all sampled levels'
 * expansions (each from the cell of its own grid holding it) re-expanded about its centre: one
 * expansion per evaluation serves all sampled levels. A point outside the sampled cells (an anchor
 * that is not near the points given to Build) is evaluated directly, as are requests for 4th
 * derivatives. Results depend only on x and the anchor (not on the order of evaluations or the thread
 * count). Evaluation is read-only and re-entrant.
 */
class SampledLevels
{
public:
  /**
   * Samples levels of `model` (which must outlive this object) among the first `numLevels` (<= 0: all)
   * on the cells holding the n points (3 doubles each; non-finite ones are skipped).
   */
  void Build(const CSRBFModel& model, int numLevels, const double* points, std::size_t n,
    const SampledLevelsParameters& parameters, const ExecutionContext& ctx);

  /**
   * F_numLevels's jet at x to `order` (0..3 use the samples; 4 evaluates directly), each sampled level
   * expanded from the sample of the cell that holds `anchor` (x itself when null). Passing the same
   * anchor for all evaluations around one point, e.g. the vertex a Newton projection starts from, makes
   * them all evaluate one smooth function: iterates that cross a cell border see no jump.
   */
  void EvaluateJet(const double x[3], int order, Jet& jet, const double* anchor = nullptr) const;

  int GetNumberOfSampledLevels() const { return this->SampledCount; }
  std::size_t GetNumberOfSamples() const;

private:
  struct Grid
  {
    double Spacing = 0.0;
    std::vector<std::uint64_t> Table; ///< open addressing: cell key, or Empty
    std::vector<std::uint32_t> Sample; ///< per table slot, the sample index
    std::vector<double> Jets;          ///< 35 per sample (Jet::Pack order 4)
    std::vector<double> Centres;       ///< 3 per sample
    int Shift = 64;                    ///< hash: (key * multiplier) >> Shift
  };
  static constexpr std::uint64_t Empty = ~std::uint64_t(0);

  /// The sample of a grid whose cell holds x, or -1.
  std::int64_t Find(const Grid& grid, const double x[3]) const;

  const CSRBFModel* Model = nullptr;
  int NumLevels = 0;
  int SampledCount = 0; ///< levels 0..SampledCount-1 are sampled
  Grid Finest;          ///< cells of the finest sampled level, jets of all sampled levels combined
};

} // namespace rv

#endif
