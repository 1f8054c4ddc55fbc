// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRidgeValleyDistributed.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <tuple>

namespace vtkRidgeValleyDistributed
{

namespace
{
std::atomic<std::uint64_t> ReceivedBytes{ 0 };

template <typename T>
std::vector<T> AllGatherImpl(
  vtkMultiProcessController* c, const std::vector<T>& local, std::vector<vtkIdType>* counts)
{
  const int np = c->GetNumberOfProcesses();
  vtkIdType n = static_cast<vtkIdType>(local.size());
  std::vector<vtkIdType> lengths(np, 0), offsets(np, 0);
  c->AllGather(&n, lengths.data(), 1);
  vtkIdType total = 0;
  for (int r = 0; r < np; ++r)
  {
    offsets[r] = total;
    total += lengths[r];
  }
  std::vector<T> all(static_cast<std::size_t>(total));
  T dummy{};
  c->AllGatherV(local.empty() ? &dummy : local.data(), all.empty() ? &dummy : all.data(), n,
    lengths.data(), offsets.data());
  ReceivedBytes += static_cast<std::uint64_t>(total - n) * sizeof(T) + np * sizeof(vtkIdType);
  if (counts)
  {
    *counts = lengths;
  }
  return all;
}
} // namespace

vtkMultiProcessController* Active(vtkMultiProcessController* controller)
{
  return controller && controller->GetNumberOfProcesses() > 1 ? controller : nullptr;
}

std::vector<double> AllGather(
  vtkMultiProcessController* controller, const std::vector<double>& local, std::vector<vtkIdType>* counts)
{
  return AllGatherImpl(controller, local, counts);
}

std::vector<long long> AllGather(vtkMultiProcessController* controller,
  const std::vector<long long>& local, std::vector<vtkIdType>* counts)
{
  return AllGatherImpl(controller, local, counts);
}

std::vector<int> RanksOfRecords(const std::vector<vtkIdType>& counts, int recordSize)
{
  std::vector<int> ranks;
  for (int r = 0; r < static_cast<int>(counts.size()); ++r)
  {
    ranks.insert(ranks.end(), static_cast<std::size_t>(counts[r] / recordSize), r);
  }
  return ranks;
}

double AllSum(vtkMultiProcessController* controller, double value)
{
  double sum = value;
  controller->AllReduce(&value, &sum, 1, vtkCommunicator::SUM_OP);
  return sum;
}

std::uint64_t GetReceivedBytes()
{
  return ReceivedBytes.load();
}

std::vector<std::int64_t> FirstCopies(const std::vector<double>& points)
{
  const std::size_t n = points.size() / 3;
  // Bit patterns: exact equality and a total order, whatever the values.
  std::vector<std::array<std::uint64_t, 3>> bits(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    std::memcpy(bits[i].data(), &points[3 * i], 3 * sizeof(double));
  }
  std::vector<std::int64_t> order(n);
  std::iota(order.begin(), order.end(), std::int64_t(0));
  std::sort(order.begin(), order.end(), [&](std::int64_t a, std::int64_t b)
    { return bits[a] != bits[b] ? bits[a] < bits[b] : a < b; });
  std::vector<std::int64_t> first(n);
  for (std::size_t j = 0; j < n; ++j)
  {
    first[order[j]] = (j > 0 && bits[order[j]] == bits[order[j - 1]]) ? first[order[j - 1]] : order[j];
  }
  return first;
}

SharedPoints::SharedPoints(vtkMultiProcessController* controller, const std::vector<double>& points,
  const std::vector<std::int64_t>& candidates)
  : Controller(Active(controller))
  , Candidates(candidates)
  , CandidateOfPoint(points.size() / 3, -1)
{
  for (std::size_t c = 0; c < candidates.size(); ++c)
  {
    this->CandidateOfPoint[candidates[c]] = static_cast<std::int64_t>(c);
  }
  if (!this->Controller)
  {
    return;
  }
  std::vector<double> coordinates(3 * candidates.size());
  for (std::size_t c = 0; c < candidates.size(); ++c)
  {
    std::copy_n(&points[3 * candidates[c]], 3, &coordinates[3 * c]);
  }
  std::vector<vtkIdType> counts;
  const std::vector<double> all = AllGather(this->Controller, coordinates, &counts);
  const std::size_t numEntries = all.size() / 3;
  const std::vector<int> rankOfEntry = RanksOfRecords(counts, 3);
  const int rank = this->Controller->GetLocalProcessId();
  for (int r = 0; r < rank; ++r)
  {
    this->FirstOwnEntry += counts[r] / 3;
  }
  const std::vector<std::int64_t> first = FirstCopies(all);
  // A group is shared when its entries come from more than one rank.
  std::vector<int> lastRank(numEntries, -1);
  std::vector<unsigned char> shared(numEntries, 0);
  for (std::size_t i = 0; i < numEntries; ++i)
  {
    const std::int64_t g = first[i];
    if (lastRank[g] >= 0 && lastRank[g] != rankOfEntry[i])
    {
      shared[g] = 1;
    }
    lastRank[g] = rankOfEntry[i];
  }
  this->GroupOfEntry.resize(numEntries);
  for (std::size_t i = 0; i < numEntries; ++i)
  {
    this->GroupOfEntry[i] = shared[first[i]] ? first[i] : -1;
  }
}

long long SharedPoints::Key(std::int64_t p) const
{
  if (!this->Controller || p < 0 || p >= static_cast<std::int64_t>(this->CandidateOfPoint.size()))
  {
    return -1;
  }
  const std::int64_t c = this->CandidateOfPoint[p];
  return c < 0 ? -1 : this->GroupOfEntry[this->FirstOwnEntry + c];
}

void SharedPoints::CopyFromOwner(double* values, int components) const
{
  if (!this->Controller)
  {
    return;
  }
  std::vector<double> local(components * this->Candidates.size());
  for (std::size_t c = 0; c < this->Candidates.size(); ++c)
  {
    std::copy_n(&values[components * this->Candidates[c]], components, &local[components * c]);
  }
  const std::vector<double> all = AllGather(this->Controller, local);
  for (std::size_t c = 0; c < this->Candidates.size(); ++c)
  {
    const long long g = this->GroupOfEntry[this->FirstOwnEntry + c];
    if (g >= 0)
    {
      std::copy_n(&all[components * g], components, &values[components * this->Candidates[c]]);
    }
  }
}

void SharedPoints::CopyFirstFinite(double* values) const
{
  if (!this->Controller)
  {
    return;
  }
  std::vector<double> local(this->Candidates.size());
  for (std::size_t c = 0; c < this->Candidates.size(); ++c)
  {
    local[c] = values[this->Candidates[c]];
  }
  const std::vector<double> all = AllGather(this->Controller, local);
  std::vector<double> group(all.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < all.size(); ++i) // rank order: the owner's value first
  {
    const long long g = this->GroupOfEntry[i];
    if (g >= 0 && !std::isfinite(group[g]) && std::isfinite(all[i]))
    {
      group[g] = all[i];
    }
  }
  for (std::size_t c = 0; c < this->Candidates.size(); ++c)
  {
    const long long g = this->GroupOfEntry[this->FirstOwnEntry + c];
    if (g >= 0)
    {
      values[this->Candidates[c]] = group[g];
    }
  }
}

void SharedPoints::CombineOr(std::vector<unsigned char>& flags) const
{
  if (!this->Controller)
  {
    return;
  }
  std::vector<long long> local(this->Candidates.size());
  for (std::size_t c = 0; c < this->Candidates.size(); ++c)
  {
    local[c] = flags[this->Candidates[c]];
  }
  const std::vector<long long> all = AllGather(this->Controller, local);
  std::vector<unsigned char> group(all.size(), 0);
  for (std::size_t i = 0; i < all.size(); ++i)
  {
    if (this->GroupOfEntry[i] >= 0 && all[i])
    {
      group[this->GroupOfEntry[i]] = 1;
    }
  }
  for (std::size_t c = 0; c < this->Candidates.size(); ++c)
  {
    const long long g = this->GroupOfEntry[this->FirstOwnEntry + c];
    if (g >= 0 && group[g])
    {
      flags[this->Candidates[c]] = 1;
    }
  }
}

std::vector<int> SharedPoints::EdgesElsewhere(
  const std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b) const
{
  return this->SumOnEdgesElsewhere(a, b, std::vector<int>(a.size(), 1));
}

std::vector<int> SharedPoints::SumOnEdgesElsewhere(const std::vector<std::int64_t>& a,
  const std::vector<std::int64_t>& b, const std::vector<int>& values) const
{
  std::vector<int> sums(a.size(), 0);
  if (!this->Controller)
  {
    return sums;
  }
  // Edges whose both ends are shared, as (smaller key, larger key, value) records.
  std::vector<long long> local;
  std::vector<std::size_t> which;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    const long long ka = this->Key(a[i]), kb = this->Key(b[i]);
    if (ka >= 0 && kb >= 0)
    {
      local.push_back(std::min(ka, kb));
      local.push_back(std::max(ka, kb));
      local.push_back(i < values.size() ? values[i] : 0);
      which.push_back(i);
    }
  }
  std::vector<vtkIdType> lengths;
  const std::vector<long long> all = AllGather(this->Controller, local, &lengths);
  const int rank = this->Controller->GetLocalProcessId();
  const std::vector<int> rankOfEdge = RanksOfRecords(lengths, 3);
  std::vector<std::tuple<long long, long long, long long>> edges; // other ranks' (key, key, value)
  for (std::size_t e = 0; e < rankOfEdge.size(); ++e)
  {
    if (rankOfEdge[e] != rank)
    {
      edges.emplace_back(all[3 * e], all[3 * e + 1], all[3 * e + 2]);
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t j = 0; j < which.size(); ++j)
  {
    const long long ka = local[3 * j], kb = local[3 * j + 1];
    const auto lo = std::lower_bound(edges.begin(), edges.end(),
      std::make_tuple(ka, kb, std::numeric_limits<long long>::min()));
    long long sum = 0;
    for (auto it = lo; it != edges.end() && std::get<0>(*it) == ka && std::get<1>(*it) == kb; ++it)
    {
      sum += std::get<2>(*it);
    }
    sums[which[j]] = static_cast<int>(sum);
  }
  return sums;
}

} // namespace vtkRidgeValleyDistributed
