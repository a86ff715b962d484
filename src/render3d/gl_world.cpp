// The 3D passes with legacy fixed-function GL (what OSMesa on llvmpipe offers): one directional
// light from the upper left, two-sided so the inside of a translucent cylinder shades too.
#include <algorithm>
#include <vector>

#include "gl_api.hpp"
#include "gl_passes.hpp"

namespace vochart::render3d {
namespace {

using scene3d::Mesh;
using scene3d::Scene;

void set_lighting() {
  gl().glMatrixMode(GL_MODELVIEW);
  gl().glLoadIdentity();  // the light is fixed to the eye, so every view is lit alike
  const GLfloat direction[] = {-0.45f, 0.65f, 0.62f, 0.0f};
  const GLfloat ambient[] = {0.42f, 0.42f, 0.42f, 1.0f};
  const GLfloat diffuse[] = {0.62f, 0.62f, 0.62f, 1.0f};
  const GLfloat specular[] = {0.35f, 0.35f, 0.35f, 1.0f};
  const GLfloat no_ambient[] = {0.0f, 0.0f, 0.0f, 1.0f};
  gl().glLightfv(GL_LIGHT0, GL_POSITION, direction);
  gl().glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  gl().glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  gl().glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
  gl().glLightModelfv(GL_LIGHT_MODEL_AMBIENT, no_ambient);
  gl().glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  gl().glEnable(GL_LIGHT0);
  const GLfloat material_specular[] = {0.25f, 0.25f, 0.25f, 1.0f};
  gl().glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, material_specular);
  gl().glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 32.0f);
  gl().glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  gl().glEnable(GL_COLOR_MATERIAL);
  gl().glEnable(GL_NORMALIZE);
  gl().glShadeModel(GL_SMOOTH);
}

void draw_opaque(const Scene& scene, bool over_translucent) {
  gl().glEnable(GL_LIGHTING);
  gl().glEnableClientState(GL_VERTEX_ARRAY);
  gl().glEnableClientState(GL_NORMAL_ARRAY);
  for (const Mesh& mesh : scene.meshes) {
    if (mesh.translucent() || mesh.over_translucent != over_translucent || mesh.positions.empty())
      continue;
    gl().glColor4f(mesh.colour.r, mesh.colour.g, mesh.colour.b, mesh.colour.a);
    gl().glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
    gl().glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
    gl().glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(mesh.positions.size()));
  }
  gl().glDisableClientState(GL_NORMAL_ARRAY);
  gl().glDisableClientState(GL_VERTEX_ARRAY);
}

void draw_lines(const Scene& scene, int supersample) {
  gl().glDisable(GL_LIGHTING);
  // Supersampling smooths lines already; GL smoothing only when it is the sole anti-aliasing.
  if (supersample == 1) gl().glEnable(GL_LINE_SMOOTH);
  gl().glEnableClientState(GL_VERTEX_ARRAY);
  for (const auto& line : scene.lines) {
    if (line.points.size() < 2) continue;
    gl().glLineWidth(line.width_px * static_cast<float>(supersample));
    gl().glColor4f(line.colour.r, line.colour.g, line.colour.b, line.colour.a);
    gl().glVertexPointer(3, GL_FLOAT, 0, line.points.data());
    gl().glDrawArrays(line.segments ? GL_LINES : GL_LINE_STRIP, 0,
                      static_cast<GLsizei>(line.points.size()));
  }
  gl().glDisableClientState(GL_VERTEX_ARRAY);
  gl().glDisable(GL_LINE_SMOOTH);
}

struct Vertex {
  Eigen::Vector3f position;
  Eigen::Vector3f normal;
  scene3d::Rgba colour;
};

// Translucent triangles of every mesh together, sorted far to near by their centroids, so
// overlapping cylinders and slices blend in the right order without depth writes.
void draw_translucent(const Scene& scene) {
  const Eigen::Matrix4f view = scene.camera.view();
  const Eigen::RowVector4f depth_row = view.row(2);
  struct Triangle {
    float eye_z;
    const Mesh* mesh;
    std::size_t first;
  };
  std::vector<Triangle> triangles;
  for (const Mesh& mesh : scene.meshes) {
    if (!mesh.translucent()) continue;
    for (std::size_t i = 0; i + 2 < mesh.positions.size(); i += 3) {
      const Eigen::Vector3f centroid =
          (mesh.positions[i] + mesh.positions[i + 1] + mesh.positions[i + 2]) / 3.0f;
      triangles.push_back({depth_row.dot(centroid.homogeneous().transpose()), &mesh, i});
    }
  }
  if (triangles.empty()) return;
  std::sort(triangles.begin(), triangles.end(),
            [](const Triangle& a, const Triangle& b) { return a.eye_z < b.eye_z; });
  std::vector<Vertex> vertices;
  vertices.reserve(triangles.size() * 3);
  for (const auto& t : triangles) {
    for (std::size_t v = 0; v < 3; ++v) {
      vertices.push_back(
          {t.mesh->positions[t.first + v], t.mesh->normals[t.first + v], t.mesh->colour});
    }
  }
  gl().glEnable(GL_LIGHTING);
  gl().glDepthMask(GL_FALSE);
  gl().glEnableClientState(GL_VERTEX_ARRAY);
  gl().glEnableClientState(GL_NORMAL_ARRAY);
  gl().glEnableClientState(GL_COLOR_ARRAY);
  gl().glVertexPointer(3, GL_FLOAT, sizeof(Vertex), vertices.front().position.data());
  gl().glNormalPointer(GL_FLOAT, sizeof(Vertex), vertices.front().normal.data());
  gl().glColorPointer(4, GL_FLOAT, sizeof(Vertex), &vertices.front().colour.r);
  gl().glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
  gl().glDisableClientState(GL_COLOR_ARRAY);
  gl().glDisableClientState(GL_NORMAL_ARRAY);
  gl().glDisableClientState(GL_VERTEX_ARRAY);
  gl().glDepthMask(GL_TRUE);
}

}  // namespace

void draw_world(const Scene& scene, int supersample) {
  const int width = scene.width_px * supersample;
  const int height = scene.height_px * supersample;
  gl().glViewport(0, 0, width, height);
  gl().glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
  gl().glClearDepth(1.0);
  gl().glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl().glEnable(GL_DEPTH_TEST);
  gl().glDepthFunc(GL_LEQUAL);
  gl().glDisable(GL_CULL_FACE);
  gl().glEnable(GL_BLEND);
  gl().glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  // Fills sit a hair behind lines drawn on them (grid on the ground, circles on the slices).
  gl().glEnable(GL_POLYGON_OFFSET_FILL);
  gl().glPolygonOffset(1.0f, 2.0f);

  gl().glMatrixMode(GL_PROJECTION);
  const Eigen::Matrix4f projection =
      scene.camera.projection(static_cast<float>(width) / static_cast<float>(height));
  gl().glLoadMatrixf(projection.data());
  set_lighting();
  const Eigen::Matrix4f view = scene.camera.view();
  gl().glLoadMatrixf(view.data());

  draw_opaque(scene, false);
  draw_lines(scene, supersample);
  draw_translucent(scene);
  draw_opaque(scene, true);
  gl().glDisable(GL_POLYGON_OFFSET_FILL);
}

}  // namespace vochart::render3d
