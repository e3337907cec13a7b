#include "trajkit/core/euler.hxx"

namespace trajkit {

template AngleSetSolutionT<double> eulerZYZInverse(const Mat3T<double>&, AngleBranch,
                                                   const std::optional<Vec3T<double>>&,
                                                   const AngleSetOptions&);
template AngleSetSolutionT<double> rpyInverse(const Mat3T<double>&, AngleBranch,
                                              const std::optional<Vec3T<double>>&,
                                              const AngleSetOptions&);

}  // namespace trajkit
