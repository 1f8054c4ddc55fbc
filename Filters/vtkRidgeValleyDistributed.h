// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkRidgeValleyDistributed.h
 * @brief (private) what the filters need from ParaView's MPI machinery for a partitioned mesh.
 *
 * A mesh distributed by ParaView (e.g. RedistributeDataSet, cells assigned to one rank each) has its
 * points duplicated on every rank whose cells use them. Nothing here assumes global ids: points on
 * different ranks are the same mesh point when their coordinates are bitwise equal, which is what a
 * partitioner produces (it copies coordinates). All communication goes through the filter's
 * vtkMultiProcessController as collective all-gathers, in the same order on every rank; every rank
 * must therefore execute the filter, including ranks with an empty piece.
 */
#ifndef vtkRidgeValleyDistributed_h
#define vtkRidgeValleyDistributed_h

#include "vtkType.h"

#include <cstdint>
#include <vector>

class vtkMultiProcessController;

namespace vtkRidgeValleyDistributed
{
/// `controller` when it has more than one process, else nullptr (a serial run).
vtkMultiProcessController* Active(vtkMultiProcessController* controller);

/// Concatenation in rank order of every rank's `local`; counts[r] receives rank r's length.
std::vector<double> AllGather(vtkMultiProcessController* controller, const std::vector<double>& local,
  std::vector<vtkIdType>* counts = nullptr);
std::vector<long long> AllGather(vtkMultiProcessController* controller,
  const std::vector<long long>& local, std::vector<vtkIdType>* counts = nullptr);

/// The rank that sent each record of an AllGather result, from its counts (recordSize values each).
std::vector<int> RanksOfRecords(const std::vector<vtkIdType>& counts, int recordSize);

/// Sum over ranks.
double AllSum(vtkMultiProcessController* controller, double value);

/// Bytes this process has received through AllGather since it started (communication volume).
std::uint64_t GetReceivedBytes();

/**
 * For n points (xyz interleaved), first[i] = the lowest index j with points j and i bitwise equal
 * (first[i] == i for the first copy). Identical on every rank for identical input.
 */
std::vector<std::int64_t> FirstCopies(const std::vector<double>& points);

/**
 * The points of this rank's piece that other ranks' pieces share. Built from candidates: local point
 * ids that include every point on the piece's border (the vertices of its edges with one triangle).
 */
class SharedPoints
{
public:
  SharedPoints(vtkMultiProcessController* controller, const std::vector<double>& points,
    const std::vector<std::int64_t>& candidates);

  /// A key for local point p equal on every rank holding it, or -1 if no other rank holds it.
  long long Key(std::int64_t p) const;

  /// Replaces the values (`components` per local point) of shared points by those of the lowest rank
  /// holding the point, so that every rank computes from the same numbers.
  void CopyFromOwner(double* values, int components) const;
  /// A one-component array whose shared points take the first finite value of their group in rank
  /// order (the owner's if finite): for values that a piece computes only where it needs them.
  void CopyFirstFinite(double* values) const;

  /// OR of flags (one per local point) over all ranks holding each shared point.
  void CombineOr(std::vector<unsigned char>& flags) const;

  /// For local edges (a[i], b[i]) with one local triangle: the number of other ranks having the same
  /// edge with one triangle (the other side of a piece border: 1, else 0).
  std::vector<int> EdgesElsewhere(
    const std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b) const;

  /// For local edges (a[i], b[i]): the sum of the values the other ranks pass for the same edge in the
  /// same (collective) call; EdgesElsewhere is this with all values 1.
  std::vector<int> SumOnEdgesElsewhere(const std::vector<std::int64_t>& a,
    const std::vector<std::int64_t>& b, const std::vector<int>& values) const;

private:
  vtkMultiProcessController* Controller;
  std::vector<std::int64_t> Candidates;
  std::vector<std::int64_t> CandidateOfPoint;  ///< -1 or the index in Candidates
  /// Per gathered entry (every rank's candidates in rank order): its group, the entry of the group's
  /// first copy, which is the lowest rank's; -1 for a group held by one rank only.
  std::vector<long long> GroupOfEntry;
  std::int64_t FirstOwnEntry = 0;
};
} // namespace vtkRidgeValleyDistributed

#endif
