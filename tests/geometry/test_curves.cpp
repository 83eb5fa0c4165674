// Curve evaluation tests: positions against the mesh nodes gmsh 4.8.4 places on the
// same curves (u and x,y,z read from `gmsh curves.geo -1` with Mesh.SaveParametric),
// derivatives against closed forms and finite differences, projections, closed curves.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/model.h"

using namespace geovm;
using namespace geovm::geo;

namespace {

struct CurveNode {
  int curve;
  double u, x, y, z;
};

// curves.geo:
//   Point(1)={0,0,0}; Point(2)={1,0,0}; Point(3)={1,1,0}; Point(4)={2,0.5,0.3};
//   Point(5)={3,1,0}; Point(6)={3.5,2,0.5}; Point(7)={2.5,3,0}; Point(8)={1,2.5,1};
//   Point(9)={0.5,1.5,0}; Point(10)={0,0,1}; Point(11)={2,0,1}; Point(12)={0,1.5,1};
//   Point(13)={-1.2,1.2,1.3}; Point(14)={1.5,0.5,1}; Point(15)={0,2,1};
//   Line(1)={1,2}; Circle(2)={11,10,15}; Ellipse(3)={11,10,11,12};
//   Ellipse(4)={14,10,11,12}; Spline(5)={1,2,3,4,5}; Spline(6)={1,2,3,4,5,6,7,1};
//   BSpline(7)={1,2,3,4}; BSpline(8)={1..5}; BSpline(9)={1..6}; BSpline(10)={1..7};
//   BSpline(11)={1..9}; BSpline(12)={1,2,3,4,5,6,7,1}; Bezier(13)={1..5};
//   Circle(14)={11,10,13}; Transfinite Curve{:} = 6;
void curvesGeo(Model& m) {
  const double p[][3] = {{0, 0, 0},   {1, 0, 0},     {1, 1, 0}, {2, 0.5, 0.3}, {3, 1, 0},
                         {3.5, 2, 0.5}, {2.5, 3, 0}, {1, 2.5, 1}, {0.5, 1.5, 0}, {0, 0, 1},
                         {2, 0, 1},   {0, 1.5, 1},   {-1.2, 1.2, 1.3}, {1.5, 0.5, 1}, {0, 2, 1}};
  for (int i = 0; i < 15; i++) m.addPoint(i + 1, {p[i][0], p[i][1], p[i][2]});
  m.addCurve(1, CurveType::Line, {1, 2});
  m.addCircleArc(2, 11, 10, 15);
  m.addEllipseArc(3, 11, 10, 11, 12);
  m.addEllipseArc(4, 14, 10, 11, 12);
  m.addCurve(5, CurveType::Spline, {1, 2, 3, 4, 5});
  m.addCurve(6, CurveType::Spline, {1, 2, 3, 4, 5, 6, 7, 1});
  m.addCurve(7, CurveType::BSpline, {1, 2, 3, 4});
  m.addCurve(8, CurveType::BSpline, {1, 2, 3, 4, 5});
  m.addCurve(9, CurveType::BSpline, {1, 2, 3, 4, 5, 6});
  m.addCurve(10, CurveType::BSpline, {1, 2, 3, 4, 5, 6, 7});
  m.addCurve(11, CurveType::BSpline, {1, 2, 3, 4, 5, 6, 7, 8, 9});
  m.addCurve(12, CurveType::BSpline, {1, 2, 3, 4, 5, 6, 7, 1});
  m.addCurve(13, CurveType::Bezier, {1, 2, 3, 4, 5});
  m.addCircleArc(14, 11, 10, 13);
}

// Generated from gmsh 4.8.4: curve tag, u, x, y, z of the mesh nodes of curves.geo.
const CurveNode kCurveNodes[] = {
    {1, 0.1999999999995569, 0.1999999999995569, 0, 0},
    {1, 0.3999999999989731, 0.3999999999989731, 0, 0},
    {1, 0.599999999998945, 0.599999999998945, 0, 0},
    {1, 0.7999999999994725, 0.7999999999994725, 0, 0},
    {2, 0.200000000545461, 1.902113032060771, 0.6180339903796407, 1},
    {2, 0.400000001134364, 1.618033986655199, 1.175570507468048, 1},
    {2, 0.6000000011031854, 1.175570501781088, 1.618033990787017, 1},
    {2, 0.8000000006190384, 0.618033986900312, 1.902113033191273, 1},
    {3, 0.2307520408298993, 1.870051634695936, 0.5318694595563082, 1},
    {3, 0.4446852579178212, 1.531602483489197, 0.9646160017439429, 1},
    {3, 0.6401925547426217, 1.071142782865635, 1.266734933017603, 1},
    {3, 0.8231206842070891, 0.548560904755319, 1.442474618580129, 1},
    {4, 0.2050577519379886, 1.32001940253196, 0.8373496691289555, 1},
    {4, 0.407334537189855, 1.060446080022953, 1.118214493979459, 1},
    {4, 0.6067833345985827, 0.7403726164183604, 1.32768750970595, 1},
    {4, 0.8039995628567786, 0.3801427139714478, 1.456553471426275, 1},
    {5, 0.2041941153232065, 0.877892851863908, -0.06111639057108209, 0},
    {5, 0.4136389429080915, 0.9650530060072096, 0.7265035783052445, -0.02220048760805285},
    {5, 0.6353746811916962, 1.484580868008754, 0.747406351590318, 0.1857069031006274},
    {5, 0.8193454486878031, 2.277381794751212, 0.5662696908710936, 0.2602381854773438},
    {6, 0.2839128725581533, 0.9939315629303234, 0.99653201458346, -0.00184408176402634},
    {6, 0.5640280693428897, 2.959840317019093, 0.9611821190815371, -0.002325701010424097},
    {6, 0.7966958510539431, 3.106197184556286, 2.858488808851577, 0.2280032549643836},
    {6, 0.9171167112446068, 1.377497794840428, 1.869797551075033, -0.03532889370410913},
    {7, 0.1714569755974983, 0.4362592543370984, 0.07559146970846475, 0.001512121648159039},
    {7, 0.3818881348064769, 0.8195367836814025, 0.2982806152930581, 0.01670820326698218},
    {7, 0.6168604855751153, 1.178482509143389, 0.5547360404794706, 0.07041774426149167},
    {7, 0.8429437267848716, 1.595083087769048, 0.6342695208374822, 0.1796871430488507},
    {8, 0.1453746014557237, 0.6493654525664684, 0.1052964499213266, 0.00184338844878313},
    {8, 0.4157714559261323, 1.138964976845047, 0.5340864625471774, 0.04312362504260893},
    {8, 0.7205086583659577, 1.748079248972688, 0.6680714387229674, 0.1729580398581558},
    {8, 0.8877029503320156, 2.399049193681987, 0.7638592710461595, 0.1399850738753588},
    {9, 0.1487133397209429, 0.8448974455144472, 0.2245612763894934, 0.004440005919505223},
    {9, 0.4800782627210129, 1.476577358624025, 0.7391926291503857, 0.1301751419256567},
    {9, 0.7363113355309026, 2.354654139372246, 0.7666738414697223, 0.1500284472501043},
    {9, 0.9004431035432304, 3.054214188789627, 1.290265889946095, 0.2052940458286256},
    {10, 0.1604380301332158, 0.9980723985463006, 0.3975162551890753, 0.0132151452674139},
    {10, 0.4824222742132291, 1.929747028620429, 0.6689646829148084, 0.1985690516603537},
    {10, 0.7376710093494551, 2.914882855518234, 1.118566736148177, 0.1651477587163646},
    {10, 0.913968240866589, 3.137536140226922, 2.131669783095046, 0.2874341131045581},
    {11, 0.2117839050914459, 1.335352348694942, 0.7386566553346018, 0.09862198046759887},
    {11, 0.487742805104578, 2.860190287315364, 1.029561252862709, 0.1280496435690023},
    {11, 0.7429737299260859, 2.982323536591055, 2.429850325475878, 0.2765098894982968},
    {11, 0.9074116659931767, 1.48617664636516, 2.55078799373448, 0.5921430728232298},
    {12, 0.3255516179875985, 1.341364937250877, 0.7704281319542881, 0.1002409540248143},
    {12, 0.5610330059919789, 2.86079822906128, 1.030112556356235, 0.1280846545279197},
    {12, 0.7819633323294733, 2.963239614008593, 2.402860984699639, 0.247697841825951},
    {12, 0.907093652953876, 1.582032276690957, 1.789033030982242, 0.02292181629492783},
    {13, 0.1977250670989578, 0.6135845627060198, 0.1649123724131779, 0.007441999965980244},
    {13, 0.4379140940770164, 1.162544009478647, 0.4947063965131644, 0.05664358218975236},
    {13, 0.6639778020614445, 1.76942688105711, 0.6897597389083665, 0.1180347529681811},
    {13, 0.847264127829774, 2.401676130435836, 0.8015881700241692, 0.1114753265154549},
    {14, 0.200000000513593, 1.784756737547936, 0.8756273114152123, 1.218906827853803},
    {14, 0.4000000011257318, 1.185356611851123, 1.562781743894581, 1.390695435973645},
    {14, 0.6000000011501151, 0.330816464317542, 1.913557934550547, 1.478389483637637},
    {14, 0.8000000006228336, -0.5949296954606275, 1.852453675206227, 1.463113418801557},
};

void expectNear(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
  EXPECT_NEAR(a.z(), b.z(), tol);
}

}  // namespace

TEST(Curves, PositionsMatchGmshNodes) {
  Model m;
  curvesGeo(m);
  for (const CurveNode& n : kCurveNodes) {
    SCOPED_TRACE(::testing::Message() << "curve " << n.curve << " u=" << n.u);
    CurveGeom g = m.curveGeom(n.curve);
    expectNear(g.point(n.u), Vec3(n.x, n.y, n.z), 1e-9);
  }
}

TEST(Curves, ProjectionRecoversGmshParameter) {
  Model m;
  curvesGeo(m);
  for (const CurveNode& n : kCurveNodes) {
    SCOPED_TRACE(::testing::Message() << "curve " << n.curve << " u=" << n.u);
    CurveGeom g = m.curveGeom(n.curve);
    Vec3 closest;
    EXPECT_NEAR(g.project(Vec3(n.x, n.y, n.z), &closest), n.u, 1e-7);
    expectNear(closest, Vec3(n.x, n.y, n.z), 1e-9);
  }
}

TEST(Curves, EndPointsAndReversal) {
  Model m;
  curvesGeo(m);
  for (int c = 1; c <= 14; c++) {
    SCOPED_TRACE(c);
    CurveGeom g = m.curveGeom(c), r = m.curveGeom(-c);
    // A closed BSpline approximates its points; arc 14's end point is off its circle.
    if (c != 12) expectNear(g.point(0), m.point(m.curveBegin(c)).x, 1e-12);
    if (c != 12 && c != 14) expectNear(g.point(1), m.point(m.curveEnd(c)).x, 1e-12);
    for (double u : {0.1, 0.37, 0.8}) {
      expectNear(r.point(u), g.point(1 - u), 1e-14);
      expectNear(r.d1(u), -g.d1(1 - u), 1e-12);
    }
  }
}

// Derivatives agree with central differences of the positions (away from the knots).
TEST(Curves, DerivativesMatchFiniteDifferences) {
  Model m;
  curvesGeo(m);
  const double h = 1e-5;
  for (int c = 1; c <= 14; c++) {
    CurveGeom g = m.curveGeom(c);
    for (double u : {0.13, 0.46, 0.71, 0.93}) {
      SCOPED_TRACE(::testing::Message() << "curve " << c << " u=" << u);
      Vec3 fd1 = (g.point(u + h) - g.point(u - h)) / (2 * h);
      Vec3 fd2 = (g.d1(u + h) - g.d1(u - h)) / (2 * h);
      expectNear(g.d1(u), fd1, 1e-5 * std::max(1., fd1.norm()));
      expectNear(g.d2(u), fd2, 1e-4 * std::max(1., fd2.norm()));
    }
  }
}

// Circle(2) = {11,10,15}: centre (0,0,1), radius 2, quarter arc in z=1:
// P(u) = (2 cos(u Pi/2), 2 sin(u Pi/2), 1).
TEST(Curves, CircleClosedForm) {
  Model m;
  curvesGeo(m);
  CurveGeom g = m.curveGeom(2);
  const double w = M_PI / 2;
  for (double u : {0., 0.25, 0.5, 1.}) {
    expectNear(g.point(u), Vec3(2 * std::cos(w * u), 2 * std::sin(w * u), 1), 1e-14);
    expectNear(g.d1(u), Vec3(-2 * w * std::sin(w * u), 2 * w * std::cos(w * u), 0), 1e-13);
    expectNear(g.d2(u), Vec3(-2 * w * w * std::cos(w * u), -2 * w * w * std::sin(w * u), 0), 1e-13);
  }
  // Ellipse(3) = {11,10,11,12}: semi-axes 2 (x) and 1.5 (y).
  CurveGeom e = m.curveGeom(3);
  expectNear(e.point(0.5), Vec3(2 * std::cos(M_PI / 4), 1.5 * std::sin(M_PI / 4), 1), 1e-14);
  // Colinear start, centre and end (a half circle): the plane comes from the normal
  // given with the arc, +z by default.
  m.addPoint(20, {-2, 0, 1});
  m.addCircleArc(30, 11, 10, 20);
  expectNear(m.curveGeom(30).point(0.5), Vec3(0, 2, 1), 1e-14);
  const Vec3 down(0, 0, -1);
  m.addCircleArc(31, 11, 10, 20, &down);
  expectNear(m.curveGeom(31).point(0.5), Vec3(0, -2, 1), 1e-14);
  // Points not on one circle (10% tolerance) are refused.
  m.addPoint(21, {0, 3, 1});
  EXPECT_THROW(m.addCircleArc(32, 11, 10, 21), ScriptError);
}

TEST(Curves, LineAndBezierClosedForm) {
  Model m;
  curvesGeo(m);
  CurveGeom l = m.curveGeom(1);
  expectNear(l.point(0.3), Vec3(0.3, 0, 0), 1e-15);
  expectNear(l.d1(0.3), Vec3(1, 0, 0), 1e-15);
  expectNear(l.d2(0.3), Vec3(0, 0, 0), 1e-15);
  // Bezier: B'(0) = n (P1 - P0), B'(1) = n (Pn - Pn-1).
  CurveGeom b = m.curveGeom(13);
  expectNear(b.d1(0), 4 * Vec3(1, 0, 0), 1e-13);
  expectNear(b.d1(1), 4 * Vec3(1, 0.5, -0.3), 1e-13);
  expectNear(b.d2(0), 12 * (Vec3(1, 1, 0) - 2 * Vec3(1, 0, 0)), 1e-12);
}

// Closed Spline(6) and BSpline(12) (first point = last point) are periodic: they end
// where they start with a continuous tangent.
TEST(Curves, ClosedCurvesArePeriodic) {
  Model m;
  curvesGeo(m);
  for (int c : {6, 12}) {
    SCOPED_TRACE(c);
    CurveGeom g = m.curveGeom(c);
    EXPECT_TRUE(g.periodic);
    expectNear(g.point(0), g.point(1), 1e-14);
    expectNear(g.d1(0), g.d1(1), 1e-12);
  }
}
