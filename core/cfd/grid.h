// The staggered (MAC) finite-volume grid of the CFD-DEM gas (Patankar 1980, ch. 6).
//
// Box [0, L] per axis (y vertical, gas flows +y), n[a] cells of edge h[a]. Scalars (pressure,
// void fraction) live at cell centres, cell (i, j, k) at index (k*ny + j)*nx + i (the layout of
// GasField3D). Velocity component a lives on the faces normal to axis a: face (i, j, k) with
// q[a] in [0, n[a]] lies between cells q[a]-1 and q[a]; its index is the cell formula with
// n[a] + 1 in place of n[a].
#pragma once
#include <array>

namespace bedlab::cfd {

struct Grid {
  std::array<int, 3> n{1, 1, 1};
  std::array<double, 3> h{1, 1, 1};

  int cells() const { return n[0] * n[1] * n[2]; }
  int cell(int i, int j, int k) const { return (k * n[1] + j) * n[0] + i; }
  int cell(const std::array<int, 3>& q) const { return cell(q[0], q[1], q[2]); }
  std::array<int, 3> face_dims(int a) const {
    auto m = n;
    m[a] += 1;
    return m;
  }
  int faces(int a) const {
    auto m = face_dims(a);
    return m[0] * m[1] * m[2];
  }
  int face(int a, const std::array<int, 3>& q) const {
    auto m = face_dims(a);
    return (q[2] * m[1] + q[1]) * m[0] + q[0];
  }
  std::array<int, 3> face_coords(int a, int f) const {
    auto m = face_dims(a);
    return {f % m[0], (f / m[0]) % m[1], f / (m[0] * m[1])};
  }
  std::array<int, 3> cell_coords(int c) const { return {c % n[0], (c / n[0]) % n[1], c / (n[0] * n[1])}; }
  double volume() const { return h[0] * h[1] * h[2]; }
  double area(int a) const { return volume() / h[a]; }  // face normal to axis a
  double length(int a) const { return n[a] * h[a]; }
};

}  // namespace bedlab::cfd
