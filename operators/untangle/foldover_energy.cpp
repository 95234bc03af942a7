#include "untangle/foldover_energy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hexforge/kernel/hex_tables.hpp"

namespace hexforge::operators::untangle {

using kernel::Vec3;

double chi(double d, double eps) {
  const double r = std::sqrt(eps * eps + d * d);
  // For D < 0 the sum D + r cancels; its conjugate form keeps every bit that is there.
  return d >= 0 ? 0.5 * (d + r) : 0.5 * eps * eps / (r - d);
}

namespace {

struct Frame {
  Vec3 a, b, c;  // the columns of G
};

// f(G / s) and its gradient with respect to G's columns.
struct SampleResult {
  double energy, det;
  bool aboveFloor;
  Frame dG;
};

SampleResult sample(const Frame& g, double invScale, double eps, double theta, double floor) {
  const Vec3 ja = g.a * invScale, jb = g.b * invScale, jc = g.c * invScale;
  // The cofactor columns: d det / d (ja, jb, jc).
  const Vec3 bc = jb.cross(jc), ca = jc.cross(ja), ab = ja.cross(jb);
  const double d = ja.dot(bc);
  const double la = ja.squaredNorm(), lb = jb.squaredNorm(), lc = jc.squaredNorm();
  const double t = la + lb + lc;
  const double r = std::sqrt(eps * eps + d * d);
  const double c = d >= 0 ? 0.5 * (d + r) : 0.5 * eps * eps / (r - d);
  const double dc = c / r;  // dχ/dD
  const double q = std::sqrt(t / 3);
  const double f1 = (t / 3) * q / c;
  const double f2 = (1 + d * d) / c;
  SampleResult out;
  out.energy = (1 - theta) * f1 + theta * f2;
  out.det = d;
  out.aboveFloor = d > 0 && d * d > floor * floor * (la * lb * lc);
  // df/dJ = (1-θ) q/χ J + [θ (2D - f2 χ') - (1-θ) f1 χ'] / χ cof(J); df/dG = df/dJ / s.
  const double kJ = (1 - theta) * q / c * invScale;
  const double kCof = (theta * (2 * d - f2 * dc) - (1 - theta) * f1 * dc) / c * invScale;
  out.dG = {kJ * ja + kCof * bc, kJ * jb + kCof * ca, kJ * jc + kCof * ab};
  return out;
}

}  // namespace

HexEnergy hexEnergy(const std::array<Vec3, 8>& p, double invScale, double eps, double theta, double floor,
                    std::array<Vec3, 8>* gradient) {
  HexEnergy out;
  out.minDet = std::numeric_limits<double>::infinity();
  if (gradient) gradient->fill(Vec3::Zero());
  auto account = [&](const SampleResult& s) {
    out.energy += s.energy;
    out.minDet = std::min(out.minDet, s.det);
    if (!s.aboveFloor) ++out.samplesAtOrBelowFloor;
  };
  for (int corner = 0; corner < 8; ++corner) {
    const auto& n = kernel::hex::kCornerFrame[corner];
    const SampleResult s = sample({p[n[0]] - p[corner], p[n[1]] - p[corner], p[n[2]] - p[corner]}, invScale, eps,
                                  theta, floor);
    account(s);
    if (!gradient) continue;
    auto& gr = *gradient;
    gr[n[0]] += s.dG.a;
    gr[n[1]] += s.dG.b;
    gr[n[2]] += s.dG.c;
    gr[corner] -= s.dG.a + s.dG.b + s.dG.c;
  }
  // The centre: the kernel's principal axes (quality.cpp), a quarter of each.
  const Vec3 xi = (p[1] - p[0]) + (p[2] - p[3]) + (p[5] - p[4]) + (p[6] - p[7]);
  const Vec3 eta = (p[3] - p[0]) + (p[2] - p[1]) + (p[7] - p[4]) + (p[6] - p[5]);
  const Vec3 zeta = (p[4] - p[0]) + (p[5] - p[1]) + (p[6] - p[2]) + (p[7] - p[3]);
  const SampleResult s = sample({0.25 * xi, 0.25 * eta, 0.25 * zeta}, invScale, eps, theta, floor);
  account(s);
  if (gradient) {
    auto& gr = *gradient;
    const Vec3 a = 0.25 * s.dG.a, b = 0.25 * s.dG.b, c = 0.25 * s.dG.c;
    // xi: + {1, 2, 5, 6}, - {0, 3, 4, 7}; eta: + {2, 3, 6, 7}, - {0, 1, 4, 5}; zeta: + {4..7}, - {0..3}.
    gr[0] += -a - b - c;
    gr[1] += a - b - c;
    gr[2] += a + b - c;
    gr[3] += -a + b - c;
    gr[4] += -a - b + c;
    gr[5] += a - b + c;
    gr[6] += a + b + c;
    gr[7] += -a + b + c;
  }
  return out;
}

}  // namespace hexforge::operators::untangle
