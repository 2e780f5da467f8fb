// The density along a ray inside one cell of voxel samples, as a polynomial in Bernstein form
// (internal to npr; the DF3 and the OpenVDB crossing finders share it).
//
// Along the ray, inside one cell, each axis's fraction is affine in the cell-local parameter
// s in [0,1]: f_a(s) = f_a0 + (f_a1 - f_a0) s, with f_a0, f_a1 the fractions where the ray
// enters and leaves the cell. The interpolant is a tensor product
//     d(s) = sum_{i,j,k} S_ijk  w_i(f_x(s)) w_j(f_y(s)) w_k(f_z(s))
// with per-axis weights of degree p (nearest p = 0: w = 1; trilinear p = 1: w_0 = 1-f,
// w_1 = f; tricubic p = 3: Catmull-Rom, catmull_rom.h). Each composed weight w_i(f_a(s)) is a
// polynomial of degree p in s, with Bernstein coefficients W_a[i][q] (q = 0..p) given by its
// blossom at (f_a0 repeated p-q times, f_a1 repeated q times):
//     p = 1:  W[i] = ( w_i(f0), w_i(f1) )
//     p = 3:  g(x) = a0 + a1 x + a2 x^2 + a3 x^3  ->
//             W[0] = g(f0),                W[3] = g(f1),
//             W[1] = a0 + a1 (2f0+f1)/3 + a2 (f0^2+2 f0 f1)/3 + a3 f0^2 f1,
//             W[2] = a0 + a1 (f0+2f1)/3 + a2 (2 f0 f1+f1^2)/3 + a3 f0 f1^2.
// The product of three degree-p Bernstein polynomials has degree 3p and coefficients
//     b_m = sum_{qx+qy+qz=m} C(p,qx) C(p,qy) C(p,qz) / C(3p,m) * T[qx][qy][qz],
//     T[qx][qy][qz] = sum_{i,j,k} S_ijk W_x[i][qx] W_y[j][qy] W_z[k][qz]
// (trilinear: a cubic, whose b_1, b_2 are the averages of the three "mixed corner" values;
// tricubic: degree 9). bernstein.h then finds the first s where d(s) reaches a threshold.
//
// A bound of the interpolant over a cell (or a block of cells) from the min m and max M of
// the samples it uses: M for nearest and trilinear (convex combinations), M + 0.4766 (M - m)
// for tricubic (kTricubicOvershoot, density_lookup.h).
#ifndef NPR_SRC_CELL_POLYNOMIAL_H
#define NPR_SRC_CELL_POLYNOMIAL_H

#include "axis_grid.h"
#include "bernstein.h"
#include "catmull_rom.h"
#include "npr/density_lookup.h"

namespace npr {
namespace detail {

class CellPolynomial {
 public:
  explicit CellPolynomial(Interpolation mode)
      : mode_(mode),
        m_(stencilSize(mode)),
        p_(mode == Interpolation::Nearest ? 0 : (mode == Interpolation::Trilinear ? 1 : 3)) {
    for (int x = 0; x <= p_; ++x)
      for (int y = 0; y <= p_; ++y)
        for (int z = 0; z <= p_; ++z)
          productWeight_[x][y][z] =
              binomial(p_, x) * binomial(p_, y) * binomial(p_, z) / binomial(3 * p_, x + y + z);
  }

  Interpolation mode() const { return mode_; }
  int stencil() const { return m_; }  // samples per axis

  double bound(double smin, double smax) const {
    return mode_ == Interpolation::Tricubic ? smax + kTricubicOvershoot * (smax - smin) : smax;
  }

  // d(s) on the piece of the ray where each axis's fraction runs from f0[a] to f1[a];
  // S[k][j][i] are the stencil's samples (z, y, x).
  Bernstein alongRay(const double S[4][4][4], const double f0[3], const double f1[3]) const {
    Bernstein poly;
    poly.degree = 3 * p_;
    if (p_ == 0) {
      poly.b[0] = S[0][0][0];
      return poly;
    }
    double W[3][4][4];  // [axis][stencil i][Bernstein q]
    for (int a = 0; a < 3; ++a) axisWeights(f0[a], f1[a], W[a]);
    // T[qz][qy][qx] by contracting one axis at a time.
    double A[4][4][4], B[4][4][4], Tq[4][4][4];
    for (int k = 0; k < m_; ++k)
      for (int j = 0; j < m_; ++j)
        for (int qx = 0; qx <= p_; ++qx) {
          double s = 0;
          for (int i = 0; i < m_; ++i) s += S[k][j][i] * W[0][i][qx];
          A[k][j][qx] = s;
        }
    for (int k = 0; k < m_; ++k)
      for (int qy = 0; qy <= p_; ++qy)
        for (int qx = 0; qx <= p_; ++qx) {
          double s = 0;
          for (int j = 0; j < m_; ++j) s += A[k][j][qx] * W[1][j][qy];
          B[k][qy][qx] = s;
        }
    for (int qz = 0; qz <= p_; ++qz)
      for (int qy = 0; qy <= p_; ++qy)
        for (int qx = 0; qx <= p_; ++qx) {
          double s = 0;
          for (int k = 0; k < m_; ++k) s += B[k][qy][qx] * W[2][k][qz];
          Tq[qz][qy][qx] = s;
        }
    for (int i = 0; i <= poly.degree; ++i) poly.b[i] = 0;
    for (int qz = 0; qz <= p_; ++qz)
      for (int qy = 0; qy <= p_; ++qy)
        for (int qx = 0; qx <= p_; ++qx) poly.b[qx + qy + qz] += productWeight_[qx][qy][qz] * Tq[qz][qy][qx];
    return poly;
  }

 private:
  Interpolation mode_;
  int m_, p_;
  double productWeight_[4][4][4];  // C(p,qx)C(p,qy)C(p,qz)/C(3p,qx+qy+qz)

  static double binomial(int n, int k) {
    double r = 1;
    for (int i = 1; i <= k; ++i) r = r * double(n - k + i) / double(i);
    return r;
  }

  // Bernstein coefficients W[i][q] of each stencil weight composed with f(s) = f0 + (f1-f0) s.
  void axisWeights(double f0, double f1, double W[4][4]) const {
    if (p_ == 1) {
      W[0][0] = 1.0 - f0;
      W[0][1] = 1.0 - f1;
      W[1][0] = f0;
      W[1][1] = f1;
      return;
    }
    for (int i = 0; i < 4; ++i) {
      const double* q = kCatmullRomPower[i];
      W[i][0] = ((q[3] * f0 + q[2]) * f0 + q[1]) * f0 + q[0];
      W[i][1] = q[0] + q[1] * (2 * f0 + f1) / 3 + q[2] * (f0 * f0 + 2 * f0 * f1) / 3 + q[3] * f0 * f0 * f1;
      W[i][2] = q[0] + q[1] * (f0 + 2 * f1) / 3 + q[2] * (2 * f0 * f1 + f1 * f1) / 3 + q[3] * f0 * f1 * f1;
      W[i][3] = ((q[3] * f1 + q[2]) * f1 + q[1]) * f1 + q[0];
    }
  }
};

}  // namespace detail
}  // namespace npr

#endif
