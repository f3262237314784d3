#include "cfd/face_interp.h"

#include <algorithm>
#include <cmath>

namespace bedlab::cfd {

namespace {
// Two sample indices and the weight of the upper one for coordinate s (in sample units) on
// samples 0..count-1, held constant outside.
struct Bracket {
  int lo, hi;
  double t;
};
Bracket bracket(double s, int count) {
  if (count <= 1 || s <= 0) return {0, 0, 0.0};
  if (s >= count - 1) return {count - 1, count - 1, 0.0};
  int lo = static_cast<int>(std::floor(s));
  return {lo, lo + 1, s - lo};
}
}  // namespace

namespace {
// Field of the faces normal to a at x, from the sample coordinates of x along each axis: s[b]
// on the faces' own axis (b == a), s[b] - 1/2 on the others (the faces' centres).
double interpolate_at(const Grid& g, int a, const std::vector<double>& field, const double s[3]) {
  const auto dims = g.face_dims(a);
  Bracket br[3];
  for (int b = 0; b < 3; ++b) br[b] = bracket(s[b] - (b == a ? 0.0 : 0.5), dims[b]);
  double v = 0;
  for (int kk = 0; kk < 2; ++kk)
    for (int jj = 0; jj < 2; ++jj)
      for (int ii = 0; ii < 2; ++ii) {
        double w = (ii ? br[0].t : 1 - br[0].t) * (jj ? br[1].t : 1 - br[1].t) * (kk ? br[2].t : 1 - br[2].t);
        if (w == 0) continue;
        std::array<int, 3> q{ii ? br[0].hi : br[0].lo, jj ? br[1].hi : br[1].lo, kk ? br[2].hi : br[2].lo};
        v += w * field[g.face(a, q)];
      }
  return v;
}
}  // namespace

Vec3 interpolate_faces(const Grid& g, const std::array<std::vector<double>, 3>& field, const Vec3& x) {
  const double s[3] = {x[0] / g.h[0], x[1] / g.h[1], x[2] / g.h[2]};  // (shared by the three)
  return {interpolate_at(g, 0, field[0], s), interpolate_at(g, 1, field[1], s), interpolate_at(g, 2, field[2], s)};
}

double superficial_face_velocity(const GasState& s, int a, int f) {
  const int m = s.grid.face_coords(a, f)[a];
  if (a == 1 && m == 0) return s.inlet_superficial_m_per_s;
  if (a != 1 && (m == 0 || m == s.grid.n[a])) return 0.0;
  return s.face_eps(a, f) * s.vel[a][f];
}

void superficial_velocity(const GasState& s, std::array<std::vector<double>, 3>& flux) {
  for (int a = 0; a < 3; ++a) {
    flux[a].resize(s.grid.faces(a));
    for (int f = 0; f < s.grid.faces(a); ++f) flux[a][f] = superficial_face_velocity(s, a, f);
  }
}

namespace {
// Steady half-cell momentum balance of cell c along axis a (model A, drag only):
// -eps_c dp/da = B_c u_c - S_c with the interstitial u_c = phi / eps_c for superficial flux phi,
// so the pressure falls by (h_a / 2) (B_c phi / eps_c - S_c) / eps_c over half the cell. The
// same balance the momentum CV of a face integrates per half (momentum.cpp).
double half_cell_drop(const GasState& s, int a, int c, double phi) {
  const double e = s.eps[c];
  return 0.5 * s.grid.h[a] * (s.drag_coef[c] * phi / e - s.drag_src[a][c]) / e;
}
}  // namespace

double face_pressure(const GasState& s, int a, int f) {
  const Grid& g = s.grid;
  auto q = g.face_coords(a, f);
  const int m = q[a];
  if (a == 1 && m == g.n[1]) return 0.0;  // outlet
  if (m == 0 && a == 1) {  // inlet: the bottom cell's gradient continued, with the drag of the
    // lower half taken at the inlet flux U instead of the flux of the face above (p_0 + drop(U)
    // plus half the inertial/viscous rest of the face-1 balance).
    const int c0 = g.cell(q);
    auto qa = q;
    qa[1] = 1;
    const int f1 = g.face(1, qa);
    return 2 * s.p[c0] - face_pressure(s, 1, f1) + half_cell_drop(s, 1, c0, s.inlet_superficial_m_per_s) -
           half_cell_drop(s, 1, c0, superficial_face_velocity(s, 1, f1));
  }
  if (m == g.n[a]) q[a] = m - 1;  // slip walls: the adjacent cell's pressure
  if (m == 0 || m == g.n[a]) return s.p[g.cell(q)];
  auto ql = q;
  ql[a] = m - 1;
  const int L = g.cell(ql), R = g.cell(q);
  // Mean of the two one-sided half-cell estimates; exact where the face momentum balance is
  // drag-dominated (pL - pR = drop_L + drop_R), the viscous/inertial rest split evenly.
  const double phi = superficial_face_velocity(s, a, f);
  return 0.5 * ((s.p[L] - half_cell_drop(s, a, L, phi)) + (s.p[R] + half_cell_drop(s, a, R, phi)));
}

void cell_pressure_gradient(const GasState& s, std::vector<Vec3>& grad) {
  const Grid& g = s.grid;
  grad.assign(g.cells(), Vec3{});
  for (int c = 0; c < g.cells(); ++c) {
    const auto q = g.cell_coords(c);
    for (int a = 0; a < 3; ++a) {
      auto qh = q;
      qh[a] += 1;
      grad[c][a] = (face_pressure(s, a, g.face(a, qh)) - face_pressure(s, a, g.face(a, q))) / g.h[a];
    }
  }
}

Vec3 cell_velocity(const GasState& s, int cell) {
  const Grid& g = s.grid;
  auto q = g.cell_coords(cell);
  Vec3 u;
  for (int a = 0; a < 3; ++a) {
    auto qh = q;
    qh[a] += 1;
    u[a] = 0.5 * (s.vel[a][g.face(a, q)] + s.vel[a][g.face(a, qh)]);
  }
  return u;
}

}  // namespace bedlab::cfd
