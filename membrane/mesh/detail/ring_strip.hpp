#pragma once
// Triangulate the band between two closed rings of nodes with (possibly)
// different node counts by walking both rings in angle at once: each step
// advances the ring whose next segment is centred first, so each triangle spans the
// smallest angular gap and stays well shaped.
#include <array>
#include <vector>

namespace velarium::membrane::detail {

// inner/outer: node indices in increasing angle in [0, 2π) (a single node is
// allowed for the inner ring: a fan around the centre). Triangles are
// appended counter-clockwise seen from the side where inner → outer, then
// increasing angle, is right-handed (+z for a flat disc).
void stitchRings(const std::vector<int>& inner, const std::vector<double>& innerAngle,
                 const std::vector<int>& outer, const std::vector<double>& outerAngle,
                 std::vector<std::array<int, 3>>& triangles);

}  // namespace velarium::membrane::detail
