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

double interpolate_face(const Grid& g, int a, const std::vector<double>& field, const Vec3& x) {
  const auto dims = g.face_dims(a);
  Bracket br[3];
  for (int b = 0; b < 3; ++b) {
    double s = x[b] / g.h[b] - (b == a ? 0.0 : 0.5);
    br[b] = bracket(s, dims[b]);
  }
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

Vec3 interpolate_faces(const Grid& g, const std::array<std::vector<double>, 3>& field, const Vec3& x) {
  return {interpolate_face(g, 0, field[0], x), interpolate_face(g, 1, field[1], x), interpolate_face(g, 2, field[2], x)};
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

double face_pressure(const GasState& s, int a, int f) {
  const Grid& g = s.grid;
  auto q = g.face_coords(a, f);
  const int m = q[a];
  if (a == 1 && m == g.n[1]) return 0.0;  // outlet
  if (m == 0 && a == 1) {                  // inlet
    const double p0 = s.p[g.cell(q)];
    auto qa = q;
    qa[1] = 1;
    return 2 * p0 - face_pressure(s, 1, g.face(1, qa));
  }
  if (m == g.n[a]) q[a] = m - 1;  // slip walls: the adjacent cell's pressure
  if (m == 0 || m == g.n[a]) return s.p[g.cell(q)];
  auto ql = q;
  ql[a] = m - 1;
  const int L = g.cell(ql), R = g.cell(q);
  const double rl = s.drag_coef[L] / (s.eps[L] * s.eps[L]), rr = s.drag_coef[R] / (s.eps[R] * s.eps[R]);
  const double w = (rl + rr > 0) ? rl / (rl + rr) : 0.5;
  return s.p[L] + w * (s.p[R] - s.p[L]);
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
