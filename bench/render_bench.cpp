// Benchmark of the picture renderer (issue 23: a 500,000-triangle mesh to a 1600x1200
// PNG in under a second): a wavy surface of N x N squares split into 2 N^2 triangles,
// drawn with faces and edges (Mesh.SurfaceFaces = 1, the heavier case) or with Gmsh's
// defaults (edges only), turned by the trackball so that the lighting varies.
// Usage: render_bench [N=500] [out.png] [faces=1]; prints the CPU time of each phase.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "mesh/mesh_data.h"
#include "post/render/mesh_scene.h"
#include "post/render/render.h"

using namespace geovm;

static double cpu() { return double(std::clock()) / CLOCKS_PER_SEC; }

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 500;
  const std::string out = argc > 2 ? argv[2] : "render_bench.png";
  const bool faces = argc > 3 ? std::atoi(argv[3]) != 0 : true;
  mesh::Mesh m;
  mesh::MeshEntity& e = m.entity(2, 1);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      double x = double(i) / n, y = double(j) / n;
      e.addNode(mesh::Tag(j * (n + 1) + i + 1), x, y, 0.05 * std::sin(8 * x) * std::cos(6 * y));
    }
  mesh::ElementBlock& b = e.block(2);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      mesh::Tag a = mesh::Tag(j * (n + 1) + i + 1), c = a + 1, d = a + mesh::Tag(n + 1), f = d + 1;
      b.nodes.insert(b.nodes.end(), {a, c, f, a, f, d});
      b.tags.push_back(b.tags.size() + 1), b.tags.push_back(b.tags.size() + 1);
    }
  std::printf("%zu triangles, %zu nodes\n", b.size(), e.numNodes());

  double t0 = cpu();
  post::render::MeshDrawSettings s;
  for (int i = 0; i < 20; ++i) s.carousel[i] = post::render::pack(0, 255, 132);
  s.surfaceFaces = faces;
  post::render::Scene scene;
  post::render::addMesh(scene, m, s);
  double t1 = cpu();
  post::render::CameraSettings cs;
  for (int k = 0; k < 3; ++k) cs.min[k] = scene.min[k], cs.max[k] = scene.max[k];
  cs.quaternion[0] = 0.3, cs.quaternion[1] = 0.1, cs.quaternion[3] = std::sqrt(1 - 0.1);
  cs.width = 1600, cs.height = 1200;
  post::render::Camera cam(cs);
  post::render::RenderSettings rs;
  post::render::Image img = post::render::rasterize(scene, cam, rs);
  double t2 = cpu();
  post::render::renderToFile(scene, cam, rs, out);
  double t3 = cpu();
  std::printf("scene %.3f s, z-buffer %.3f s, z-buffer + PNG file %.3f s, total %.3f s CPU\n",
              t1 - t0, t2 - t1, t3 - t2, (t1 - t0) + (t3 - t2));
  return img.pixels.empty();
}
