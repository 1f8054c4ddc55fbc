// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): how core loops run (threads, progress, abort).
#ifndef rvExecution_h
#define rvExecution_h

#include <array>
#include <cstddef>
#include <functional>
#include <vector>

namespace rv
{

/**
 * The numerical core never starts threads itself: its loops go through an ExecutionContext whose
 * ParallelFor the VTK layer binds to vtkSMPTools (so ParaView's and the application's backend choice
 * applies). Left empty, loops run sequentially. Every loop body writes disjoint outputs, and every
 * reduction goes through DeterministicSum, so results do not depend on the number of threads.
 *
 * Progress is reported from the calling thread only, between parallel loops; AbortRequested is polled
 * there too, and core algorithms return early (with a flag) when it answers true.
 */
struct ExecutionContext
{
  using RangeBody = std::function<void(std::size_t begin, std::size_t end)>;

  std::function<void(std::size_t begin, std::size_t end, std::size_t grain, const RangeBody& body)>
    ParallelFor;
  std::function<void(double fraction)> Progress;
  std::function<bool()> AbortRequested;

  void For(std::size_t begin, std::size_t end, std::size_t grain, const RangeBody& body) const
  {
    if (begin >= end)
    {
      return;
    }
    if (this->ParallelFor)
    {
      this->ParallelFor(begin, end, grain, body);
    }
    else
    {
      body(begin, end);
    }
  }

  void ReportProgress(double fraction) const
  {
    if (this->Progress)
    {
      this->Progress(fraction);
    }
  }

  bool Aborted() const { return this->AbortRequested && this->AbortRequested(); }
};

/**
 * The N sums of term(i)[0..N-1] for i in [0, n), term returning std::array<double, N>, computed in
 * fixed blocks of `block` terms (each block summed in order, then the block sums in order), so the
 * results are bitwise identical whatever the thread count. term is called exactly once per i, so it
 * may also update element i of arrays (a fused pass).
 */
template <std::size_t N, typename Term>
std::array<double, N> DeterministicSums(
  const ExecutionContext& ctx, std::size_t n, Term term, std::size_t block = 2048)
{
  const std::size_t numBlocks = (n + block - 1) / block;
  std::vector<std::array<double, N>> partial(numBlocks);
  ctx.For(0, numBlocks, 1,
    [&](std::size_t b0, std::size_t b1)
    {
      for (std::size_t b = b0; b < b1; ++b)
      {
        std::array<double, N> s{};
        const std::size_t end = (b + 1) * block < n ? (b + 1) * block : n;
        for (std::size_t i = b * block; i < end; ++i)
        {
          const std::array<double, N> t = term(i);
          for (std::size_t k = 0; k < N; ++k)
          {
            s[k] += t[k];
          }
        }
        partial[b] = s;
      }
    });
  std::array<double, N> total{};
  for (const std::array<double, N>& p : partial)
  {
    for (std::size_t k = 0; k < N; ++k)
    {
      total[k] += p[k];
    }
  }
  return total;
}

/// DeterministicSums of one term (term returns a double).
template <typename Term>
double DeterministicSum(const ExecutionContext& ctx, std::size_t n, Term term, std::size_t block = 2048)
{
  return DeterministicSums<1>(
    ctx, n, [&term](std::size_t i) { return std::array<double, 1>{ term(i) }; }, block)[0];
}

} // namespace rv

#endif
