#pragma once
// Triangle-list builders for the scene's shapes (internal to scene3d).

#include <vector>

#include "vochart/scene3d/scene.hpp"

namespace vochart::scene3d {

using Path3 = std::vector<Eigen::Vector3f>;

/// A tube of `radius` along `path` with flat end caps; frames by parallel transport so the
/// surface does not twist where the path turns.
void add_tube(Mesh& mesh, const Path3& path, float radius, int sides);

/// A horizontal circle of `radius` swept through `centres` (rising): the side surface only, with
/// outward normals that follow the tilt.
void add_swept_circle(Mesh& mesh, const Path3& centres, float radius, int sides);

/// Two triangles a-b-c, a-c-d with one normal.
void add_quad(Mesh& mesh, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
              const Eigen::Vector3f& c, const Eigen::Vector3f& d, const Eigen::Vector3f& normal);

/// A closed horizontal circle as a line strip (first point repeated at the end).
Path3 horizontal_circle(const Eigen::Vector3f& centre, float radius, int sides);

}  // namespace vochart::scene3d
