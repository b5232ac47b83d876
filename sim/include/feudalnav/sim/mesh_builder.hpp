// Small helpers that append quads and boxes to a Mesh, with UVs in metres
// (so a procedural material's pattern_scale is "cells per metre"). Used by the
// house generator, the occupancy-map extruder and tests that need simple worlds.
#pragma once

#include <Eigen/Core>

#include "feudalnav/sim/scene.hpp"

namespace fn::sim {

/// Appends the quad p0-p1-p2-p3 (counter-clockwise seen from the front) as two
/// triangles. UVs: u along p0->p1, v along p0->p3, in metres, plus `uv_offset`.
void add_quad(Mesh& mesh, const Eigen::Vector3f& p0, const Eigen::Vector3f& p1, const Eigen::Vector3f& p2,
              const Eigen::Vector3f& p3, const Eigen::Vector2f& uv_offset = {0, 0});

/// Same, with explicit corner UVs (e.g. [0,1] for an image texture; (0,0) = image top-left).
void add_quad_uv(Mesh& mesh, const Eigen::Vector3f& p0, const Eigen::Vector3f& p1, const Eigen::Vector3f& p2,
                 const Eigen::Vector3f& p3, const Eigen::Vector2f& t0, const Eigen::Vector2f& t1,
                 const Eigen::Vector2f& t2, const Eigen::Vector2f& t3);

/// Appends an axis-aligned box (6 outward faces, world-aligned metre UVs; `bottom` = false drops the
/// face at min.y, which nobody sees on furniture standing on the floor).
void add_box(Mesh& mesh, const Eigen::Vector3f& min, const Eigen::Vector3f& max, bool bottom = true);

/// A single-mesh, single-material scene (tests and simple worlds).
Scene single_mesh_scene(Mesh mesh, Material material = {});

}  // namespace fn::sim
