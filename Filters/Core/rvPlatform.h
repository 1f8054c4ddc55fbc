// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): the one place where compiler-, CPU- and OS-specific features
// are detected. The rest of the core uses these macros only; where a feature is missing (another
// compiler, CPU or operating system) the portable code compiles alone and gives the same results.
#ifndef rvPlatform_h
#define rvPlatform_h

/// RV_ALWAYS_INLINE: inline, and forced where the compiler can be told so.
#if defined(__GNUC__) || defined(__clang__)
#define RV_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define RV_ALWAYS_INLINE inline
#endif

/// RV_HAVE_WIDE_KERNELS: x86-64 with GCC or clang, so the hand-written AVX-512 kernels (immintrin.h,
/// per-function target attributes, __builtin_cpu_supports) are compiled; they run only where the CPU
/// has AVX-512F and WideKernelsEnabled() is true. Define RV_DISABLE_WIDE_KERNELS to leave them out.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) &&                            \
  !defined(RV_DISABLE_WIDE_KERNELS)
#define RV_HAVE_WIDE_KERNELS 1
#define RV_WIDE_TARGET(isa) __attribute__((target(isa)))
#endif

/// RV_CLONES: a portable function compiled once per instruction set (AVX-512F, Haswell's AVX2, the
/// baseline), the dynamic loader choosing the CPU's (GNU indirect functions: ELF targets, GCC or
/// clang >= 14). The clones round alike: the files that use it are compiled without contraction.
#if defined(RV_HAVE_WIDE_KERNELS) && defined(__ELF__) &&                                           \
  (!defined(__clang__) || __clang_major__ >= 14)
#define RV_CLONES __attribute__((target_clones("avx512f", "arch=haswell", "default")))
#else
#define RV_CLONES
#endif

/// RV_HAVE_HUGE_PAGES: Linux, whose madvise(MADV_HUGEPAGE) asks for transparent huge pages
/// (rvUninitializedAllocator.h); elsewhere large blocks are plain allocations.
#if defined(__linux__)
#define RV_HAVE_HUGE_PAGES 1
#endif

namespace rv
{
/**
 * Whether the hand-written wide kernels may run: true unless the environment variable
 * RIDGEVALLEY_PORTABLE is set to a value other than "" or "0" when the process first asks (then the
 * portable kernels run on every CPU; the lines are the same). The initial state of
 * AllowWideLevelSums and AllowWideMatrixProduct.
 */
bool WideKernelsEnabled();
} // namespace rv

#endif
