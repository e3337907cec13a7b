// spec/90 §9 B: base parameters by QR.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <map>

#include "fixtures.hpp"
#include "trajkit/identify/base_parameters.hpp"
#include "trajkit/identify/random.hpp"

namespace trajkit::identify {
namespace {

Model withGroups(const Robot& r, bool ia, bool friction, bool offset = false) {
  ModelOptions o;
  o.motorInertia = ia ? MotorInertia::reflected : MotorInertia::none;
  o.viscous = friction;
  o.coulomb = friction ? CoulombShape::sign : CoulombShape::none;
  o.offset = offset;
  return makeModel(r, o);
}

std::map<std::string, double> termsOf(const BaseParameterMap& b, const std::string& name) {
  std::map<std::string, double> t;
  for (int i = 0; i < b.size(); ++i)
    if (b.names[i] == name)
      for (const BaseTerm& x : b.terms[i]) t[x.param] = x.coef;
  return t;
}

TEST(BaseParameters, PlanarCountsAndDefinitionsForArbitraryLengths) {
  Robot r = test::robotFile("planar2r_ident");
  EXPECT_EQ(computeBaseParameters(withGroups(r, false, false)).size(), 6);
  EXPECT_EQ(computeBaseParameters(withGroups(r, true, false)).size(), 7);
  for (auto [l1, l2] : {std::pair{1.0, 0.8}, std::pair{1.3, 0.7}}) {
    r.joints[0].a = l1;
    r.joints[1].a = l2;
    const BaseParameterMap b = computeBaseParameters(withGroups(r, true, true));
    ASSERT_EQ(b.size(), 11);
    const std::vector<std::string> names = {"Kz1R", "mx1R", "my1", "Kz2R", "mx2R", "my2", "Ia2", "fv1", "fv2", "fc1", "fc2"};
    EXPECT_EQ(b.names, names);
    const auto kz1 = termsOf(b, "Kz1R");
    EXPECT_NEAR(kz1.at("Kz1"), 1, 1e-12);
    EXPECT_NEAR(kz1.at("m1"), -l1 * l1, 1e-10);
    EXPECT_NEAR(kz1.at("m2"), -l1 * l1, 1e-10);
    EXPECT_NEAR(kz1.at("Ia1"), 1, 1e-10);
    EXPECT_EQ(kz1.size(), 4u);
    const auto mx1 = termsOf(b, "mx1R");
    EXPECT_NEAR(mx1.at("m1"), l1, 1e-10);
    EXPECT_NEAR(mx1.at("m2"), l1, 1e-10);
    EXPECT_NEAR(termsOf(b, "Kz2R").at("m2"), -l2 * l2, 1e-10);
    EXPECT_NEAR(termsOf(b, "mx2R").at("m2"), l2, 1e-10);
    EXPECT_EQ(termsOf(b, "my1").size(), 1u);
    EXPECT_EQ(b.units[0], "kg m^2");
    EXPECT_EQ(b.units[1], "kg m");
    EXPECT_EQ(b.units[7], "N m s/rad");
    EXPECT_EQ(b.units[9], "N m");
    EXPECT_GE(b.rankGap, 1e10);
  }
}

TEST(BaseParameters, PumaCountsOnBothGeometries) {  // §3.4 table, §9 B.8, B.11
  const Robot real = test::robotFile("puma560_ident");
  const Robot book = loadRobot("puma_book");
  for (const Robot* r : {&real, &book}) {
    EXPECT_EQ(computeBaseParameters(withGroups(*r, false, false)).size(), 36) << r->name;
    EXPECT_EQ(computeBaseParameters(withGroups(*r, true, false)).size(), 40) << r->name;
    const BaseParameterMap b = computeBaseParameters(withGroups(*r, true, true));
    EXPECT_EQ(b.size(), 52) << r->name;
    EXPECT_GE(b.rankGap, 1e10);
    EXPECT_TRUE(b.warnings.empty());
    EXPECT_EQ(computeBaseParameters(withGroups(*r, true, true, true)).size(), 58) << r->name;
  }
  Robot g0 = real;
  g0.gravity.setZero();
  EXPECT_EQ(computeBaseParameters(withGroups(g0, false, false)).size(), 34);
}

TEST(BaseParameters, PumaIndependentSetAndDependentRotorInertias) {  // §3.4
  const Model m = withGroups(test::robotFile("puma560_ident"), true, true);
  const BaseParameterMap b = computeBaseParameters(m);
  std::vector<std::string> expected = {"Ky1", "Kx2", "Kz2", "Kxy2", "Kxz2", "Kyz2", "mx2", "my2"};
  for (int s = 3; s <= 5; ++s)
    for (const char* k : {"Kx", "Ky", "Kxy", "Kxz", "Kyz", "mx", "mz"}) expected.push_back(k + std::to_string(s));
  for (const char* k : {"Kx6", "Kz6", "Kxy6", "Kxz6", "Kyz6", "mx6", "my6"}) expected.push_back(k);
  for (const char* g : {"Ia", "fv", "fc"})
    for (int j = (std::string(g) == "Ia" ? 3 : 1); j <= 6; ++j) expected.push_back(g + std::to_string(j));
  std::vector<std::string> got;
  for (int c : b.independent) got.push_back(m.names[c]);
  EXPECT_EQ(got, expected);
  EXPECT_EQ(termsOf(b, "Ky1R").count("Ia1"), 1u);
  EXPECT_EQ(termsOf(b, "Kz2R").count("Ia2"), 1u);
  // Five seeds give the same independent set.
  for (std::uint64_t seed = 2; seed <= 6; ++seed) {
    BaseOptions o;
    o.seed = seed;
    EXPECT_EQ(computeBaseParameters(m, o).independent, b.independent);
  }
}

TEST(BaseParameters, BookPumaRegroupingCoefficients) {  // §3.4 golden K_d rows
  const Model m = withGroups(loadRobot("puma_book"), true, true);
  const BaseParameterMap b = computeBaseParameters(m);
  const double tol = 1e-9;
  auto expectTerms = [&](const std::string& name, const std::map<std::string, double>& want) {
    const auto got = termsOf(b, name);
    EXPECT_EQ(got.size(), want.size()) << name;
    for (const auto& [k, v] : want) {
      ASSERT_TRUE(got.count(k)) << name << " lacks " << k;
      EXPECT_NEAR(got.at(k), v, tol) << name << " " << k;
    }
  };
  expectTerms("Ky1R", {{"Ky1", 1}, {"Ky2", 1}, {"mz2", 0.298}, {"m2", -0.164423}, {"Kz3", 1}, {"my3", 0.298},
                       {"m3", -0.164423}, {"m4", -0.164423}, {"m5", -0.164423}, {"m6", -0.164423}, {"Ia1", 1}});
  expectTerms("Kx2R", {{"Kx2", 1}, {"Ky2", -1}, {"m2", 0.186624}, {"m3", 0.186624}, {"m4", 0.186624},
                       {"m5", 0.186624}, {"m6", 0.186624}});
  expectTerms("Kz2R", {{"Kz2", 1}, {"m2", -0.186624}, {"m3", -0.186624}, {"m4", -0.186624}, {"m5", -0.186624},
                       {"m6", -0.186624}, {"Ia2", 1}});
  expectTerms("mx2R", {{"mx2", 1}, {"m2", 0.432}, {"m3", 0.432}, {"m4", 0.432}, {"m5", 0.432}, {"m6", 0.432}});
  expectTerms("Kx3R", {{"Kx3", 1}, {"Kz3", -1}, {"Kz4", 1}, {"my4", -0.866}, {"m4", 0.187489}, {"m5", 0.187489},
                       {"m6", 0.187489}});
  expectTerms("Ky3R", {{"Ky3", 1}, {"Kz4", 1}, {"my4", -0.866}, {"m4", 0.187489}, {"m5", 0.187489}, {"m6", 0.187489}});
  expectTerms("mz3R", {{"mz3", 1}, {"my4", -1}, {"m4", 0.433}, {"m5", 0.433}, {"m6", 0.433}});
}

TEST(BaseParameters, FreshSamplesReproduceTheStandardTorques) {  // §9 B.10
  const Model m = withGroups(test::robotFile("puma560_ident"), true, true);
  const BaseParameterMap b = computeBaseParameters(m);
  SplitMix64 rng(99);
  MatX q(50, 6), qd(50, 6), qdd(50, 6);
  for (int k = 0; k < 50; ++k)
    for (int j = 0; j < 6; ++j) q(k, j) = rng.uniform(-3, 3), qd(k, j) = rng.uniform(-2, 2), qdd(k, j) = rng.uniform(-5, 5);
  const MatX W = observationMatrix(m, q, qd, qdd);
  const MatX Wb = b.reduce(W);
  for (int t = 0; t < 5; ++t) {
    VecX p(m.P);
    for (int i = 0; i < m.P; ++i) p[i] = rng.uniform(-1, 1);
    EXPECT_LT((W * p - Wb * b.toBase(p)).norm(), 1e-10 * (W * p).norm());
  }
  // β(p + v) = β(p) for v in the null space of W.
  Eigen::FullPivLU<MatX> lu(W);
  const MatX N = lu.kernel();
  EXPECT_EQ(N.cols(), m.P - b.size());
  EXPECT_LT((b.Pbeta * N).norm(), 1e-9 * N.norm());
}

}  // namespace
}  // namespace trajkit::identify
