// `roadrig check DIR [--expect FILE] [--junit FILE]`, and the judgement at the end of `roadrig
// run` and `roadrig launch` (docs/ci.md): each expectation with its value, exit 1 when one
// fails, JUnit XML on request.

#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "config/whole_file.h"
#include "runtime/log.h"
#include "sim/check.h"

namespace roadrig::cli {

namespace {

struct CheckArgs {
  std::string dir;
  std::string expect;
  std::string junit;
};

}  // namespace

int ReportCheck(const sim::CheckResult& result, const std::string& junit) {
  int failed = 0;
  std::string names;
  for (const scenario::Outcome& o : result.outcomes) {
    std::printf("expect %-24s %s  %s (expected %s)\n", o.name.c_str(),
                o.passed ? "passed" : "FAILED", o.value.c_str(), o.expected.c_str());
    if (!o.passed) {
      ++failed;
      names += (names.empty() ? "" : "; ") + o.name + " = " + o.value + ", expected " + o.expected;
    }
  }
  if (!junit.empty()) {
    if (std::string why;
        !config::WriteWholeFile(junit, scenario::JunitXml(result.suite, result.outcomes), &why)) {
      log::Error("failed: {}", why);
      return kExitFailed;
    }
  }
  if (failed != 0) {
    log::Error("failed: {} of {} expectations: {}", failed, result.outcomes.size(), names);
    return kExitFailed;
  }
  std::printf("expect: all %zu passed\n", result.outcomes.size());
  return kExitDone;
}

int JudgeAfterRun(const std::string& dir, bool scenario_expects, const std::string& expect,
                  const std::string& junit) {
  if (!scenario_expects && expect.empty() && junit.empty()) return kExitDone;
  return ReportCheck(sim::CheckRecording(dir, expect), junit);
}

void AddExpectOptions(CLI::App* sub, std::string* expect, std::string* junit) {
  sub->add_option("--expect", *expect,
                  "judge the run against this file's expectations (a YAML mapping, or a scenario "
                  "with an expect block) in place of the scenario's")
      ->check(CLI::ExistingFile);
  sub->add_option("--junit", *junit,
                  "write the outcomes of the expectations as JUnit XML to FILE (docs/ci.md)");
}

void RegisterCheckCommand(CLI::App& app, CommandRegistry* registry) {
  auto a = std::make_shared<CheckArgs>();
  CLI::App* sub = app.add_subcommand(
      "check",
      "Judge a recording against its scenario's expectations (or --expect FILE): each with its "
      "value; exit 1 when one fails");
  sub->add_option("dir", a->dir, "the recording's folder (summary.json, trace.csv)")->required();
  AddExpectOptions(sub, &a->expect, &a->junit);
  registry->Add(sub, [a] {
    sim::CheckOutputPaths(a->dir, a->junit);
    return ReportCheck(sim::CheckRecording(a->dir, a->expect), a->junit);
  });
}

}  // namespace roadrig::cli
