#pragma once
// A function given by samples at strictly increasing abscissae: the shared mechanics of steering
// traces (angle against time) and target paths (Y against X).

#include <string>
#include <vector>

namespace roadrig::driver {

/// Checks the samples: two or more, finite, equal lengths, x strictly increasing. Empty when
/// usable, else the reason, naming the 1-based `item` ("sample", "point") and the `axis`.
std::string CheckTable(const std::vector<double>& x, const std::vector<double>& y,
                       const std::string& item, const std::string& axis);

/// y at `at`: linear between the samples, held beyond the ends.
double Interpolate(const std::vector<double>& x, const std::vector<double>& y, double at);

}  // namespace roadrig::driver
