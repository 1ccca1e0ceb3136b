#include "SphereMeshes.h"
#include <algorithm>
#include <chrono>
#include <cstdio>
using Clock = std::chrono::steady_clock;
using glm::dvec3;
template<int V>
__attribute__((noinline)) void MaxV(const std::vector<glm::vec3>& p, const std::vector<std::int64_t>& off, const std::vector<std::int64_t>& conn, std::vector<glm::vec3>& n)
{
  std::fill(n.begin(), n.end(), glm::vec3(0));
  const std::size_t nf = off.size() - 1; const std::uint64_t np = p.size(), cs = conn.size();
  for (std::size_t f = 0; f < nf; ++f)
  {
    std::int64_t b = 3 * f;
    if constexpr (V >= 1) {
      b = off[f]; const std::int64_t e = off[f + 1];
      if (!(b >= 0 && e - b == 3 && std::uint64_t(e) <= cs)) continue;
    }
    const auto a = conn[b], bb = conn[b + 1], c = conn[b + 2];
    if constexpr (V >= 2) { if (std::uint64_t(a) >= np || std::uint64_t(bb) >= np || std::uint64_t(c) >= np) continue; }
    const dvec3 q0(p[a]), q1(p[bb]), q2(p[c]);
    const dvec3 e0 = q2 - q1, e1 = q0 - q2, e2 = q1 - q0;
    const double L0 = glm::dot(e0, e0), L1 = glm::dot(e1, e1), L2 = glm::dot(e2, e2);
    const dvec3 x = glm::cross(e1, e2);
    if constexpr (V >= 3) {
      const double c2 = glm::dot(x, x);
      if (!(c2 > 1e-4 * L1 * L2 && std::isfinite(L0 + L1 + L2))) continue;
    }
    const double prod = L0 * L1 * L2;
    if constexpr (V >= 4) { if (!(prod > 1e-300 && prod < 1e300)) continue; }
    const dvec3 w = x * (1.0 / prod);
    n[a] += glm::vec3(w * L0); n[bb] += glm::vec3(w * L1); n[c] += glm::vec3(w * L2);
  }
}
template<class F> double Med(F f) { std::vector<double> t; for (int i = 0; i < 9; ++i) { auto a = Clock::now(); f(); t.push_back(std::chrono::duration<double, std::milli>(Clock::now() - a).count()); } std::sort(t.begin(), t.end()); return t[4]; }
int main()
{
  spheremesh::Mesh m = spheremesh::UVSphere(2000, 1001);
  std::vector<glm::vec3> pf(m.points.begin(), m.points.end());
  std::vector<glm::vec3> out(pf.size());
  for (int r = 0; r < 2; ++r)
  std::printf("v0 %.2f v1 %.2f v2 %.2f v3 %.2f v4 %.2f\n", Med([&]{MaxV<0>(pf, m.offsets, m.connectivity, out);}), Med([&]{MaxV<1>(pf, m.offsets, m.connectivity, out);}), Med([&]{MaxV<2>(pf, m.offsets, m.connectivity, out);}), Med([&]{MaxV<3>(pf, m.offsets, m.connectivity, out);}), Med([&]{MaxV<4>(pf, m.offsets, m.connectivity, out);}));
}
