// core.fit: vertices onto their least-squares line, plane, circle or sphere; degenerate
// selections refused saying why, with the mesh unchanged.

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "geometry/geometry_operators.hpp"
#include "geometry/least_squares_fits.hpp"
#include "operator_test_support.hpp"

namespace hexforge::operators::test {
namespace {

const Fit kFit;

std::vector<VertexId> topVertices(const Mesh& m, double z) {
  std::vector<VertexId> out;
  for (VertexId v = 0; v < m.vertexCount(); ++v)
    if (m.position(v).z() == z) out.push_back(v);
  return out;
}

TEST(Fit, ABumpyTopBecomesItsBestPlane) {
  HexSoup soup = makeGrid(3, 3, 1);
  // Lift the top's inner vertices: afterwards the 16 lie in one plane through their
  // centroid (an orthogonal projection onto a plane through it keeps the centroid).
  const double bumps[4] = {0.1, -0.05, 0.05, -0.1};
  int k = 0;
  for (Vec3& p : soup.points)
    if (p.z() == 1.0 && p.x() > 0 && p.x() < 3 && p.y() > 0 && p.y() < 3) p.z() += bumps[k++];
  ASSERT_EQ(k, 4);
  Document doc(soup, "grid", 0);
  std::vector<VertexId> top;
  for (VertexId v = 0; v < doc.mesh().vertexCount(); ++v)
    if (doc.mesh().position(v).z() > 0.5) top.push_back(v);
  ASSERT_EQ(top.size(), 16u);
  auto centroid = [&] {
    Vec3 c = Vec3::Zero();
    for (VertexId v : top) c += doc.mesh().position(v);
    return Vec3(c / 16.0);
  };
  const Vec3 before = centroid();
  const auto r = applyChecked(doc, kFit, {{"shape", std::string("plane")}}, vertices(top));
  EXPECT_EQ(r.label, "Fit 16 vertices to a plane");
  EXPECT_NEAR((centroid() - before).norm(), 0, 1e-12);
  Eigen::MatrixXd centred(16, 3);
  for (int i = 0; i < 16; ++i) centred.row(i) = (doc.mesh().position(top[i]) - before).transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centred);
  EXPECT_LT(svd.singularValues()[2], 1e-12);  // flat
  EXPECT_GT(svd.singularValues()[1], 1.0);    // still a 3×3 patch, not squashed
}

TEST(Fit, ASquareRingBecomesACircleInItsPlane) {
  Document doc(makeGrid(2, 2, 1), "grid", 0);
  std::vector<VertexId> ring;  // the top's border: 4 corners, 4 edge midpoints
  for (VertexId v : topVertices(doc.mesh(), 1.0))
    if (doc.mesh().position(v).head<2>() != Eigen::Vector2d(1, 1)) ring.push_back(v);
  ASSERT_EQ(ring.size(), 8u);
  const auto r = applyChecked(doc, kFit, {{"shape", std::string("circle")}}, vertices(ring));
  EXPECT_NE(r.label.find("Fit 8 vertices to a circle (radius 1.2"), std::string::npos) << r.label;
  // Kåsa's fit of 4 points at distance sqrt(2) and 4 at 1: r² is their mean square, 1.5.
  for (VertexId v : ring) {
    const Vec3 p = doc.mesh().position(v);
    EXPECT_NEAR(p.z(), 1.0, 1e-12);
    EXPECT_NEAR((p.head<2>() - Eigen::Vector2d(1, 1)).norm(), std::sqrt(1.5), 1e-12);
  }
}

TEST(Fit, DegenerateSelectionsAreRefusedSayingWhy) {
  Document doc(makeGrid(2, 2, 1), "grid", 0);
  const Mesh before = doc.mesh();
  auto why = [&](const char* shape, std::vector<VertexId> vs) -> std::string {
    try {
      doc.apply(kFit, {{"shape", std::string(shape)}}, vertices(std::move(vs)), kChecked);
    } catch (const KernelError& e) {
      EXPECT_TRUE(doc.mesh() == before);
      return e.what();
    }
    ADD_FAILURE() << shape << " accepted";
    return {};
  };
  const auto top = topVertices(doc.mesh(), 1.0);
  EXPECT_NE(why("sphere", top).find("lie in one plane"), std::string::npos);
  EXPECT_NE(why("plane", top).find("already lie on their plane"), std::string::npos);
  EXPECT_NE(why("plane", {top[0], top[1]}).find("at least 3"), std::string::npos);
  std::vector<VertexId> row;  // three top vertices at y = 0
  for (VertexId v : top)
    if (doc.mesh().position(v).y() == 0) row.push_back(v);
  ASSERT_EQ(row.size(), 3u);
  EXPECT_NE(why("circle", row).find("lie on one line"), std::string::npos);
  EXPECT_NE(why("line", row).find("already lie on their line"), std::string::npos);
}

TEST(LeastSquaresFits, SpheresAndLinesThroughExactPoints) {
  const std::vector<Vec3> onSphere{{3, 0, 0}, {-1, 0, 0}, {1, 2, 0}, {1, -2, 0}, {1, 0, 2}, {1, 0, -2}};
  const ShapeFit s = fitShape(FitShape::Sphere, onSphere);
  EXPECT_NEAR((s.center - Vec3(1, 0, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR(s.radius, 2, 1e-12);
  const ShapeFit l = fitShape(FitShape::Line, std::vector<Vec3>{{0, 0, 0}, {1, 1, 1}, {2, 2, 2.0000001}});
  EXPECT_NEAR(std::abs(l.axis.dot(Vec3(1, 1, 1).normalized())), 1, 1e-6);
  EXPECT_THROW(fitShape(FitShape::Line, std::vector<Vec3>{{1, 1, 1}, {1, 1, 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace hexforge::operators::test
