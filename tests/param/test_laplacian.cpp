// Both Laplacians: symmetric, positive semidefinite, constants in the null space; the robust one has a
// mass that is an area and reproduces linear functions in the plane (a cotan property).
#include <gtest/gtest.h>

#include <Eigen/CholmodSupport>
#include <random>

#include "core/common/error.h"
#include "core/param/laplacian.h"
#include "core/pointcloud/shapes.h"

using namespace ps;
using namespace ps::param;
namespace shapes = ps::pointcloud::shapes;

namespace {
void expect_symmetric_psd_constant_null(const Laplacian& lap) {
  const Eigen::SparseMatrix<double> asym = lap.L - Eigen::SparseMatrix<double>(lap.L.transpose());
  EXPECT_LT(asym.norm(), 1e-12 * lap.L.norm());
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(lap.L.rows());
  EXPECT_LT((lap.L * ones).cwiseAbs().maxCoeff(), 1e-9 * lap.L.diagonal().maxCoeff());
  // PSD: L + εI factors with Cholesky, and random quadratic forms are non-negative.
  Eigen::SparseMatrix<double> I(lap.L.rows(), lap.L.cols());
  I.setIdentity();
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>> chol(lap.L + 1e-8 * lap.L.diagonal().mean() * I);
  EXPECT_EQ(chol.info(), Eigen::Success);
  std::mt19937 rng(1);
  std::normal_distribution<double> N;
  for (int t = 0; t < 5; ++t) {
    Eigen::VectorXd x(lap.L.rows());
    for (auto& v : x) v = N(rng);
    EXPECT_GE(x.dot(lap.L * x), 0);
  }
  EXPECT_GT(lap.mass.minCoeff(), 0);
}
}  // namespace

TEST(ParamLaplacian, RobustIsSymmetricPsdWithAreaMass) {
  auto c = shapes::sphere(1, {3000, 4});
  const Laplacian lap = robust_laplacian(c);
  EXPECT_EQ(lap.kind, "robust");
  expect_symmetric_psd_constant_null(lap);
  // Lumped mass sums to the area (inscribed triangles: slightly less than 4π).
  EXPECT_NEAR(lap.mass.sum() / (4 * M_PI), 1.0, 0.01);
}

TEST(ParamLaplacian, RobustMassOfAPlateIsItsArea) {
  auto c = shapes::plate(2, 1, {3000, 2});
  const Laplacian lap = robust_laplacian(c);
  EXPECT_NEAR(lap.mass.sum(), 2.0, 0.01);
}

TEST(ParamLaplacian, RobustReproducesLinearFunctionsInThePlaneInterior) {
  auto c = shapes::plate(2, 2, {3000, 7});
  const Laplacian lap = robust_laplacian(c);
  Eigen::VectorXd f(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) f[Eigen::Index(i)] = 0.4 * c.position(i).x() - 1.1 * c.position(i).y();
  const Eigen::VectorXd Lf = lap.L * f;
  double worst = 0;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c.position(i).cwiseAbs().maxCoeff() < 0.7) worst = std::max(worst, std::abs(Lf[Eigen::Index(i)]) / lap.L.coeff(Eigen::Index(i), Eigen::Index(i)));
  EXPECT_LT(worst, 1e-8);
}

TEST(ParamLaplacian, UmbrellaIsSymmetricPsdOnTheSymmetrizedGraph) {
  auto c = shapes::torus(2, 1, {3000, 1});
  const Laplacian lap = umbrella_laplacian(c, 12);
  EXPECT_EQ(lap.kind, "umbrella");
  expect_symmetric_psd_constant_null(lap);
  // Its mass is Σ 1/|e|, not an area (docs/param.md): for 3000 points on area 79 it is far off.
  EXPECT_GT(std::abs(lap.mass.sum() / (4 * M_PI * M_PI * 2) - 1), 1.0);
}

TEST(ParamLaplacian, OneComponentOnAConnectedSurface) {
  auto c = shapes::cylinder(1, 2, {2000, 1});
  int count = 0;
  components(robust_laplacian(c).L, &count);
  EXPECT_EQ(count, 1);
}

TEST(ParamLaplacian, ChoiceByName) {
  auto c = shapes::plate(1, 1, {500, 1});
  EXPECT_EQ(make_laplacian(c, "umbrella", 12).kind, "umbrella");
  EXPECT_EQ(make_laplacian(c, "robust", 30).kind, "robust");
  EXPECT_THROW(make_laplacian(c, "cotan", 30), ps::Error);
}
