// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: li::FaceNormals and li::PointNormals on a mesh decoded
// from the input (float or double points with NaN/Inf/huge/tiny coordinates,
// polygons of 1-6 points with repeated and out-of-range ids, any weighting).
// Checks: every normal is finite and either unit or (0, 0, 0) exactly when
// the validity mask says so, the counts match the masks, and 1, 2 and 3
// threads give bit-identical results.
#include "FuzzInput.h"

#include "li/PointNormals.h"

#include <glm/geometric.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace
{
using li::fuzz::FuzzInput;

[[noreturn]] void Fail(const char* what, std::size_t i)
{
  std::fprintf(stderr, "FuzzPointNormals: %s (element %zu)\n", what, i);
  std::abort();
}

template<typename N>
void CheckNormals(const std::vector<li::Vec3<N>>& normals,
  const std::vector<std::uint8_t>& valid,
  std::size_t invalidCount)
{
  std::size_t invalid = 0;
  for (std::size_t i = 0; i < normals.size(); ++i)
  {
    const li::Vec3<N>& n = normals[i];
    if (!(std::isfinite(n.x) && std::isfinite(n.y) && std::isfinite(n.z)))
    {
      Fail("non-finite normal", i);
    }
    if (valid[i])
    {
      if (std::abs(static_cast<double>(glm::length(n)) - 1.0) > 1e-5)
      {
        Fail("valid normal is not unit", i);
      }
    }
    else
    {
      ++invalid;
      if (n != li::Vec3<N>(N(0)))
      {
        Fail("invalid element has a non-zero normal", i);
      }
    }
  }
  if (invalid != invalidCount)
  {
    Fail("the count differs from the mask", invalid);
  }
}

template<typename P>
void Run(FuzzInput& in)
{
  const std::size_t numPoints = in.Below(160);
  std::vector<li::Vec3<P>> points(numPoints);
  for (auto& p : points)
  {
    const std::array<double, 3> v = in.Plausible3();
    p = li::Vec3<P>(static_cast<P>(v[0]), static_cast<P>(v[1]), static_cast<P>(v[2]));
  }
  std::vector<std::int64_t> offsets{ 0 };
  std::vector<std::int64_t> connectivity;
  const std::size_t numCells = in.Below(240);
  for (std::size_t c = 0; c < numCells; ++c)
  {
    const std::size_t size = 1 + in.Below(6);
    for (std::size_t k = 0; k < size; ++k)
    {
      const std::uint8_t kind = in.Byte();
      // Mostly valid ids, sometimes out of range or negative.
      connectivity.push_back(
        kind == 255 ? -1 : static_cast<std::int64_t>(in.Below(numPoints + (kind == 254 ? 9 : 0))));
    }
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
  li::PolygonCells cells{ { offsets.data(), offsets.size() },
    { connectivity.data(), connectivity.size() } };

  std::vector<li::Vec3<float>> faces(numCells);
  std::vector<std::uint8_t> faceValid(numCells);
  const li::NormalsStatistics fs = li::FaceNormals<P, float>({ points.data(), points.size() },
    cells,
    { faces.data(), faces.size() },
    1,
    { faceValid.data(), faceValid.size() });
  CheckNormals(faces, faceValid, fs.degenerateFaces);

  li::NormalsOptions options;
  options.weighting = static_cast<li::NormalWeighting>(in.Below(4));
  options.doubleAccumulation = in.Bool();
  std::vector<li::Vec3<float>> reference;
  for (unsigned threads : { 1u, 2u, 3u })
  {
    options.threads = threads;
    std::vector<li::Vec3<float>> normals(numPoints);
    std::vector<std::uint8_t> valid(numPoints);
    const li::NormalsStatistics ps = li::PointNormals<P, float>({ points.data(), points.size() },
      cells,
      options,
      { normals.data(), normals.size() },
      { valid.data(), valid.size() });
    CheckNormals(normals, valid, ps.pointsWithoutNormal);
    if (ps.degenerateFaces != fs.degenerateFaces)
    {
      Fail("PointNormals and FaceNormals count different degenerate faces", ps.degenerateFaces);
    }
    if (threads == 1)
    {
      reference = normals;
    }
    else if (numPoints > 0 &&
      std::memcmp(reference.data(), normals.data(), numPoints * sizeof(normals[0])) != 0)
    {
      Fail("the thread count changed a bit", threads);
    }
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzInput in(data, size);
  if (in.Bool())
  {
    Run<double>(in);
  }
  else
  {
    Run<float>(in);
  }
  return 0;
}
