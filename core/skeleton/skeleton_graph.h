// SPDX-License-Identifier: Apache-2.0
#pragma once
// The skeleton as a graph of cells: adjacency, end branches, tracing into
// polylines and the longest path (the trunk of a hair lock).
//
// Adjacency is m-adjacency: 4-neighbours always touch; diagonal neighbours
// touch only when no 4-neighbour of both is a skeleton cell. A thinned
// staircase then has degree 2 at every interior cell, so that degree 1 means
// an end and degree >= 3 a junction.

#include <vector>

#include "core/skeleton/mask_grid.h"
#include "core/skeleton/skeleton_growing.h"

namespace celfx::skeleton {

/// The m-adjacent skeleton neighbours of cell `c` (row-major index).
std::vector<int> skeleton_neighbours(const CellSet& cells, int width, int height, int c);

/// The cells of the end branch that starts at the end cell `end`: from it
/// through cells of degree 2, up to (not including) the first junction.
/// Empty when `end` is not an end; the whole component when it is a path.
/// `reaches_junction` says whether a junction ended the walk.
std::vector<int> end_branch(const CellSet& cells, int width, int height, int end, bool* reaches_junction);

/// The branches of the graph as polylines of cell centres (`grid` places
/// them in the canonical frame): each runs between two nodes (ends or
/// junctions), a cycle without nodes once round. Deterministic order.
std::vector<Polyline> trace_branches(const CellSet& cells, const MaskGrid& grid);

/// The longest path (in cell-centre distance, over m-adjacency) between two
/// end cells: exact on a tree (two Dijkstra sweeps from an end), the
/// double-sweep approximation when cycles remain. Cells in path order.
std::vector<int> longest_path(const CellSet& cells, int width, int height);

}  // namespace celfx::skeleton
