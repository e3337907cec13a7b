#pragma once
// Base parameters by QR (Gautier 1990; spec/90 §3): W p = W_b β for all p, β = p_1 + K_d p_2
// = P_β p, with symbolic definitions of every β_i in the standard parameters.
#include <cstdint>
#include <string>
#include <vector>

#include "trajkit/identify/model.hpp"

namespace trajkit::identify {

struct BaseOptions {
  int samples = 0;         ///< N_r; 0: max(300, ⌈5P/n⌉)   (§3.2 step 1)
  std::uint64_t seed = 1;  ///< SplitMix64 seed of the random samples
};

/// One term coef·param of a base-parameter definition.
struct BaseTerm {
  std::string param;
  double coef;
};

struct BaseParameterMap {
  std::vector<int> independent;  ///< standard column of each β_i (elimination order)
  std::vector<int> dependent;    ///< the other standard columns (elimination order)
  MatX Kd;                       ///< P_b × |dependent|
  MatX Pbeta;                    ///< P_b × P
  std::vector<std::string> names, units, definitions;
  std::vector<std::vector<BaseTerm>> terms;  ///< definitions as coefficient lists
  double rankTolerance = 0;  ///< τ_rank of §3.2 step 3
  double rankGap = 0;        ///< min kept |R_kk| / max dropped |R_kk| (∞ if none dropped)
  int samples = 0;
  std::uint64_t seed = 1;
  std::vector<std::string> warnings;

  int size() const { return static_cast<int>(independent.size()); }
  VecX toBase(const VecX& p) const { return Pbeta * p; }
  /// W → W_b: the independent columns of W.
  MatX reduce(const MatX& W) const;
};

/// §3.2 steps 1–7. Throws trajkit::Error (Numerical) when W_2 = W_1 K_d fails its check.
BaseParameterMap computeBaseParameters(const Model& model, const BaseOptions& options = {});

/// The elimination order π of §3.2 step 2: per link Kx, Ky, Kz, Kxy, Kxz, Kyz, mx, my, mz, m,
/// then Ia, fv, fc, off.
std::vector<int> eliminationOrder(const Model& model);

}  // namespace trajkit::identify
