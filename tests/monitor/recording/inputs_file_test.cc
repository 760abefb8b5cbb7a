// inputs.csv: written in %.17g and read back to the same bits; errors name the file and line.
#include "monitor/recording/inputs_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "config/config_error.h"

namespace roadrig::monitor {
namespace {

std::string TempPath(const char* name) {
  return ::testing::TempDir() + "/" + std::to_string(::getpid()) + "_" + name;
}

TEST(InputsFile, RoundTripsEveryBit) {
  const std::string path = TempPath("inputs.csv");
  InputsWriter w;
  std::string error;
  ASSERT_TRUE(w.Open(path, true, &error)) << error;
  std::vector<InputsRow> written;
  for (std::uint64_t k = 0; k < 50; ++k) {
    InputsRow r;
    r.step = k;
    r.t_s = static_cast<double>(k) * 1e-3;
    for (int i = 0; i < 4; ++i) {
      r.u_m[static_cast<std::size_t>(i)] = std::sin(0.1 * static_cast<double>(k) + i) * 1e-2;
      r.ud_m_per_s[static_cast<std::size_t>(i)] = std::nextafter(1.0 / 3.0, 1.0) * i;
    }
    r.delta_rad = -std::exp(-static_cast<double>(k));
    ASSERT_TRUE(w.Write(r));
    written.push_back(r);
  }
  ASSERT_TRUE(w.Close(&error)) << error;
  const std::vector<InputsRow> read = ReadInputs(path);
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].step, written[i].step);
    EXPECT_EQ(read[i].t_s, written[i].t_s);
    EXPECT_EQ(read[i].u_m, written[i].u_m);
    EXPECT_EQ(read[i].ud_m_per_s, written[i].ud_m_per_s);
    EXPECT_EQ(read[i].delta_rad, written[i].delta_rad);
  }
  std::remove(path.c_str());
}

TEST(InputsFile, ErrorsNameFileLineAndColumn) {
  const std::string path = TempPath("bad_inputs.csv");
  // The config::ConfigError that ReadInputs throws: its file ("FILE:LINE") and its reason.
  const auto refusal = [&path]() -> std::pair<std::string, std::string> {
    try {
      ReadInputs(path);
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.what(), e.file() + ": " + e.reason());
      return {e.file(), e.reason()};
    }
    return {"(not refused)", ""};
  };
  {
    std::ofstream f(path);
    f << "step,t,u1,u2,u3,u4,ud1,ud2,ud3,ud4,delta\n";
    f << "0,0,0,0,0,0,0,0,0,0,0\n";
    f << "1,0.001,0,0,x,0,0,0,0,0,0\n";
  }
  EXPECT_EQ(refusal(), std::make_pair(path + ":3", std::string("column u3: 'x' is not a number")));
  {
    std::ofstream f(path);
    f << "step,t,u1\n";
  }
  EXPECT_EQ(refusal().first, path + ":1");
  EXPECT_EQ(refusal().second.rfind("the header is not '", 0), 0u) << refusal().second;
  {
    std::ofstream f(path);
    f << "step,t,u1,u2,u3,u4,ud1,ud2,ud3,ud4,delta\n0,0,0\n";
  }
  EXPECT_EQ(refusal(), std::make_pair(path + ":2", std::string("3 columns, not 11")));
  std::remove(path.c_str());
  EXPECT_EQ(refusal().first, path);  // no such file: the file, and why it cannot be opened
}

}  // namespace
}  // namespace roadrig::monitor
