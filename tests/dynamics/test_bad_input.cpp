// Bad inputs give trajkit::Error of the right kind, never a silently wrong result.
#include <limits>

#include "fixtures.hpp"

namespace trajkit::test {
namespace {

template <class F>
void expectKind(F&& f, ErrorKind kind, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "no exception (expected '" << fragment << "')";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), kind) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(BadInput, WrongVectorLengths) {
  const Robot r = puma560();
  const VecX ok = VecX::Zero(6), shortv = VecX::Zero(5);
  expectKind([&] { rnea(r, shortv, ok, ok); }, ErrorKind::BadInput, "q:");
  expectKind([&] { rnea(r, ok, shortv, ok); }, ErrorKind::BadInput, "qd:");
  expectKind([&] { rnea(r, ok, ok, VecX(VecX::Zero(7))); }, ErrorKind::BadInput, "qdd:");
  expectKind([&] { crba(r, shortv); }, ErrorKind::BadInput, "length 5");
  expectKind([&] { forwardDynamics(r, ok, ok, shortv); }, ErrorKind::BadInput, "tau:");
  expectKind([&] { computeCoriolisMatrix(r, ok, shortv); }, ErrorKind::BadInput, "qd:");
  expectKind([&] { computeGravity(r, shortv); }, ErrorKind::BadInput, "q:");
  expectKind([&] { regressor(r, ok, ok, shortv); }, ErrorKind::BadInput, "qdd:");
  expectKind([&] { kineticEnergy(r, ok, shortv); }, ErrorKind::BadInput, "qd:");
  expectKind([&] { potentialEnergy(r, shortv); }, ErrorKind::BadInput, "q:");
  expectKind([&] { recursiveLagrange(r, shortv, ok); }, ErrorKind::BadInput, "q:");
  expectKind([&] { directLagrange(r, ok, shortv); }, ErrorKind::BadInput, "qd:");
  expectKind([&] { withDynamicParameters(r, VecX::Zero(10)); }, ErrorKind::BadInput, "84 dynamic parameters");
}

TEST(BadInput, NonFiniteNumbers) {
  const Robot r = puma560();
  const VecX ok = VecX::Zero(6);
  VecX bad = ok;
  bad[2] = std::numeric_limits<double>::quiet_NaN();
  expectKind([&] { rnea(r, bad, ok, ok); }, ErrorKind::BadInput, "q[2] is not a finite number");
  bad[2] = std::numeric_limits<double>::infinity();
  expectKind([&] { forwardDynamics(r, ok, bad, ok); }, ErrorKind::BadInput, "qd[2]");
  expectKind([&] { forwardDynamics(r, ok, ok, bad); }, ErrorKind::BadInput, "tau[2]");
  expectKind([&] { crba(r, bad); }, ErrorKind::BadInput, "q[2]");
}

TEST(BadInput, InconsistentRobot) {
  Robot r = puma560();
  r.links.pop_back();
  expectKind([&] { rnea(r, VecX(VecX::Zero(6)), VecX(VecX::Zero(6)), VecX(VecX::Zero(6))); },
             ErrorKind::BadInput, "one link and one actuator per joint");
}

TEST(Numerical, SingularInertiaMatrix) {
  // Massless chain, no rotors: H(q) = 0 is not positive definite.
  Robot r = randomChain(4000, 3, {true, false, false});
  for (LinkInertia& L : r.links) L = LinkInertia{};
  const VecX z = VecX::Zero(3);
  expectKind([&] { forwardDynamics(r, z, z, z, DynamicsOptions{true, Armature::none, false}); }, ErrorKind::Numerical,
             "not positive definite");
}

}  // namespace trajkit::test
