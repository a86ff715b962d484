// The 3D passes with legacy fixed-function GL (what OSMesa on llvmpipe offers): one directional
// light from the upper left, two-sided so the inside of a translucent cylinder shades too.
#include <GL/gl.h>

#include <algorithm>
#include <vector>

#include "gl_passes.hpp"

namespace vochart::render3d {
namespace {

using scene3d::Mesh;
using scene3d::Scene;

void set_lighting() {
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();  // the light is fixed to the eye, so every view is lit alike
  const GLfloat direction[] = {-0.45f, 0.65f, 0.62f, 0.0f};
  const GLfloat ambient[] = {0.42f, 0.42f, 0.42f, 1.0f};
  const GLfloat diffuse[] = {0.62f, 0.62f, 0.62f, 1.0f};
  const GLfloat specular[] = {0.35f, 0.35f, 0.35f, 1.0f};
  const GLfloat no_ambient[] = {0.0f, 0.0f, 0.0f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, direction);
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, no_ambient);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  glEnable(GL_LIGHT0);
  const GLfloat material_specular[] = {0.25f, 0.25f, 0.25f, 1.0f};
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, material_specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 32.0f);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_COLOR_MATERIAL);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_SMOOTH);
}

void draw_opaque(const Scene& scene, bool over_translucent) {
  glEnable(GL_LIGHTING);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  for (const Mesh& mesh : scene.meshes) {
    if (mesh.translucent() || mesh.over_translucent != over_translucent || mesh.positions.empty())
      continue;
    glColor4f(mesh.colour.r, mesh.colour.g, mesh.colour.b, mesh.colour.a);
    glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
    glNormalPointer(GL_FLOAT, 0, mesh.normals.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(mesh.positions.size()));
  }
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

void draw_lines(const Scene& scene, int supersample) {
  glDisable(GL_LIGHTING);
  // Supersampling smooths lines already; GL smoothing only when it is the sole anti-aliasing.
  if (supersample == 1) glEnable(GL_LINE_SMOOTH);
  glEnableClientState(GL_VERTEX_ARRAY);
  for (const auto& line : scene.lines) {
    if (line.points.size() < 2) continue;
    glLineWidth(line.width_px * static_cast<float>(supersample));
    glColor4f(line.colour.r, line.colour.g, line.colour.b, line.colour.a);
    glVertexPointer(3, GL_FLOAT, 0, line.points.data());
    glDrawArrays(line.segments ? GL_LINES : GL_LINE_STRIP, 0,
                 static_cast<GLsizei>(line.points.size()));
  }
  glDisableClientState(GL_VERTEX_ARRAY);
  glDisable(GL_LINE_SMOOTH);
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
  glEnable(GL_LIGHTING);
  glDepthMask(GL_FALSE);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, sizeof(Vertex), vertices.front().position.data());
  glNormalPointer(GL_FLOAT, sizeof(Vertex), vertices.front().normal.data());
  glColorPointer(4, GL_FLOAT, sizeof(Vertex), &vertices.front().colour.r);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_NORMAL_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDepthMask(GL_TRUE);
}

}  // namespace

void draw_world(const Scene& scene, int supersample) {
  const int width = scene.width_px * supersample;
  const int height = scene.height_px * supersample;
  glViewport(0, 0, width, height);
  glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  // Fills sit a hair behind lines drawn on them (grid on the ground, circles on the slices).
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 2.0f);

  glMatrixMode(GL_PROJECTION);
  const Eigen::Matrix4f projection =
      scene.camera.projection(static_cast<float>(width) / static_cast<float>(height));
  glLoadMatrixf(projection.data());
  set_lighting();
  const Eigen::Matrix4f view = scene.camera.view();
  glLoadMatrixf(view.data());

  draw_opaque(scene, false);
  draw_lines(scene, supersample);
  draw_translucent(scene);
  draw_opaque(scene, true);
  glDisable(GL_POLYGON_OFFSET_FILL);
}

}  // namespace vochart::render3d
