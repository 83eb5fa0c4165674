// Tests of the meshing of OpenCASCADE curves, surfaces and volumes (the common 1D, 2D and 3D
// drivers, mesh/tri2d/curve_image_surface.cpp): boxes, spheres (poles:
// degenerated curves), cylinders (a periodic side with a seam), booleans and a face with a hole,
// meshed through geo::Kernel. The expected areas, volumes and element counts come from gmsh 4.8.4
// runs of the same scripts (`gmsh x.geo -3 -o x.msh`, measured on the saved mesh), as noted at each
// test; areas and volumes must agree to 0.5%, element counts to 25%.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "geometry/kernel_view.h"
#include "lang/runner.h"
#include "mesh/surface_curvature.h"
#include "stdlib/session.h"

namespace geovm::stdlib {
namespace {

struct Meshed {
  Log log;
  Session s{log};
  lang::Runner runner{s.vm, log};
  Meshed(const std::string& code, int dim) {
    log.setVerbosity(1);
    runner.runString("SetFactory(\"OpenCASCADE\");\n" + code, "test.geo");
    s.meshTo(dim);
  }
  // Coordinates of a node of any entity.
  const double* xyz(mesh::Tag t) const {
    for (const mesh::MeshEntity& e : s.mesh.entities())
      for (size_t i = 0; i < e.nodeTags.size(); ++i)
        if (e.nodeTags[i] == t) return &e.xyz[3 * i];
    ADD_FAILURE() << "node " << t << " not found";
    static const double zero[3] = {0, 0, 0};
    return zero;
  }
  // Total area of the triangles and volume of the tetrahedra; element counts.
  double area = 0, volume = 0;
  size_t triangles = 0, tetrahedra = 0;
  void measure() {
    area = volume = 0, triangles = tetrahedra = 0;
    for (const mesh::MeshEntity& e : s.mesh.entities())
      for (const mesh::ElementBlock& b : e.blocks) {
        if (b.type == 2)
          for (size_t i = 0; i < b.size(); ++i) {
            const double *a = xyz(b.nodes[3 * i]), *c = xyz(b.nodes[3 * i + 1]),
                         *d = xyz(b.nodes[3 * i + 2]);
            const double u[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
            const double v[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
            const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                                 u[0] * v[1] - u[1] * v[0]};
            area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            ++triangles;
          }
        if (b.type == 4)
          for (size_t i = 0; i < b.size(); ++i) {
            const double* p[4];
            for (int k = 0; k < 4; ++k) p[k] = xyz(b.nodes[4 * i + k]);
            double m[3][3];
            for (int r = 0; r < 3; ++r)
              for (int k = 0; k < 3; ++k) m[r][k] = p[r + 1][k] - p[0][k];
            const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                               m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
            EXPECT_GT(det, 0.) << "tetrahedron " << b.tags[i] << " is inverted";
            volume += det / 6.;
            ++tetrahedra;
          }
      }
  }
  // Every surface triangle's normal points away from c (out of a convex solid), as
  // Gmsh orients them along the faces' normals.
  void expectOutward(const double c[3]) const {
    for (const mesh::MeshEntity& e : s.mesh.entities())
      for (const mesh::ElementBlock& b : e.blocks)
        for (size_t i = 0; b.type == 2 && i < b.size(); ++i) {
          const double *a = xyz(b.nodes[3 * i]), *p = xyz(b.nodes[3 * i + 1]),
                       *q = xyz(b.nodes[3 * i + 2]);
          const double u[3] = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
          const double v[3] = {q[0] - a[0], q[1] - a[1], q[2] - a[2]};
          const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                               u[0] * v[1] - u[1] * v[0]};
          double d = 0;
          for (int k = 0; k < 3; ++k) d += n[k] * (a[k] - c[k]);
          EXPECT_GT(d, 0.) << "triangle " << b.tags[i] << " of surface " << e.tag;
        }
  }
  // Every edge of the surface triangles is shared by exactly two of them (a closed surface).
  void expectClosedSurface() const {
    std::map<std::pair<mesh::Tag, mesh::Tag>, int> edges;
    for (const mesh::MeshEntity& e : s.mesh.entities())
      for (const mesh::ElementBlock& b : e.blocks)
        for (size_t i = 0; b.type == 2 && i < b.size(); ++i)
          for (int k = 0; k < 3; ++k) {
            mesh::Tag a = b.nodes[3 * i + k], c = b.nodes[3 * i + (k + 1) % 3];
            ++edges[{std::min(a, c), std::max(a, c)}];
          }
    for (const auto& [edge, n] : edges)
      EXPECT_EQ(n, 2) << "edge " << edge.first << "-" << edge.second;
  }
};

void expectClose(double got, double want, double rel, const char* what) {
  EXPECT_NEAR(got, want, rel * std::abs(want)) << what;
}
void expectCount(size_t got, size_t want, const char* what) {
  EXPECT_GE(double(got), 0.75 * want) << what;
  EXPECT_LE(double(got), 1.25 * want) << what;
}

TEST(OccSurfaceMesh, BoxAreaAndVolume) {
  Meshed m("Box(1) = {0,0,0, 1,2,3};\nMesh.MeshSizeMax = 0.3;\n", 3);
  m.measure();
  // gmsh 4.8.4: area 22, volume 6, 656 triangles, 1344 tetrahedra.
  expectClose(m.area, 22., 1e-9, "area");
  expectClose(m.volume, 6., 1e-9, "volume");
  expectCount(m.triangles, 656, "triangles");
  expectCount(m.tetrahedra, 1344, "tetrahedra");
  m.expectClosedSurface();
  const double centre[3] = {0.5, 1., 1.5};
  m.expectOutward(centre);
}

TEST(OccSurfaceMesh, SphereWithPoles) {
  Meshed m("Sphere(1) = {0,0,0, 1};\nMesh.MeshSizeMax = 0.2;\n", 3);
  m.measure();
  // gmsh 4.8.4: area 12.471273247, volume 4.131285951, 820 triangles, 2704 tetrahedra.
  expectClose(m.area, 12.471273247, 5e-3, "area");
  expectClose(m.volume, 4.131285951, 5e-3, "volume");
  expectCount(m.triangles, 820, "triangles");
  expectCount(m.tetrahedra, 2704, "tetrahedra");
  m.expectClosedSurface();
  const double centre[3] = {0., 0., 0.};
  m.expectOutward(centre);
  // Both poles are nodes of the surface mesh (fans of triangles around them).
  const mesh::MeshEntity* s = m.s.mesh.find(2, 1);
  ASSERT_NE(s, nullptr);
  std::set<mesh::Tag> used(s->blocks[0].nodes.begin(), s->blocks[0].nodes.end());
  for (int p : {1, 2}) EXPECT_TRUE(used.count(m.s.mesh.find(0, p)->nodeTags[0])) << "pole " << p;
}

TEST(OccSurfaceMesh, CylinderSideWithSeam) {
  Meshed m("Cylinder(1) = {0,0,0, 0,0,2, 0.5};\nMesh.MeshSizeMax = 0.15;\n", 3);
  m.measure();
  // gmsh 4.8.4: area 7.814188465, volume 1.554297837, 896 triangles, 2547 tetrahedra.
  expectClose(m.area, 7.814188465, 5e-3, "area");
  expectClose(m.volume, 1.554297837, 5e-3, "volume");
  expectCount(m.triangles, 896, "triangles");
  expectCount(m.tetrahedra, 2547, "tetrahedra");
  m.expectClosedSurface();
  const double centre[3] = {0., 0., 1.};
  m.expectOutward(centre);
}

TEST(OccSurfaceMesh, BooleanDifference) {
  Meshed m(
      "Box(1) = {0,0,0, 1,1,1};\nSphere(2) = {1,1,1, 0.5};\n"
      "BooleanDifference(3) = {Volume{1}; Delete;}{Volume{2}; Delete;};\n"
      "Mesh.MeshSizeMax = 0.1;\n",
      3);
  m.measure();
  // gmsh 4.8.4: area 5.804485134, volume 0.935448723, 1440 triangles, 4625 tetrahedra.
  expectClose(m.area, 5.804485134, 5e-3, "area");
  expectClose(m.volume, 0.935448723, 5e-3, "volume");
  expectCount(m.triangles, 1440, "triangles");
  expectCount(m.tetrahedra, 4625, "tetrahedra");
  m.expectClosedSurface();
}

TEST(OccSurfaceMesh, FaceWithHole) {
  Meshed m(
      "Rectangle(1) = {0,0,0, 2,1};\nDisk(2) = {1,0.5,0, 0.25};\n"
      "BooleanDifference(3) = {Surface{1}; Delete;}{Surface{2}; Delete;};\n"
      "Mesh.MeshSizeMax = 0.1;\n",
      2);
  m.measure();
  // gmsh 4.8.4 -2: area 1.808658284, 460 triangles.
  expectClose(m.area, 1.808658284, 1e-6, "area");
  expectCount(m.triangles, 460, "triangles");
}

// Elements of one type on one entity.
size_t count(const Meshed& m, int dim, int tag, int type) {
  const mesh::MeshEntity* e = m.s.mesh.find(dim, tag);
  if (!e) return 0;
  size_t n = 0;
  for (const mesh::ElementBlock& b : e->blocks)
    if (b.type == type) n += b.size();
  return n;
}

TEST(OccSurfaceMesh, TransfiniteRectangle) {
  Meshed m(
      "Rectangle(1) = {0,0,0, 2,1};\nTransfinite Curve{1,3} = 11;\n"
      "Transfinite Curve{2,4} = 6;\nTransfinite Surface{1};\n",
      2);
  m.measure();
  // gmsh 4.8.4 -2: 66 nodes, 100 triangles, area 2.
  EXPECT_EQ(m.s.mesh.numNodes(), 66u);
  EXPECT_EQ(m.triangles, 100u);
  expectClose(m.area, 2., 1e-12, "area");
}

TEST(OccSurfaceMesh, TransfiniteRecombinedCylinderSide) {
  Meshed m(
      "Cylinder(1) = {0,0,0, 0,0,1, 1, Pi/2};\nTransfinite Curve{:} = 7;\n"
      "Transfinite Surface{1};\nRecombine Surface{1};\n",
      2);
  // gmsh 4.8.4 -2: 36 quadrangles (surface 1, the curved side), 280 triangles elsewhere.
  EXPECT_EQ(count(m, 2, 1, 3), 36u);
  EXPECT_EQ(count(m, 2, 1, 2), 0u);
  m.measure();
  expectCount(m.triangles, 280, "triangles");
}

TEST(OccSurfaceMesh, WithoutExtendFromBoundaryTheModelSizeIsTheDefault) {
  // The interior size without Mesh.MeshSizeExtendFromBoundary is the model's size (its
  // box's diagonal, here 141) clamped by MeshSizeMax: gmsh 4.8.4 -2 gives 244 triangles
  // (geovm gave 19374: the size of the empty built-in model, 1, was used).
  Meshed m(
      "Rectangle(1) = {0,0,0, 100, 100};\nMesh.MeshSizeExtendFromBoundary = 0;\n"
      "Mesh.MeshSizeMax = 10;\n",
      2);
  m.measure();
  expectCount(m.triangles, 244, "triangles");
}

TEST(OccSurfaceMesh, SizeFromCurvature) {
  Meshed m("Sphere(1) = {0,0,0, 1};\nMesh.MeshSizeFromCurvature = 12;\nMesh.MeshSizeMax = 1;\n", 2);
  m.measure();
  // gmsh 4.8.4 -2: 320 triangles, area 12.323940939.
  expectCount(m.triangles, 320, "triangles");
  expectClose(m.area, 12.323940939, 1e-2, "area");
}

TEST(OccVolumeMesh, InternalFaceIsEmbedded) {
  Meshed m(
      "Box(1) = {0,0,0, 1,1,1};\nRectangle(7) = {0.25,0.25,0.5, 0.5,0.5};\n"
      "BooleanFragments{ Volume{1}; Delete; }{ Surface{7}; Delete; }\n"
      "MeshSize{ PointsOf{ Surface{7}; } } = 0.05;\nMesh.MeshSizeMax = 0.2;\n",
      3);
  m.measure();
  // gmsh 4.8.4 -3: 7 surfaces, 788 triangles (248 on the internal face 7), 3518
  // tetrahedra, volume 1.
  EXPECT_EQ(m.s.occ.tags(2).size(), 7u);
  expectCount(count(m, 2, 7, 2), 248, "triangles of surface 7");
  expectCount(m.triangles, 788, "triangles");
  expectCount(m.tetrahedra, 3518, "tetrahedra");
  expectClose(m.volume, 1., 1e-9, "volume");
}

// Volume of the hexahedra of the whole mesh (six tetrahedra around the 0-6 diagonal
// each, every one of them expected positive).
double hexahedraVolume(const Meshed& m) {
  double v = 0;
  const int tets[6][3] = {{1, 2, 6}, {2, 3, 6}, {3, 7, 6}, {7, 4, 6}, {4, 5, 6}, {5, 1, 6}};
  for (const mesh::MeshEntity& e : m.s.mesh.entities())
    for (const mesh::ElementBlock& b : e.blocks)
      for (size_t i = 0; b.type == 5 && i < b.size(); ++i)
        for (const auto& t : tets) {
          const double* o = m.xyz(b.nodes[8 * i]);
          double d[3][3];
          for (int r = 0; r < 3; ++r)
            for (int k = 0; k < 3; ++k) d[r][k] = m.xyz(b.nodes[8 * i + t[r]])[k] - o[k];
          const double det = d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) -
                             d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) +
                             d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
          EXPECT_GT(det, 0.) << "hexahedron " << b.tags[i] << " is twisted or inverted";
          v += det / 6;
        }
  return v;
}

// Transfinite Volume on OpenCASCADE solids: the faces' grids are read from their meshes
// whatever corner and direction the surface mesher started from.
TEST(OccVolumeMesh, TransfiniteBox) {
  Meshed hex(
      "Box(1) = {0,0,0, 1,2,3};\nTransfinite Curve{:} = 4;\nTransfinite Surface{:};\n"
      "Recombine Surface{:};\nTransfinite Volume{:};\n",
      3);
  // gmsh 4.8.4 -3: 64 nodes, 54 quadrangles, 27 hexahedra, volume 6.
  EXPECT_EQ(hex.s.mesh.numNodes(), 64u);
  EXPECT_EQ(count(hex, 3, 1, 5), 27u);
  expectClose(hexahedraVolume(hex), 6., 1e-9, "volume of the hexahedra");
  Meshed tet(
      "Box(1) = {0,0,0, 1,2,3};\nRotate{{1,1,0},{0,0,0},0.7}{ Volume{1}; }\n"
      "Transfinite Curve{:} = 4;\nTransfinite Surface{:};\nTransfinite Volume{:};\n",
      3);
  tet.measure();
  // gmsh 4.8.4 -3: 64 nodes, 108 triangles, 162 tetrahedra, volume 6.
  EXPECT_EQ(tet.s.mesh.numNodes(), 64u);
  EXPECT_EQ(tet.triangles, 108u);
  EXPECT_EQ(tet.tetrahedra, 162u);
  expectClose(tet.volume, 6., 1e-9, "volume");
}

// Line elements of the whole 1D mesh.
size_t lines(const Meshed& m) {
  size_t n = 0;
  for (const mesh::MeshEntity& e : m.s.mesh.entities())
    if (e.dim == 1) n += e.numElements();
  return n;
}

TEST(OccMeshSizes, KeptThroughBooleansAndCopies) {
  // gmsh 4.8.4 -1: 200 lines (two boxes glued by fragments: the points of the shared
  // face are new shapes that keep their sizes).
  Meshed glued(
      "Box(1) = {0,0,0, 1,1,1};\nBox(2) = {1,0,0, 1,1,1};\n"
      "MeshSize{ PointsOf{ Volume{1,2}; } } = 0.1;\n"
      "BooleanFragments{ Volume{1,2}; Delete; }{}\n",
      1);
  EXPECT_EQ(lines(glued), 200u);
  // gmsh 4.8.4 -1: 10 lines on each of curves 1, 2, 3 (the copies keep the sizes).
  Meshed copied(
      "Point(1) = {0,0,0,0.1}; Point(2) = {1,0,0,0.1}; Line(1) = {1,2};\n"
      "Translate{0,1,0}{ Duplicata{ Curve{1}; } }\n"
      "Rotate{{0,0,1},{0,0,0},0.3}{ Duplicata{ Curve{1}; } }\n",
      1);
  for (int c = 1; c <= 3; ++c) EXPECT_EQ(count(copied, 1, c, 1), 10u) << "curve " << c;
}

TEST(OccMeshSizes, CurvatureOfTheSurfacesAroundACurve) {
  // gmsh 4.8.4 -1: 50 lines, 10 on the straight seam of the lofted cone (sized by the
  // cone's curvature: 7 from its own length and Mesh.MeshSizeMax alone).
  Meshed loft(
      "Circle(1) = {0,0,0, 0.5}; Curve Loop(1) = 1;\nCircle(2) = {0,0,1, 0.2}; Curve Loop(2) = 2;\n"
      "ThruSections(1) = {1, 2};\nMesh.MeshSizeFromCurvature = 20;\nMesh.MeshSizeMax = 0.3;\n",
      1);
  EXPECT_EQ(lines(loft), 50u);
  EXPECT_EQ(count(loft, 1, 3, 1), 10u);
}

// Second order on the kernel's geometry: each mesh's curved measures, 3-node lines as two
// chords through their middle node, 6-node triangles as their four sub-triangles.
struct CurvedMeasures {
  double length = 0, area = 0, maxOffSphere = 0;  // the largest | |x| - 1 | of the nodes
  size_t lines = 0, triangles = 0;
  explicit CurvedMeasures(const Meshed& m) {
    std::map<mesh::Tag, geo::Vec3> x;
    for (const mesh::MeshEntity& e : m.s.mesh.entities())
      for (size_t i = 0; i < e.nodeTags.size(); ++i) {
        x[e.nodeTags[i]] = geo::Vec3(e.xyz[3 * i], e.xyz[3 * i + 1], e.xyz[3 * i + 2]);
        maxOffSphere = std::max(maxOffSphere, std::abs(x[e.nodeTags[i]].norm() - 1));
      }
    auto tri = [&](mesh::Tag a, mesh::Tag b, mesh::Tag c) {
      return 0.5 * (x[b] - x[a]).cross(x[c] - x[a]).norm();
    };
    for (const mesh::MeshEntity& e : m.s.mesh.entities())
      for (const mesh::ElementBlock& b : e.blocks)
        for (size_t i = 0; i < b.size(); ++i) {
          const mesh::Tag* v = &b.nodes[b.nodes.size() / b.size() * i];
          if (b.type == 8) {  // 3-node line: ends, middle
            length += (x[v[2]] - x[v[0]]).norm() + (x[v[1]] - x[v[2]]).norm(), ++lines;
          } else if (b.type == 9) {  // 6-node triangle: corners, then edge nodes 01 12 20
            area += tri(v[0], v[3], v[5]) + tri(v[3], v[1], v[4]) + tri(v[5], v[4], v[2]) +
                    tri(v[3], v[4], v[5]);
            ++triangles;
          }
        }
  }
};

TEST(OccHighOrder, NodesOnTheCurvesAndSurfaces) {
  // gmsh 4.8.4 -2 -order 2 of a unit sphere (Mesh.MeshSizeMax = 0.5): every node on the
  // sphere, 10 lines of length 3.138363829, 320 triangles of area 12.504971212 (geovm:
  // 322; its nodes were straight-sided on OpenCASCADE faces: area 12.307).
  Meshed sphere("Sphere(1) = {0,0,0, 1};\nMesh.MeshSizeMax = 0.5;\nMesh.ElementOrder = 2;\n", 2);
  const CurvedMeasures s(sphere);
  EXPECT_LT(s.maxOffSphere, 1e-12);
  EXPECT_EQ(s.lines, 10u);
  expectClose(s.length, 3.138363829, 1e-9, "length");
  expectCount(s.triangles, 320, "triangles");
  expectClose(s.area, 12.504971212, 1e-3, "area");
  // The same by `SetOrder 2;` after `Mesh 2;`.
  Meshed set("Sphere(1) = {0,0,0, 1};\nMesh.MeshSizeMax = 0.5;\nMesh 2;\nSetOrder 2;\n", 0);
  EXPECT_LT(CurvedMeasures(set).maxOffSphere, 1e-12);
  // gmsh 4.8.4 -1 -order 2: a unit circle of 13 lines, length 6.267907373.
  Meshed circle(
      "Circle(1) = {0,0,0, 1};\nMeshSize{ PointsOf{ Curve{1}; } } = 0.5;\n"
      "Mesh.ElementOrder = 2;\n",
      1);
  const CurvedMeasures c(circle);
  EXPECT_EQ(c.lines, 13u);
  EXPECT_LT(c.maxOffSphere, 1e-12);
  expectClose(c.length, 6.267907373, 1e-9, "length");
  // gmsh 4.8.4 -2 -order 2 of a torus of radii 2 and 0.5 (Mesh.MeshSizeMax = 0.4): 48
  // lines of length 18.825371456, 632 triangles of area 39.293734895 (geovm 626).
  Meshed torus("Torus(1) = {0,0,0, 2, 0.5};\nMesh.MeshSizeMax = 0.4;\nMesh.ElementOrder = 2;\n", 2);
  const CurvedMeasures t(torus);
  expectClose(t.length, 18.825371456, 1e-9, "length");
  expectCount(t.triangles, 632, "triangles");
  expectClose(t.area, 39.293734895, 1e-4, "area");
}

TEST(OccMeshSizes, ExactSurfaceCurvature) {
  // The faces' curvature comes from OCCT's second derivatives (FaceShape::maxCurvature):
  // a torus of radii 3 and 1 has |k|max = 1/1 everywhere, a sphere of radius 2 0.5.
  Meshed m("Torus(1) = {0,0,0, 3, 1};\nSphere(2) = {10,0,0, 2};\n", 0);
  m.s.occ.synchronize();
  const geo::Kernel& k = m.s.occ;
  for (int f : k.entityTags(2)) {
    const auto shape = k.surfaceShape(f);
    const double want = f == 1 ? 1. : 0.5;
    for (double a : {0.3, 1.1, 2.5}) {
      const geo::ParamRange u = shape->rangeU(), v = shape->rangeV();
      const double pu = u.min + a / 3 * (u.max - u.min),
                   pv = v.min + (0.2 + a / 5) * (v.max - v.min);
      EXPECT_NEAR(mesh::maxSurfaceCurvature(*shape, pu, pv, 1e-5, 1e-5), want, 1e-9)
          << "surface " << f << " at " << pu << ", " << pv;
    }
  }
  // gmsh 4.8.4 -1 (Mesh.MeshSizeFromCurvature = 20, Mesh.MeshSizeMax = 1): the torus
  // alone gives 99 nodes and 100 lines, length 31.383660687.
  Meshed torus(
      "Torus(1) = {0,0,0, 3, 1};\nMesh.MeshSizeFromCurvature = 20;\nMesh.MeshSizeMax = 1;\n", 1);
  EXPECT_EQ(lines(torus), 100u);
}

TEST(OccMeshSizes, CopiedToTheTopsOfExtrusions) {
  // gmsh 4.8.4 -1: 160 lines (a square of points of size 0.1 extruded by 2: 40 lines on
  // the bottom, 40 on the top, 20 on each side), 68 when the tops had no size.
  Meshed prism(
      "Point(1) = {0,0,0,0.1}; Point(2) = {1,0,0,0.1}; Point(3) = {1,1,0,0.1};\n"
      "Point(4) = {0,1,0,0.1};\nLine(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4};\n"
      "Line(4) = {4,1};\nCurve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};\n"
      "Extrude {0,0,2} { Surface{1}; }\n",
      1);
  EXPECT_EQ(lines(prism), 160u);
  // gmsh 4.8.4 -1: 68 lines (a line of size 0.1 revolved by Pi/2).
  Meshed revolved(
      "Point(1) = {1,0,0,0.1}; Point(2) = {2,0,0,0.1}; Line(1) = {1,2};\n"
      "Extrude {{0,0,1}, {0,0,0}, Pi/2} { Curve{1}; }\n",
      1);
  EXPECT_EQ(lines(revolved), 68u);
}

// Elements of MSH type `type` over the whole mesh.
size_t elements(const Meshed& m, int type) {
  size_t n = 0;
  for (const mesh::MeshEntity& e : m.s.mesh.entities())
    for (const mesh::ElementBlock& b : e.blocks)
      if (b.type == type) n += b.size();
  return n;
}

TEST(OccLayers, CurvesSweptIntoStructuredSurfaces) {
  // gmsh 4.8.4 -2: 55 nodes, 28 lines, 40 quadrangles (10 lines x 4 layers).
  Meshed quads(
      "Point(1) = {0,0,0,0.1}; Point(2) = {1,0,0,0.1}; Line(1) = {1,2};\n"
      "Extrude {0,0.5,0} { Curve{1}; Layers{4}; Recombine; }\n",
      2);
  EXPECT_EQ(quads.s.mesh.numNodes(), 55u);
  EXPECT_EQ(elements(quads, 1), 28u);
  EXPECT_EQ(elements(quads, 3), 40u);
  // gmsh 4.8.4 -2: 72 nodes, 32 lines, 110 triangles, area 6.261852884 (a half circle
  // swept by 2 then 3 elements over heights 0.3 and 1).
  Meshed tris(
      "Circle(1) = {0,0,0, 1, 0, Pi};\nExtrude {0,0,2} { Curve{1}; Layers{{2,3},{0.3,1}}; }\n", 2);
  tris.measure();
  EXPECT_EQ(tris.s.mesh.numNodes(), 72u);
  EXPECT_EQ(elements(tris, 1), 32u);
  EXPECT_EQ(tris.triangles, 110u);
  expectClose(tris.area, 6.261852884, 1e-8, "area");
}

TEST(OccLayers, SurfacesSweptIntoStructuredVolumes) {
  // gmsh 4.8.4 -3: 36 nodes, 32 quadrangles, 12 hexahedra (a 2 x 2 transfinite face
  // extruded by 1 then 2 layers).
  Meshed hex(
      "Rectangle(1) = {0,0,0, 1,2};\nTransfinite Curve{:} = 3; Transfinite Surface{1};\n"
      "Recombine Surface{1};\nExtrude {0,0,1} { Surface{1}; Layers{{1,2},{0.5,1}}; Recombine; }\n",
      3);
  EXPECT_EQ(hex.s.mesh.numNodes(), 36u);
  EXPECT_EQ(elements(hex, 3), 32u);
  EXPECT_EQ(elements(hex, 5), 12u);
  expectClose(hexahedraVolume(hex), 2., 1e-9, "volume of the hexahedra");
  // gmsh 4.8.4 -3: 196 nodes, 76 triangles, 96 quadrangles, 228 prisms (a rectangle
  // revolved by Pi/2 in 6 recombined layers).
  Meshed prisms(
      "Rectangle(1) = {1,0,0, 1,0.5};\nMeshSize{:} = 0.2;\n"
      "Extrude {{0,1,0}, {0,0,0}, Pi/2} { Surface{1}; Layers{6}; Recombine; }\n",
      3);
  EXPECT_EQ(prisms.s.mesh.numNodes(), 196u);
  EXPECT_EQ(elements(prisms, 2), 76u);
  EXPECT_EQ(elements(prisms, 3), 96u);
  EXPECT_EQ(elements(prisms, 6), 228u);
  // gmsh 4.8.4 -3: 224 nodes, 316 triangles, 774 tetrahedra, volume 1 (3 layers
  // without Recombine: the prisms are cut into tetrahedra).
  Meshed tets(
      "Rectangle(1) = {0,0,0, 1,2};\nMeshSize{:} = 0.25;\n"
      "Extrude {0,0,0.5} { Surface{1}; Layers{3}; }\n",
      3);
  tets.measure();
  EXPECT_EQ(tets.s.mesh.numNodes(), 224u);
  EXPECT_EQ(tets.triangles, 316u);
  EXPECT_EQ(tets.tetrahedra, 774u);
  expectClose(tets.volume, 1., 1e-9, "volume");
}

}  // namespace
}  // namespace geovm::stdlib

namespace geovm::stdlib {
namespace {

// The MSH line elements of each curve after meshing `code` in 1D, and the log lines.
struct Meshed1D {
  Log log;
  Session s{log};
  lang::Runner runner{s.vm, log};
  std::vector<std::string> lines;
  explicit Meshed1D(const std::string& code, int dim = 1) {
    log.setSink([this](std::string_view l, bool) { lines.emplace_back(l); });
    runner.runString("SetFactory(\"OpenCASCADE\");\n" + code, "test.geo");
    s.meshTo(dim);
  }
  size_t lineElements(int curve) const {
    const mesh::MeshEntity* e = s.mesh.find(1, curve);
    return e ? e->numElements() : 0;
  }
  bool logged(const std::string& text) const {
    for (const std::string& l : lines)
      if (l.find(text) != std::string::npos) return true;
    return false;
  }
};

}  // namespace

// OpenCASCADE curves go through the common 1D driver: as Gmsh, the curves of a recombined
// surface get an even number of elements (Blossom), and each curve has its progress line.
TEST(OccCurveMesh, RecombinedSurfacesCurvesAreEvenAndLogged) {
  Meshed1D m(
      "Rectangle(1) = {0, 0, 0, 1, 0.6};\nRectangle(2) = {2, 0, 0, 1, 0.6};\n"
      "MeshSize{:} = 0.2;\nRecombine Surface{1};\n");
  // gmsh 4.8.4 (-1): curves 1..4 (recombined rectangle) 6, 4, 6, 4 elements; curves 5..8
  // 5, 3, 5, 3; log lines "[  0%] Meshing curve 1 (Line)" ... "[ 90%] Meshing curve 8 (Line)".
  const size_t want[8] = {6, 4, 6, 4, 5, 3, 5, 3};
  for (int c = 1; c <= 8; ++c) EXPECT_EQ(m.lineElements(c), want[c - 1]) << "curve " << c;
  EXPECT_TRUE(m.logged("[  0%] Meshing curve 1 (Line)"));
  EXPECT_TRUE(m.logged("[ 90%] Meshing curve 8 (Line)"));
}

// A sphere's poles are degenerated curves: no mesh and, as Gmsh, no log line for them;
// its seam is a Circle.
TEST(OccCurveMesh, DegeneratedCurvesAreSilent) {
  Meshed1D m("Sphere(1) = {0, 0, 0, 1};\n");
  // gmsh 4.8.4 (-1): only "[ 40%] Meshing curve 2 (Circle)" (curves 1 and 3 are poles).
  EXPECT_TRUE(m.logged("[ 40%] Meshing curve 2 (Circle)"));
  EXPECT_FALSE(m.logged("curve 1"));
  EXPECT_FALSE(m.logged("curve 3"));
  EXPECT_EQ(m.lineElements(1), 0u);
  EXPECT_GT(m.lineElements(2), 0u);
}

// The log names each curve and surface by its type as Gmsh's OCCEdge and OCCFace do
// (geo::Kernel::curveTypeName, surfaceTypeName): OpenCASCADE's class of the geometry.
TEST(OccCurveMesh, TypeNamesAsGmsh) {
  Meshed1D m(
      "Point(1) = {0, 0, 0}; Point(2) = {1, 1, 0}; Point(3) = {2, 0, 0};\n"
      "Bezier(1) = {1, 2, 3};\nBSpline(2) = {3, 2, 1};\n"
      "Cylinder(1) = {5, 0, 0, 0, 0, 1, 0.5};\nSphere(2) = {0, 5, 0, 1};\n"
      "Cone(3) = {3, 5, 0, 0, 0, 1, 0.5, 0.2};\nTorus(4) = {6, 5, 0, 1, 0.3};\n"
      "Disk(10) = {0, -5, 0, 0.5};\n",
      2);
  // gmsh 4.8.4 (-2) on the same lines: the curves and surfaces below with these names.
  for (const char* line :
       {"Meshing curve 1 (Bezier)", "Meshing curve 2 (BSpline)", "Meshing curve 3 (Circle)",
        "Meshing curve 4 (Line)", "Meshing surface 1 (Cylinder, Frontal-Delaunay)",
        "Meshing surface 2 (Plane, Frontal-Delaunay)",
        "Meshing surface 4 (Sphere, Frontal-Delaunay)",
        "Meshing surface 5 (Cone, Frontal-Delaunay)"})
    EXPECT_TRUE(m.logged(line)) << line;
  EXPECT_TRUE(m.logged("(Torus, "));
  // an OpenCASCADE disk's circle is an ellipse of equal radii (gmsh: "(Ellipse)")
  EXPECT_TRUE(m.logged("(Ellipse)"));
  EXPECT_FALSE(m.logged("(Surface, "));
}

// The view over both kernels: one geo::Kernel with the entities of each, every query sent
// to the kernel holding the entity.
TEST(KernelView, EntitiesOfBothKernels) {
  Log log;
  Session s{log};
  lang::Runner runner{s.vm, log};
  runner.runString(
      "Point(1) = {0, 0, 0}; Point(2) = {-1, 0, 0}; Line(1) = {1, 2};\n"
      "SetFactory(\"OpenCASCADE\");\nRectangle(1) = {1, 0, 0, 2, 1};\n",
      "test.geo");
  s.occ.synchronize();
  geo::KernelView both(s.model, s.occ);
  // the built-in points 1, 2 and line 1, the rectangle's points 3..6 and curves 2..5
  // (gmsh 4.8.4: Point{:} and Curve{:} after these lines give 6 points and 5 curves)
  EXPECT_EQ(both.entityTags(0), (std::vector<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(both.entityTags(1), (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(both.entityTags(2), (std::vector<int>{1}));
  EXPECT_EQ(both.pointPosition(2).x(), -1.);
  EXPECT_EQ(both.curveEndPoints(1), (std::pair<int, int>{1, 2}));
  EXPECT_EQ(both.curveTypeName(1), "Line");
  EXPECT_EQ(both.surfaceTypeName(1), "Plane");
  EXPECT_TRUE(both.meshedInOwnParameters(1));
  EXPECT_EQ(both.surfaceWires(1).size(), 1u);
  EXPECT_NEAR(both.modelBox().min.x(), -1., 1e-9);
  EXPECT_NEAR(both.modelBox().max.x(), 3., 1e-6);
  EXPECT_EQ(both.kernelName(), "Built-in and OpenCASCADE");
}

}  // namespace geovm::stdlib
