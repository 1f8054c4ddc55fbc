// SPDX-License-Identifier: BSD-3-Clause
// RidgeValley numerical core (no VTK): Wendland's C^4 compactly supported kernel and its derivatives.
#ifndef rvWendland_h
#define rvWendland_h

#include "rvJet.h"

#include <cmath>

namespace rv
{

/**
 * Wendland's psi_{3,2}, positive definite on R^3 and C^4, normalised so that phi(0) = 1:
 *
 *   psi(s) = (1 - s)^6 (35 s^2 + 18 s + 3) / 3   for 0 <= s < 1, and 0 for s >= 1,
 *
 * used as phi_sigma(x) = psi(|x - c| / sigma) with support radius sigma. Normalising to phi(0) = 1 makes
 * the regularisation (Phi + rho I) of the paper's rho = 0.1 relative to the kernel's peak.
 *
 * Derivatives of the radial function phi(x) = psi(r / sigma), u = x - c, r = |u|, use the scalar
 * coefficients
 *
 *   A = psi'(s) / (sigma r),  B = A'(r) / r,  C = B'(r) / r,  D = C'(r) / r,
 *
 * which for this psi are
 *
 *   A = -(56/3) (5s + 1)(1 - s)^5 / sigma^2      B = 560 (1 - s)^4 / sigma^4
 *   C r = -2240 (1 - s)^3 / sigma^5              D r^3 = 2240 (1 - s)^2 (1 + 2s) / sigma^5
 *
 * so that
 *
 *   phi_a    = A u_a
 *   phi_ab   = A d_ab + B u_a u_b
 *   phi_abc  = B (d_ab u_c + d_ac u_b + d_bc u_a) + C u_a u_b u_c
 *   phi_abcd = B (d_ab d_cd + d_ac d_bd + d_ad d_bc) + C (six terms d_.. u_. u_.) + D u_a u_b u_c u_d.
 *
 * C and D are singular at r = 0 but the products with u are not: C u u u = (C r) r^2 uhat^3 and
 * D u^4 = (D r^3) r uhat^4 both vanish at the centre, where phi_abc = 0 and phi_abcd is B times the
 * isotropic tensor. The kernel is therefore C^4 everywhere, including at its centre and its support
 * boundary (every coefficient has a factor (1 - s)^2 or higher).
 */
struct WendlandC4
{
  static double Value(double s)
  {
    if (s >= 1.0)
    {
      return 0.0;
    }
    const double t = 1.0 - s;
    const double t2 = t * t;
    const double t6 = t2 * t2 * t2;
    return t6 * (35.0 * s * s + 18.0 * s + 3.0) * (1.0 / 3.0);
  }

  /// d psi / ds.
  static double Derivative(double s)
  {
    if (s >= 1.0)
    {
      return 0.0;
    }
    const double t = 1.0 - s;
    const double t2 = t * t;
    return -(56.0 / 3.0) * s * (5.0 * s + 1.0) * t2 * t2 * t;
  }

  /**
   * The smallest s (to double precision, by bisection on [0, 1]) with psi(s) < v for 0 < v <= 1:
   * psi decreases on [0, 1], so psi < v beyond it. 1 for v <= 0 (psi is never negative).
   */
  static double RadiusBelowValue(double v)
  {
    if (!(v > 0.0))
    {
      return 1.0;
    }
    double lo = 0.0, hi = 1.0; // psi(lo) >= v > psi(hi)
    for (int i = 0; i < 64 && hi - lo > 0.0; ++i)
    {
      const double mid = 0.5 * (lo + hi);
      if (mid <= lo || mid >= hi)
      {
        break;
      }
      (Value(mid) < v ? hi : lo) = mid;
    }
    return hi;
  }
};

/**
 * The radial coefficients of phi at a given offset: Phi = phi, A, B, Cr = C r, Dr3 = D r^3 (see
 * WendlandC4). Only those needed for `order` are computed.
 */
struct RadialCoefficients
{
  double Phi = 0.0;
  double A = 0.0;
  double B = 0.0;
  double Cr = 0.0;
  double Dr3 = 0.0;

  /// s = r / sigma < 1 is assumed; invSigma = 1 / sigma.
  void Compute(double s, double invSigma, int order)
  {
    const double invSigma2 = invSigma * invSigma;
    const double t = 1.0 - s;
    const double t2 = t * t;
    const double t4 = t2 * t2;
    this->Phi = t4 * t2 * (35.0 * s * s + 18.0 * s + 3.0) * (1.0 / 3.0);
    if (order < 1)
    {
      return;
    }
    this->A = -(56.0 / 3.0) * (5.0 * s + 1.0) * t4 * t * invSigma2;
    if (order < 2)
    {
      return;
    }
    const double invSigma4 = invSigma2 * invSigma2;
    this->B = 560.0 * t4 * invSigma4;
    if (order < 3)
    {
      return;
    }
    const double invSigma5 = invSigma4 * invSigma;
    this->Cr = -2240.0 * t2 * t * invSigma5;
    if (order < 4)
    {
      return;
    }
    this->Dr3 = 2240.0 * t2 * (1.0 + 2.0 * s) * invSigma5;
  }
};

/**
 * Derivatives of phi_sigma(|u|) with respect to x (u = x - c) up to `order` (0..4), written to `phi`.
 * Zero outside the support.
 */
void KernelJet(const double u[3], double sigma, int order, Jet& phi);

/**
 * Derivatives of phi_sigma(|u|) (u = x - c) up to `order`, for the hot loop: r2 = |u|^2 < sigma^2 is
 * guaranteed by the caller, invSigma = 1 / sigma. Same values as KernelJet.
 */
void KernelJetInRange(const double u[3], double r2, double invSigma, int order, Jet& phi);

/**
 * Adds g(x) phi(x) with g(x) = m . u (a local linear approximation, u = x - c, grad g = m) to `acc`,
 * given phi's jet, by Leibniz' rule (grad^2 g = 0):
 *
 *   value  g phi
 *   a      m_a phi + g phi_a
 *   ab     g phi_ab + m_a phi_b + m_b phi_a
 *   abc    g phi_abc + m_a phi_bc + m_b phi_ac + m_c phi_ab
 *   abcd   g phi_abcd + m_a phi_bcd + m_b phi_acd + m_c phi_abd + m_d phi_abc.
 */
void AccumulateLinearTimesKernel(const double u[3], const double m[3], const Jet& phi, int order, Jet& acc);

/// acc += w * jet (orders up to `order`).
void AccumulateScaled(double w, const Jet& jet, int order, Jet& acc);

/**
 * The jet of the quotient Q = N / S up to `order`, from the jets of N and S (S > 0), by solving
 * N = Q S order by order with Leibniz' rule:
 *   Q_a    = (N_a - Q S_a) / S
 *   Q_ab   = (N_ab - Q_a S_b - Q_b S_a - Q S_ab) / S
 *   Q_abc  = (N_abc - [Q_ab S_c]_3 - [Q_a S_bc]_3 - Q S_abc) / S
 *   Q_abcd = (N_abcd - [Q_abc S_d]_4 - [Q_ab S_cd]_6 - [Q_a S_bcd]_4 - Q S_abcd) / S
 * where [.]_k sums the k distinct index assignments.
 */
void QuotientJet(const Jet& N, const Jet& S, int order, Jet& Q);

} // namespace rv

#endif
