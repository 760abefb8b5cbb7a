// Vehicle parameter files: the paper's file loads; broken files are refused with an error that
// names the file and the key.

#include "plant/config/vehicle_params.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "tests/support/test_support.h"

namespace roadrig::plant {
namespace {

using config::ConfigError;

const std::string kPaper = testing::SourcePath("scenarios/vehicles/paper_table1.yaml");

TEST(VehicleParams, PaperFileLoadsWithItsUnitsConverted) {
  const VehicleParams p = LoadVehicleParams(kPaper);
  EXPECT_EQ(p.ms_kg, 850.0);
  EXPECT_EQ(p.kt_n_per_m, 175500.0);
  EXPECT_DOUBLE_EQ(p.omega_rad, 2.0 * std::numbers::pi / 180.0);
  EXPECT_DOUBLE_EQ(p.camber0_rad, -std::numbers::pi / 180.0);
  // A0 and A2 converted with 1 lbf = 4.4482216152605 N exactly (docs/model.md 3.1).
  EXPECT_EQ(p.tyre.a0_n_per_rad, 914.02 * 4.4482216152605);
  EXPECT_EQ(p.tyre.a2_n, 2028.24 * 4.4482216152605);
  EXPECT_NEAR(p.tyre.a0_n_per_rad, 4065.763521, 5e-7);
  EXPECT_NEAR(p.tyre.a2_n, 9022.061009, 5e-7);
}

class BrokenFile : public ::testing::Test {
 protected:
  void SetUp() override { node_ = YAML::LoadFile(kPaper); }
  void TearDown() override { std::filesystem::remove(path_); }

  // Writes the (modified) node and expects it refused, naming the file and `key`.
  void ExpectRefused(const std::string& key, const std::string& reason_part) {
    {
      std::ofstream out(path_);
      out << node_;
    }
    try {
      LoadVehicleParams(path_);
      ADD_FAILURE() << "accepted a file with a bad " << key;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.file(), path_);
      EXPECT_NE(e.key().find(key), std::string::npos) << e.what();
      EXPECT_NE(e.reason().find(reason_part), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path_), std::string::npos);
    }
  }

  YAML::Node node_;
  std::string path_ = (std::filesystem::temp_directory_path() /
                       ("roadrig_vehicle_" + std::to_string(::getpid()) + "_" +
                        ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml"))
                          .string();
};

TEST_F(BrokenFile, UnknownKey) {
  node_["kf_n_per_mm"] = 20;
  ExpectRefused("kf_n_per_mm", "unknown key");
}

TEST_F(BrokenFile, MissingKey) {
  node_.remove("kt_n_per_m");
  ExpectRefused("kt_n_per_m", "missing");
}

TEST_F(BrokenFile, NotANumber) {
  node_["ms_kg"] = "heavy";
  ExpectRefused("ms_kg", "not a number");
}

TEST_F(BrokenFile, NotFinite) {
  node_["cf_n_s_per_m"] = ".nan";
  ExpectRefused("cf_n_s_per_m", "finite");
}

TEST_F(BrokenFile, ZeroMass) {
  node_["m3_kg"] = 0;
  ExpectRefused("m3_kg", "> 0");
}

TEST_F(BrokenFile, NegativeInertia) {
  node_["iz_kg_m2"] = -3200;
  ExpectRefused("iz_kg_m2", "> 0");
}

TEST_F(BrokenFile, NegativeStiffness) {
  node_["kr_n_per_m"] = -1;
  ExpectRefused("kr_n_per_m", ">= 0");
}

TEST_F(BrokenFile, NegativeDamping) {
  node_["ct_n_s_per_m"] = -200;
  ExpectRefused("ct_n_s_per_m", ">= 0");
}

TEST_F(BrokenFile, ZeroTrack) {
  node_["tr_m"] = 0;
  ExpectRefused("tr_m", "> 0");
}

TEST_F(BrokenFile, NegativeLength) {
  node_["lf_m"] = -1.3;
  ExpectRefused("lf_m", "> 0");
}

TEST_F(BrokenFile, NoFriction) {
  node_["mu0"] = 0;
  ExpectRefused("mu0", "> 0");
}

TEST_F(BrokenFile, MassMatrixNotPositiveDefinite) {
  node_["ixz_kg_m2"] = 5000;  // |Ixz| > sqrt(Ixs (Iz + Izp))
  ExpectRefused("ixz_kg_m2", "positive definite");
}

TEST_F(BrokenFile, SpringOffTheArm) {
  node_["ts_m"] = 0.7;
  ExpectRefused("ts_m", "tw_m");
}

TEST_F(BrokenFile, BothUnitsOfA0) {
  node_["a0_n_per_rad"] = 4065.763521;
  ExpectRefused("a0_n_per_rad", "not both");
}

TEST_F(BrokenFile, NotAMapping) {
  node_ = YAML::Load("[1, 2, 3]");
  ExpectRefused("", "mapping");
}

TEST(VehicleParams, AlternativeUnitsForTheCalspanCoefficients) {
  YAML::Node node = YAML::LoadFile(kPaper);
  node.remove("a0_lbf_per_rad");
  node["a0_n_per_rad"] = 4000.0;
  EXPECT_EQ(ParseVehicleParams(node, "inline").tyre.a0_n_per_rad, 4000.0);
}

TEST(VehicleParams, MissingFileAndBadYaml) {
  try {
    LoadVehicleParams("/nonexistent/vehicle.yaml");
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/vehicle.yaml");
    EXPECT_NE(e.reason().find("no such file"), std::string::npos);
  }
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("roadrig_bad_yaml_" + std::to_string(::getpid()) + ".yaml"))
                               .string();
  {
    std::ofstream out(path);
    out << "ms_kg: [850\nm1_kg: 40\n";
  }
  try {
    LoadVehicleParams(path);
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_NE(e.reason().find("YAML syntax"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace roadrig::plant
