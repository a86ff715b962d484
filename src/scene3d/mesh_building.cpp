#include "mesh_building.hpp"

#include <cmath>
#include <numbers>

namespace vochart::scene3d {
namespace {

void push(Mesh& mesh, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  mesh.positions.push_back(p);
  mesh.normals.push_back(n);
}

float angle_of(int k, int sides) {
  return 2.0f * std::numbers::pi_v<float> * static_cast<float>(k) / static_cast<float>(sides);
}

// Points closer than this (scene units) are merged: a zero-length step has no tangent.
constexpr float kMergeDistance = 1e-6f;

Path3 without_repeats(const Path3& path) {
  Path3 out;
  for (const auto& p : path) {
    if (out.empty() || (p - out.back()).norm() > kMergeDistance) out.push_back(p);
  }
  return out;
}

void add_cap(Mesh& mesh, const Eigen::Vector3f& centre, const std::vector<Eigen::Vector3f>& ring,
             const Eigen::Vector3f& normal) {
  for (std::size_t k = 0; k + 1 < ring.size(); ++k) {
    push(mesh, centre, normal);
    push(mesh, ring[k], normal);
    push(mesh, ring[k + 1], normal);
  }
}

}  // namespace

void add_tube(Mesh& mesh, const Path3& raw_path, float radius, int sides) {
  const Path3 path = without_repeats(raw_path);
  if (path.size() < 2 || sides < 3) return;
  const std::size_t n = path.size();
  std::vector<Eigen::Vector3f> tangents(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& before = path[i == 0 ? 0 : i - 1];
    const Eigen::Vector3f& after = path[i + 1 == n ? n - 1 : i + 1];
    tangents[i] = (after - before).normalized();
  }
  const Eigen::Vector3f seed =
      std::abs(tangents[0].z()) < 0.9f ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitX();
  Eigen::Vector3f normal = (seed - seed.dot(tangents[0]) * tangents[0]).normalized();
  std::vector<std::vector<Eigen::Vector3f>> rings(n), ring_normals(n);
  for (std::size_t i = 0; i < n; ++i) {
    normal = (normal - normal.dot(tangents[i]) * tangents[i]).normalized();
    const Eigen::Vector3f binormal = tangents[i].cross(normal);
    for (int k = 0; k <= sides; ++k) {
      const float a = angle_of(k, sides);
      const Eigen::Vector3f radial = std::cos(a) * normal + std::sin(a) * binormal;
      rings[i].push_back(path[i] + radius * radial);
      ring_normals[i].push_back(radial);
    }
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    for (std::size_t k = 0; k < static_cast<std::size_t>(sides); ++k) {
      push(mesh, rings[i][k], ring_normals[i][k]);
      push(mesh, rings[i][k + 1], ring_normals[i][k + 1]);
      push(mesh, rings[i + 1][k + 1], ring_normals[i + 1][k + 1]);
      push(mesh, rings[i][k], ring_normals[i][k]);
      push(mesh, rings[i + 1][k + 1], ring_normals[i + 1][k + 1]);
      push(mesh, rings[i + 1][k], ring_normals[i + 1][k]);
    }
  }
  add_cap(mesh, path.front(), rings.front(), -tangents.front());
  add_cap(mesh, path.back(), rings.back(), tangents.back());
}

void add_swept_circle(Mesh& mesh, const Path3& raw_centres, float radius, int sides) {
  const Path3 centres = without_repeats(raw_centres);
  if (centres.size() < 2 || sides < 3) return;
  const std::size_t n = centres.size();
  auto vertex = [&](std::size_t i, int k) {
    const float a = angle_of(k, sides);
    return Eigen::Vector3f(centres[i] + radius * Eigen::Vector3f(std::cos(a), std::sin(a), 0.0f));
  };
  auto normal_at = [&](std::size_t i, int k) {
    const float a = angle_of(k, sides);
    const Eigen::Vector3f along_ring(-std::sin(a), std::cos(a), 0.0f);
    const Eigen::Vector3f along_axis =
        centres[i + 1 == n ? n - 1 : i + 1] - centres[i == 0 ? 0 : i - 1];
    Eigen::Vector3f normal = along_ring.cross(along_axis).normalized();
    const Eigen::Vector3f radial(std::cos(a), std::sin(a), 0.0f);
    return Eigen::Vector3f(normal.dot(radial) < 0.0f ? -normal : normal);
  };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    for (int k = 0; k < sides; ++k) {
      push(mesh, vertex(i, k), normal_at(i, k));
      push(mesh, vertex(i, k + 1), normal_at(i, k + 1));
      push(mesh, vertex(i + 1, k + 1), normal_at(i + 1, k + 1));
      push(mesh, vertex(i, k), normal_at(i, k));
      push(mesh, vertex(i + 1, k + 1), normal_at(i + 1, k + 1));
      push(mesh, vertex(i + 1, k), normal_at(i + 1, k));
    }
  }
}

void add_quad(Mesh& mesh, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
              const Eigen::Vector3f& c, const Eigen::Vector3f& d, const Eigen::Vector3f& normal) {
  for (const auto* p : {&a, &b, &c, &a, &c, &d}) push(mesh, *p, normal);
}

Path3 horizontal_circle(const Eigen::Vector3f& centre, float radius, int sides) {
  Path3 out;
  for (int k = 0; k <= sides; ++k) {
    const float a = angle_of(k, sides);
    out.push_back(centre + radius * Eigen::Vector3f(std::cos(a), std::sin(a), 0.0f));
  }
  return out;
}

}  // namespace vochart::scene3d
