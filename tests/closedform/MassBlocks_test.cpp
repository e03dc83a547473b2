// The block-structured mass-matrix solve of the closed form (closedform/MassBlocks.h): the
// blocks are the bodies' coupled coordinates, and the block solve gives the dense solve's
// accelerations to round-off at arbitrary configurations of both variants; the generated layout
// (M written block by block) is the connected components of M's pattern.
#include "closedform/MassBlocks.h"

#include <random>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "closedform/ClosedFormModel.h"
#include "support/ShippedModels.h"

namespace railcar::closedform {
namespace {

ClosedFormModel makeModel(ClosedFormVariant variant) {
  const auto f = railcar::test_support::loadShipped("rocking");
  return ClosedFormModel(f.vehicle, f.scenario, {f.vehicle.damping.model, variant});
}

TEST(MassBlocks, PaperVariantIsBlockDiagonalByBody) {
  const ClosedFormModel m = makeModel(ClosedFormVariant::Paper);
  const MassBlocks& b = m.massBlocks();
  // car body x1, psi1, phi1, alpha1 (lateral, roll, pitch, yaw; 0-based 0, 3, 4, 5) couple,
  // y1 and z1 are single masses; each bolster's and truck's three angles couple
  ASSERT_EQ(b.numBlocks(), 16);
  EXPECT_EQ(b.block(0), (std::vector<int>{0, 3, 4, 5}));
  EXPECT_EQ(b.block(1), (std::vector<int>{1}));
  EXPECT_EQ(b.block(4), (std::vector<int>{7, 8, 9}));
  EXPECT_EQ(b.block(6), (std::vector<int>{11, 12, 13}));
  EXPECT_EQ(b.block(9), (std::vector<int>{16, 17, 18}));
  EXPECT_EQ(b.block(12), (std::vector<int>{21, 22, 23}));
  EXPECT_EQ(b.block(15), (std::vector<int>{26}));
}

TEST(MassBlocks, CorrectedVariantCouplesCarBodyAndBolsters) {
  const ClosedFormModel m = makeModel(ClosedFormVariant::Corrected);
  const MassBlocks& b = m.massBlocks();
  ASSERT_EQ(b.numBlocks(), 10);
  EXPECT_EQ(b.block(0).size(), 14u);   // q1..q14
  EXPECT_EQ(b.block(3), (std::vector<int>{16, 17, 18}));
}

TEST(MassBlocks, GeneratedLayoutIsTheConnectedComponentsOfTheNumericPattern) {
  // the generator's blocks (from the symbolic M) against the components of M's non-zeros at a
  // generic configuration (distinct non-round values: no entry vanishes by coincidence)
  for (ClosedFormVariant variant : {ClosedFormVariant::Paper, ClosedFormVariant::Corrected}) {
    const ClosedFormModel m = makeModel(variant);
    Eigen::VectorXd q(kN);
    for (int i = 0; i < kN; ++i) q[i] = 0.0123 + 0.0071 * i;
    const Eigen::Matrix<double, kN, kN> M = m.massMatrix(q);
    std::array<bool, kN * kN> nonzero{};
    for (int i = 0; i < kN; ++i)
      for (int j = 0; j < kN; ++j) nonzero[i * kN + j] = M(i, j) != 0.0;
    const MassBlocks found(nonzero);
    ASSERT_EQ(found.numBlocks(), m.massBlocks().numBlocks());
    for (int k = 0; k < found.numBlocks(); ++k) EXPECT_EQ(found.block(k), m.massBlocks().block(k));
  }
}

TEST(MassBlocks, PackedSolveAndQuadraticFormMatchTheDenseOnes) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> angle(-0.2, 0.2), rhs(-1e5, 1e5);
  for (ClosedFormVariant variant : {ClosedFormVariant::Paper, ClosedFormVariant::Corrected}) {
    const ClosedFormModel m = makeModel(variant);
    Eigen::VectorXd q(kN);
    for (int i = 0; i < kN; ++i) q[i] = angle(rng);
    const MassBlocks::Matrix M = m.massMatrix(q);
    MassBlocks::Packed packed;
    m.massBlocks().pack(M, packed.data());
    EXPECT_EQ(m.massBlocks().unpack(packed.data()), M);
    MassBlocks::Vector v;
    for (int i = 0; i < kN; ++i) v[i] = rhs(rng);
    EXPECT_NEAR(m.massBlocks().quadraticForm(packed.data(), v), v.dot(M * v), 1e-12 * v.dot(M * v));
    EXPECT_EQ(m.massBlocks().solve(packed.data(), v), m.massBlocks().solve(M, v));
  }
}

TEST(MassBlocks, SolveMatchesDenseSolveAtRandomConfigurations) {
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> angle(-0.2, 0.2), rhs(-1e5, 1e5);
  for (ClosedFormVariant variant : {ClosedFormVariant::Paper, ClosedFormVariant::Corrected}) {
    const ClosedFormModel m = makeModel(variant);
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd q(kN);
      for (int i = 0; i < kN; ++i) q[i] = angle(rng);
      const Eigen::Matrix<double, kN, kN> M = m.massMatrix(q);
      MassBlocks::Vector r;
      for (int i = 0; i < kN; ++i) r[i] = rhs(rng);
      const MassBlocks::Vector dense = M.ldlt().solve(r);
      const MassBlocks::Vector blocks = m.massBlocks().solve(MassBlocks::Matrix(M), r);
      EXPECT_LE((blocks - dense).norm(), 1e-12 * dense.norm()) << "trial " << trial;
      // and the pattern holds there: nothing outside the blocks
      EXPECT_LE((M * blocks - r).norm(), 1e-9 * r.norm());
    }
  }
}

TEST(MassBlocks, ABlockThatIsNotPositiveDefiniteIsSolvedAsTheDenseSolveDid) {
  // bad inertia data: an indefinite (but regular) 2x2 block; the pivoted LDLT answers as before
  MassBlocks::Matrix M = MassBlocks::Matrix::Identity();
  M(0, 0) = 1.0;
  M(0, 1) = M(1, 0) = 2.0;
  M(1, 1) = 1.0;
  std::array<bool, MassBlocks::kN * MassBlocks::kN> pattern{};
  for (int i = 0; i < MassBlocks::kN; ++i) pattern[i * MassBlocks::kN + i] = true;
  pattern[1] = pattern[MassBlocks::kN] = true;
  const MassBlocks blocks(pattern);
  ASSERT_EQ(blocks.numBlocks(), MassBlocks::kN - 1);
  const MassBlocks::Vector r = MassBlocks::Vector::Ones();
  const MassBlocks::Vector x = blocks.solve(M, r);
  EXPECT_NEAR(x[0], 1.0 / 3.0, 1e-15);   // (1 2; 2 1) x = (1 1): x = (1/3, 1/3)
  EXPECT_NEAR(x[1], 1.0 / 3.0, 1e-15);
  EXPECT_EQ(x[2], 1.0);
}

}  // namespace
}  // namespace railcar::closedform
