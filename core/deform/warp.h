// SPDX-License-Identifier: Apache-2.0
#pragma once
// A drawing carried by its deformed mesh (thesis §3.2.22: the lock's pixels
// follow the ARAP-deformed triangles): each destination pixel inside a
// deformed triangle takes the source at the same barycentric point of the
// rest triangle, bilinearly sampled; the first triangle (in mesh order) to
// cover a pixel gives it.

#include <vector>

#include "core/deform/lock_mesh.h"
#include "core/image/image.h"

namespace celfx::deform {

/// The pixels the deformed vertices can touch (their box grown by one),
/// within `window`.
Roi warped_box(const std::vector<Vec2>& deformed, const Roi& window);

/// `src` (premultiplied RGBA over the rest mesh's frame) warped by `mesh`
/// to `deformed` (one point per mesh vertex) over `box`: `rgba` gets
/// box.npixels() x 4 floats, rows bottom up, zero where no triangle
/// covers; `written` one flag per pixel (scratch the caller may keep).
void warp_mesh(std::vector<float>& rgba, std::vector<char>& written, const LockMesh& mesh,
               const std::vector<Vec2>& deformed, const Image& src, const Roi& box);

}  // namespace celfx::deform
