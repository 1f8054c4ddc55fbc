// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): the three kernel sums of one CS-RBF level at a point, with
// derivatives up to third order, computed over the level's centres in support in blocks of lanes.
#ifndef rvLevelSums_h
#define rvLevelSums_h

#include "rvCSRBFModel.h"

#include <cstddef>
#include <vector>

namespace rv
{

/**
 * The sums of one level k at x (see CSRBFLevel), with s the model's gradient scale:
 *   blend = sum_i g_i phi_i,  g_i = s n_i . (x - c_i);   density = sum_i phi_i;   rbf = sum_i lambda_i phi_i,
 * and their gradients, Hessians and third derivatives (Sym2/Sym3 layouts of rvJet.h). The kernel
 * tensors are written out component by component (phi_a = A u_a, phi_ab = A d_ab + B u_a u_b,
 * phi_abc = B (d_ab u_c + d_ac u_b + d_bc u_a) + C u_a u_b u_c with u = x - c; rvWendland.h).
 */
struct LevelSums
{
  double V[3] = { 0.0, 0.0, 0.0 }; ///< blend, density, rbf values
  double G[3][3] = {};             ///< [sum][a]
  double H[3][6] = {};
  double T[3][10] = {};
};

/**
 * Adds to `sums` the level's sums at x to `order` (0..3). The centres in support are taken in grid
 * order and dealt to SumLanes lanes (centre j to lane j mod SumLanes), each lane summed on its own and
 * the lanes added in order at the end: the loops over lanes are straight-line code the compiler
 * vectorises (the portable version is compiled for AVX-512, Haswell and baseline x86-64, chosen at
 * run time where the platform allows, RV_CLONES in rvPlatform.h; see HasWideLevelSums for the AVX-512 gather). The summation order is the same for every
 * `order`, and the values are computed without fused multiply-adds (the derivative terms use
 * explicit, exactly rounded std::fma), so values agree bitwise between orders, instruction sets and
 * thread counts.
 */
void AccumulateLevelSums(
  const CSRBFLevel& level, double gradientScale, const double x[3], int order, LevelSums& sums);

/**
 * The value sums alone (sums.V), faster than AccumulateLevelSums at order 0 and summed differently:
 * candidate b + 8 j + l of each bucket range goes to lane l (no compaction of the centres in
 * support), so the result differs from AccumulateLevelSums' in the last bits. The fit's running sums
 * use it (rv::CSRBFModel::FitValue); the AVX-512 and portable versions agree bitwise.
 */
void AccumulateLevelValues(
  const CSRBFLevel& level, double gradientScale, const double x[3], LevelSums& sums);

/**
 * AccumulateLevelValues at x (the same bits in sums.V) and, in candidate order, the kernel values
 * phi_i = psi(|x - c_i| / sigma) (bitwise WendlandC4::Value) of the level's centres i >= first with
 * |x - c_i|^2 < radius2 (at most sigma^2): with x the level's centre j and first = j + 1, the strict
 * upper triangle of row j of the level's kernel matrix, computed with the row's blend in one pass.
 * Writes the entries to index[0, count) and phi[0, count) (grown as needed: scratch to reuse across
 * calls) and returns count, in ascending centre order. |x - c_i|^2 is (u_x^2 + u_y^2) + u_z^2 with
 * u = x - c_i, no fused multiply-add.
 */
std::size_t AccumulateLevelRow(const CSRBFLevel& level, double gradientScale, const double x[3],
  std::size_t first, double radius2, std::vector<std::size_t>& index, std::vector<double>& phi,
  LevelSums& sums);

/**
 * Whether AccumulateLevelSums gathers its candidates eight at a time with AVX-512 (x86-64 CPUs that have
 * it, detected at run time): one vector distance test and an in-order compress instead of a scalar
 * test and an unpredictable branch per candidate. The blocks, hence the sums, are bitwise those of
 * the portable gather.
 */
bool HasWideLevelSums();

/// Tests and benchmarks: allow or forbid the AVX-512 gather, process-wide. Allowed by default unless
/// RIDGEVALLEY_PORTABLE is set (rv::WideKernelsEnabled, rvPlatform.h).
void AllowWideLevelSums(bool allow);

constexpr int SumLanes = 8;

} // namespace rv

#endif
