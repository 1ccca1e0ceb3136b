// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SeamExchange.h
 * @brief Internal helper of vtkSurfaceNormals: for a mesh distributed over
 * the processes of a vtkMultiProcessController without ghost cells, the one
 * ring of the other processes' polygons around this piece's seam points, and
 * the orientation of the connected pieces resolved across processes. Not
 * installed.
 *
 * Seam points are the points of the piece's boundary edges (edges of one
 * polygon) that another process has too: matched by global point ids when
 * every process has them, else by exact coordinates (-0 equals +0). Only
 * they travel, and the polygons around them:
 * 1. every process gathers the bounding box of the others' boundary points
 *    (7 doubles a process);
 * 2. each pair of processes whose boxes overlap exchanges the keys of their
 *    boundary points inside the other's box (8 bytes a point with global
 *    ids, else its coordinates: 12 bytes for float points, 24 for double);
 *    each side finds the points they share;
 * 3. the same pairs exchange the polygons around the shared points (their
 *    points' keys and coordinates; per polygon, 32-bit: its connected piece,
 *    its size and its points in its local orientation): each process appends
 *    what it receives as ghost polygons, ghost points deduplicated by key;
 * 4. with orientation, each process lists, for every edge between one of
 *    its polygons and a ghost polygon, whether their local orientations agree
 *    (a relation between two (process, piece) nodes), and every process
 *    gathers the nodes and relations of all (a few integers per piece on a
 *    seam); each global piece keeps the orientation of its seed, the polygon
 *    with the lowest global cell id when every process has global cell ids,
 *    else the lowest (process, local polygon id); a node's flip follows by
 *    the relations' parities (union-find).
 * Pairs exchange in the lexicographic order of (lower rank, higher rank), the
 * lower rank sending first: blocking sends cannot deadlock.
 */
#ifndef LI_VTK_SEAM_EXCHANGE_H
#define LI_VTK_SEAM_EXCHANGE_H

#include "li/MeshTopology.h"
#include "li/Types.h"

#include <cstddef>
#include <cstdint>
#include <vector>

class vtkDataArray;
class vtkMultiProcessController;
class vtkPoints;

namespace li
{
namespace vtk
{
namespace detail
{

/// What the exchange of one piece starts from.
struct SeamInput
{
  vtkMultiProcessController* controller = nullptr;
  /// The piece's polygons (and the triangles of its strips) and their edges.
  const PolygonTopology* topology = nullptr;
  /// The piece's points (float or double xyz).
  vtkPoints* points = nullptr;
  /// Global point ids (every process has them), or nullptr: exact coordinates.
  vtkDataArray* pointIds = nullptr;
  /// Orientation to resolve: the local consistent orientation (1 = reversed)
  /// and connected piece of each polygon; both empty: no orientation.
  Span<const std::uint8_t> reversed;
  Span<const std::int64_t> component;
  std::size_t components = 0;
  /// Seed keys of the polygons: global cell ids (every process has them), or
  /// empty: the local polygon ids with the process rank.
  Span<const std::int64_t> cellIds;
  bool nonManifoldTraversal = true;
};

/// The ghost layer and the resolved orientation.
struct SeamResult
{
  /// Ghost points (xyz), numbered after the piece's points.
  std::vector<double> ghostPoints;
  /// Ghost polygons (vtkCellArray layout; point ids: the piece's, then the
  /// ghost points), oriented as the global pieces they belong to.
  std::vector<std::int64_t> ghostOffsets{ 0 };
  std::vector<std::int64_t> ghostConnectivity;
  /// Final orientation of the piece's polygons (1 = reverse), or empty.
  std::vector<std::uint8_t> reversed;
  std::int64_t bytesSent = 0;
  std::int64_t bytesReceived = 0;
  int neighbors = 0;          ///< processes this piece shares seam points with
  std::size_t seamPoints = 0; ///< points of this piece that another process has
  int unmatchedProcesses = 0; ///< processes whose boundary matched no other (the same on all)
  int processesWithCells = 0; ///< processes with polygons (the same on all)
};

/// Collective: every process of in.controller calls it once, in the same
/// execution (as ParaView's parallel pipelines do).
void ExchangeSeams(const SeamInput& in, SeamResult& out);

} // namespace detail
} // namespace vtk
} // namespace li

#endif
