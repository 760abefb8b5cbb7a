#pragma once
// A fixture for purity.check_accepts_a_pure_core: "standard library words" in comments are no
// includes: <fstream>, <linux/input.h>.

inline constexpr int kAnswer = 42;
