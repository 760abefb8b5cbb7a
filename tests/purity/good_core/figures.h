#pragma once
// A fixture for purity.check_accepts_a_pure_core: the standard library, Eigen and its own folder.

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "good_core/more.h"

inline double Norm(const Eigen::Vector2d& v) { return std::sqrt(v.squaredNorm()); }
