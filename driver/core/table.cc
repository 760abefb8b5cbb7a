#include "driver/core/table.h"

#include <algorithm>
#include <cmath>

namespace roadrig::driver {

std::string CheckTable(const std::vector<double>& x, const std::vector<double>& y,
                       const std::string& item, const std::string& axis) {
  if (x.size() < 2) return "needs at least two " + item + "s";
  if (y.size() != x.size()) return "the two columns differ in length";
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      return item + " " + std::to_string(i + 1) + " is not finite";
    }
    if (i > 0 && !(x[i] > x[i - 1])) {
      return item + " " + std::to_string(i + 1) + ": " + axis + " must increase strictly";
    }
  }
  return {};
}

double Interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto upper = std::upper_bound(x.begin(), x.end(), at);
  const auto i = static_cast<std::size_t>(upper - x.begin()) - 1;
  const double w = (at - x[i]) / (x[i + 1] - x[i]);
  return (1.0 - w) * y[i] + w * y[i + 1];
}

}  // namespace roadrig::driver
