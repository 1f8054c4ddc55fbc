// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): sparse symmetric positive definite matrices and diagonally preconditioned CG.
#ifndef rvSparseSolver_h
#define rvSparseSolver_h

#include "rvExecution.h"
#include "rvHugePageArena.h"
#include "rvUninitializedAllocator.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace rv
{

/**
 * A symmetric matrix whose off-diagonal entries are stored quantised to 16 bits (below), as its
 * strict upper triangle plus its double-precision diagonal: half the entries of full
 * storage, so half the memory and half the memory traffic of a product, which is what a CG
 * iteration costs.
 *
 * Rows as chunks of eight consecutive columns: a column falls in the row's open chunk when it lies
 * within its eight columns, else it opens a chunk at itself; the chunk's columns without an entry hold
 * stored zeros. A chunk is its first column (a 32-bit offset from its row block's first row) and eight
 * 16-bit values, 20 bytes, so a product reads x and writes the transposed part's window eight columns
 * at a time with one loop per row.
 * Kernel matrices of a spatially sorted fit level have their entries in contiguous stretches of the
 * centre order: the 5e5-vertex benchmark's finest level holds 78.5 entries per upper row in 15.0
 * chunks (301 bytes instead of 314 at 4 bytes per entry).
 * - values as 16-bit fixed point: a_ij in [-M, M] (M = the bound given to Assemble) is stored as
 *   q = round(32767 a_ij / M), clamped to [-32767, 32767] (Quantize), so the rounding is at most M / 65534
 *   (7.6e-6 of a kernel matrix's largest possible entry phi(0) = 1). Measured on the fits of the test
 *   suite (sphere, ellipsoid, Fig. 5 surface at 2e4 and 1e5 vertices, the noisy 2e4 mesh): every
 *   reported accuracy (zero-set distance, normal angle, curvature and e_max errors, ridge precision and
 *   recall) moved in its 4th significant digit or less, both ways.
 * Diagonal and products are double precision.
 *
 * y = (D + U + U^T) x gives the same bits for any thread count and instruction set: the rows are cut
 * into fixed blocks (BlockRows, doubled until the blocks' column windows total at most 4 n); each
 * block computes its rows' D x + U x and scatters U^T x into a private window spanning the columns
 * its entries reach; then every y_j adds, in block order, the windows that hold j. Within a row,
 * position t of every chunk goes to partial sum t, and the eight sums are added in a fixed order
 * (no fused multiply-adds: the file is compiled with -ffp-contract=off; the stored zeros add exact
 * zeros). A block's window ends where its rows' last chunks end (at most at the last row). In a
 * spatially sorted centre order a block's entries reach only a few blocks ahead (measured on the
 * 5e5-vertex benchmark fit: windows of 1.58 n in all for the finest level, 1.0-1.3 n for the
 * coarser ones).
 *
 * Construction in one pass over the rows, in blocks of StorageRows rows filled concurrently (each
 * block by one thread, its rows in order, into a reused buffer copied to exact size):
 * @code
 *   A.Assemble(ctx, n, M, [&](std::size_t r0, std::size_t r1, QuantizedSymmetricMatrix::RowWriter& w) {
 *     for (std::size_t r = r0; r < r1; ++r) {
 *       w.BeginRow(r);
 *       w.Add(j, a_rj); ... }});       // row r's strict-upper entries, columns ascending, |a| <= M
 *   A.Diagonal[r] = ...;               // sized (zeros) by Assemble
 * @endcode
 */
class QuantizedSymmetricMatrix
{
public:
  /// Largest stored magnitude code: a = q * M / QuantizationLevels.
  static constexpr double QuantizationLevels = 32767.0;

  /// Round to nearest (halves away from zero), clamped to the code range: a truncating conversion,
  /// one instruction on any x86-64 (std::nearbyint is a libm call without SSE4.1 and made the
  /// finest level's assembly 9 % slower).
  static std::int16_t Quantize(double scaled)
  {
    const double c = std::max(-QuantizationLevels, std::min(QuantizationLevels, scaled));
    return static_cast<std::int16_t>(c + (c < 0.0 ? -0.5 : 0.5));
  }

  /**
   * Every value a with |a| < ZeroCodeBound(M) is stored as code 0 by a matrix of bound M: its scaled
   * magnitude |a| 32767 / M stays below 0.49, short of the half that rounds up even after the
   * rounding of the scaling itself. An assembler may leave such entries out: the products do not
   * change (they would add exact zeros). Wendland kernel matrices: psi(s) < ZeroCodeBound(1) for
   * s > 0.901, about 19 % of the entries of a surface's kernel matrix.
   */
  static double ZeroCodeBound(double maxMagnitude) { return 0.49 * maxMagnitude / QuantizationLevels; }

  /// Rows per storage block (the unit of filling; product blocks are whole numbers of them).
  static constexpr std::size_t StorageRows = 2048;
  static constexpr std::size_t ChunkColumns = 8;

  /// Appends a storage block's rows (see Assemble): BeginRow for each row in order, then its
  /// entries with columns strictly ascending, after the row, below n.
  class RowWriter
  {
  public:
    void BeginRow(std::size_t r)
    {
      this->Open = false;
      if (r != this->Next || r >= this->End)
      {
        this->Bad = true;
        this->Last = this->Rows; // and its entries are refused
        return;
      }
      this->Next = r + 1;
      this->Last = r;
      this->ChunkStart[r - this->Origin] = static_cast<std::uint32_t>(this->Chunks);
    }

    void Add(std::size_t column, double value)
    {
      if (!(column > this->Last && column < this->Rows))
      {
        this->Bad = true; // reported by Assemble, nothing written
        return;
      }
      this->Last = column;
      ++this->Entries;
      if (!this->Open || column - this->Chunk >= ChunkColumns)
      {
        if (this->Chunks == this->Columns->size())
        {
          this->Grow();
        }
        this->Open = true;
        this->Chunk = column;
        (*this->Columns)[this->Chunks] = static_cast<std::uint32_t>(column - this->Origin);
        this->Current = this->Values->data() + ChunkColumns * this->Chunks++;
        std::fill(this->Current, this->Current + ChunkColumns, std::int16_t(0));
      }
      this->Current[column - this->Chunk] = Quantize(value * this->Scale);
    }

  private:
    friend class QuantizedSymmetricMatrix;
    void Grow();
    std::vector<std::int16_t>* Values = nullptr; ///< the filling thread's buffers
    std::vector<std::uint32_t>* Columns = nullptr;
    std::uint32_t* ChunkStart = nullptr; ///< the block's
    std::size_t Chunks = 0;
    std::int16_t* Current = nullptr;     ///< the open chunk's values
    std::size_t Origin = 0;              ///< the storage block's first row
    std::size_t Next = 0;                ///< the row BeginRow expects
    std::size_t End = 0;                 ///< one past the block's last row
    std::size_t Rows = 0;
    double Scale = 0.0;                  ///< QuantizationLevels / M
    std::size_t Last = ~std::size_t(0);  ///< the row, then the last column added (none before BeginRow)
    std::size_t Chunk = 0;               ///< first column of the open chunk
    bool Open = false;
    bool Bad = false;
    std::size_t Entries = 0;
  };

  /// A_jj (also the Jacobi preconditioner); Assemble sizes it to the rows, zero-filled.
  std::vector<double> Diagonal;

  /**
   * Builds an n x n matrix (n < 2^32) whose off-diagonal values lie in [-maxMagnitude, maxMagnitude]
   * (maxMagnitude > 0): fill(r0, r1, w) is called once per storage block [r0, r1), concurrently
   * for different blocks, and writes each of its rows r in order: w.BeginRow(r), then w.Add(j, a_rj)
   * for its strict-upper entries. Throws std::invalid_argument (after the pass) if a row is missing
   * or out of order, or a column is out of order or outside (r, n). The diagonal is sized to n,
   * zero-filled.
   */
  void Assemble(const ExecutionContext& ctx, std::size_t n, double maxMagnitude,
    const std::function<void(std::size_t r0, std::size_t r1, RowWriter& w)>& fill);

  /// The value a is stored as (the fixed-point rounding above).
  double StoredValue(double a) const;

  std::size_t GetNumberOfRows() const { return this->Diagonal.size(); }
  /// Non-zeros of the whole matrix (both triangles and the diagonal): the entries added, not the
  /// zeros filling their chunks.
  std::size_t GetNumberOfNonZeros() const { return this->Diagonal.size() + 2 * this->Entries; }
  /// Chunks of the strict upper triangle (eight stored values each).
  std::size_t GetNumberOfChunks() const;
  std::size_t GetMemorySize() const;

  /// y = A x. Uses the matrix's scratch windows: not for concurrent calls on one matrix.
  void Multiply(const ExecutionContext& ctx, const double* x, double* y) const;

private:
  /// StorageRows consecutive rows (fewer in the last block).
  /// Its arrays live in Storage.
  struct RowBlock
  {
    std::uint32_t* ChunkStart = nullptr;  ///< per row of the block, and the total at the end
    std::int16_t* Values = nullptr;       ///< eight per chunk
    std::uint32_t* ChunkColumn = nullptr; ///< per chunk: first column - the block's first row
    std::size_t Chunks = 0;
    std::size_t End = 0;                  ///< one past the last column its chunks cover (<= n)
    std::size_t Entries = 0;
  };
  std::unique_ptr<HugePageArena> Storage; ///< every block's arrays (huge pages)
  std::vector<RowBlock> Blocks;
  std::size_t Entries = 0;
  double MaximumMagnitude = 1.0;
  std::size_t BlockRows = 0;              ///< rows per product block; 0 until Assemble()
  std::vector<std::size_t> WindowEnd;     ///< per block: one past the last column it reaches
  std::vector<std::size_t> WindowOffset;  ///< per block: its window's start in Scratch
  std::vector<std::size_t> CoverStart;    ///< per block c: Cover[CoverStart[c], CoverStart[c + 1])
  std::vector<std::uint32_t> Cover;       ///< the blocks b <= c whose window reaches block c, ascending
  mutable BigVector<double> Scratch;
};

/// Tests and benchmarks: allow or forbid the AVX-512 product rows, process-wide (the portable rows
/// give the same bits). Allowed by default unless RIDGEVALLEY_PORTABLE is set (rvPlatform.h).
void AllowWideMatrixProduct(bool allow);

struct ConjugateGradientReport
{
  int Iterations = 0;
  double RelativeResidual = 0.0; ///< |b - A x| / |b| at exit (0 when b = 0)
  bool Converged = false;
  bool Aborted = false;
};

/// The diagonal D of a diagonal preconditioner (CG then works with D^-1 A).
enum class DiagonalPreconditioner
{
  MatrixDiagonal, ///< Jacobi: D = diag(A)
  /**
   * D_i = (A 1)_i, A's row sums: for a matrix with nonnegative entries, as a kernel matrix Phi + rho I,
   * its absolute row sums (a row whose sum is not positive and finite takes its diagonal). Phi + rho I
   * has the constant diagonal 1 + rho, so Jacobi only rescales it; the row sums follow the local
   * sampling density, and equilibrating them cut the finest level's CG iterations of the 2e6-vertex
   * benchmark fit from 88 to 60 (5e5: 58 to 50) at the same tolerance. Costs one product.
   */
  RowSums,
};

/**
 * Solves A x = b by conjugate gradients with a diagonal preconditioner, starting from x = 0, until
 * |b - A x| <= tolerance |b| or maxIterations. Reductions are deterministic (DeterministicSum).
 * ctx.AbortRequested is polled once per iteration, and ctx.Progress receives the fraction of the
 * residual reduction achieved so far, log(|r| / |b|) / log(tolerance), once per iteration.
 */
ConjugateGradientReport SolveDiagonalPCG(const ExecutionContext& ctx, const QuantizedSymmetricMatrix& A,
  const double* b, double* x, double tolerance, int maxIterations,
  DiagonalPreconditioner preconditioner = DiagonalPreconditioner::MatrixDiagonal);

/// The same with b of A's size and x resized to it.
inline ConjugateGradientReport SolveDiagonalPCG(const ExecutionContext& ctx,
  const QuantizedSymmetricMatrix& A, const std::vector<double>& b, std::vector<double>& x,
  double tolerance, int maxIterations,
  DiagonalPreconditioner preconditioner = DiagonalPreconditioner::MatrixDiagonal)
{
  x.resize(A.GetNumberOfRows());
  return SolveDiagonalPCG(ctx, A, b.data(), x.data(), tolerance, maxIterations, preconditioner);
}

} // namespace rv

#endif
