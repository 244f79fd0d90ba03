#pragma once
// Fixed-point update with Irons-Tuck (Aitken) relaxation, for the steady thermo-mechanical couplings
// (docs/theory/coupling.md): x <- x + omega (F(x) - x), omega from the last two residuals.
#include <algorithm>
#include <cmath>
#include <vector>

namespace rbsim {

class AitkenRelaxation {
public:
  /// `enabled` false: the plain fixed point (omega = 1), as P2 iterates.
  explicit AitkenRelaxation(bool enabled) : enabled_(enabled) {}

  /// Moves `x` towards `mapped` = F(x); returns the largest |F(x) - x|.
  double update(std::vector<double>& x, const std::vector<double>& mapped) {
    std::vector<double> r(x.size());
    double change = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      r[i] = mapped[i] - x[i];
      change = std::max(change, std::abs(r[i]));
    }
    if (enabled_ && r_prev_.size() == r.size()) {
      double num = 0.0, den = 0.0;
      for (std::size_t i = 0; i < r.size(); ++i) {
        const double dr = r[i] - r_prev_[i];
        num += r_prev_[i] * dr;
        den += dr * dr;
      }
      if (den > 0.0) omega_ = std::clamp(-omega_ * num / den, 0.05, 1.5);
    }
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += omega_ * r[i];
    r_prev_ = std::move(r);
    return change;
  }

private:
  bool enabled_;
  double omega_ = 1.0;
  std::vector<double> r_prev_;
};

} // namespace rbsim
