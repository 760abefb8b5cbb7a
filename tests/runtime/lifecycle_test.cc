// runtime/lifecycle.h: the order RunRole drives a role through, and when the outcome is final
// (on_teardown) relative to what the role still does.
#include "runtime/lifecycle.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace roadrig::runtime {
namespace {

class Recorder final : public Role {
 public:
  Recorder(std::vector<std::string>* calls, bool finish_ok)
      : calls_(calls), finish_ok_(finish_ok) {}
  void Configure(Bus* /*bus*/) override { calls_->push_back("Configure"); }
  bool Activate(std::string* /*error*/) override {
    calls_->push_back("Activate");
    return true;
  }
  StepResult Step(std::string* /*error*/) override {
    calls_->push_back("Step");
    return ++steps_ < 2 ? StepResult::kContinue : StepResult::kDone;
  }
  bool Finish(std::string* error) override {
    calls_->push_back("Finish");
    if (!finish_ok_) *error = "the last states were not acknowledged";
    return finish_ok_;
  }
  void AfterEnd() override { calls_->push_back("AfterEnd"); }
  void OnFailure(const std::string& /*error*/) override { calls_->push_back("OnFailure"); }
  void Shutdown() override { calls_->push_back("Shutdown"); }

 private:
  std::vector<std::string>* calls_;
  bool finish_ok_;
  int steps_ = 0;
};

TEST(Lifecycle, TheOutcomeIsFinalBeforeWhatTheRoleDoesAfterItsEnd) {
  std::vector<std::string> calls;
  Recorder role(&calls, true);
  const int code =
      RunRole(&role, nullptr, [&](int c) { calls.push_back("final " + std::to_string(c)); });
  EXPECT_EQ(code, 0);
  const std::vector<std::string> expected{"Configure", "Activate", "Step",     "Step",
                                          "Finish",    "final 0",  "AfterEnd", "Shutdown"};
  EXPECT_EQ(calls, expected);
}

TEST(Lifecycle, AFinishThatFailsIsToldAndHasNoAfterEnd) {
  std::vector<std::string> calls;
  Recorder role(&calls, false);
  const int code =
      RunRole(&role, nullptr, [&](int c) { calls.push_back("final " + std::to_string(c)); });
  EXPECT_EQ(code, 1);
  const std::vector<std::string> expected{"Configure", "Activate",  "Step",    "Step",
                                          "Finish",    "OnFailure", "final 1", "Shutdown"};
  EXPECT_EQ(calls, expected);
}

}  // namespace
}  // namespace roadrig::runtime
