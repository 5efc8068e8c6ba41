#include "passes/mesh_normals.hpp"

#include <algorithm>
#include <cmath>

#include "ir/transform.hpp"

namespace scenec {

std::vector<float> angle_weighted_vertex_normals(const std::vector<float>& P, const std::vector<int32_t>& indices) {
  const size_t nv = P.size() / 3;
  std::vector<Vec3> acc(nv, Vec3::Zero());
  auto at = [&](int32_t i) { return Vec3(P[3 * size_t(i)], P[3 * size_t(i) + 1], P[3 * size_t(i) + 2]); };
  for (size_t f = 0; f + 2 < indices.size(); f += 3) {
    const int32_t id[3] = {indices[f], indices[f + 1], indices[f + 2]};
    if (std::any_of(id, id + 3, [&](int32_t i) { return i < 0 || size_t(i) >= nv; })) continue;
    const Vec3 v[3] = {at(id[0]), at(id[1]), at(id[2])};
    Vec3 n = (v[1] - v[0]).cross(v[2] - v[0]);
    const double len = n.norm();
    if (!(len > 0)) continue;
    n /= len;
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = v[(k + 1) % 3] - v[k], b = v[(k + 2) % 3] - v[k];
      const double la = a.norm(), lb = b.norm();
      if (!(la > 0) || !(lb > 0)) continue;
      const double angle = std::acos(std::clamp(a.dot(b) / (la * lb), -1.0, 1.0));
      acc[size_t(id[k])] += n * angle;
    }
  }
  std::vector<float> N(3 * nv);
  for (size_t i = 0; i < nv; ++i) {
    Vec3 n = acc[i];
    const double len = n.norm();
    n = len > 0 ? Vec3(n / len) : Vec3(0, 0, 1);
    N[3 * i] = float(n.x()), N[3 * i + 1] = float(n.y()), N[3 * i + 2] = float(n.z());
  }
  return N;
}

}  // namespace scenec
