#include "cli/commands.h"

#include <arpa/inet.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "runtime/log.h"

namespace roadrig::cli {

CLI::Validator FiniteIn(double min, double max, bool min_open) {
  const std::string range = std::string(min_open ? "(" : "[") + CLI::detail::to_string(min) +
                            " - " + CLI::detail::to_string(max) + "]";
  return CLI::Validator(
      [min, max, min_open, range](std::string& text) -> std::string {
        double v = 0.0;
        std::size_t used = 0;
        try {
          v = std::stod(text, &used);
        } catch (const std::out_of_range&) {
          return "out of range: " + text;
        } catch (const std::exception&) {
          return "not a number: " + text;
        }
        if (used != text.size() || text.find_first_of("xX") != std::string::npos ||
            std::isspace(static_cast<unsigned char>(text[0])) != 0) {
          return "not a decimal number: " + text;  // stod reads "0x10" and " 5" too
        }
        if (!std::isfinite(v)) return "not a finite number: " + text;
        if (v < min || v > max || (min_open && v == min)) {
          return "value " + text + " not in range " + range;
        }
        return "";
      },
      "FINITE in " + range);
}

CLI::Validator RunIdCheck() {
  return CLI::Validator(
      [](std::string& id) -> std::string {
        if (id.empty()) return "a run id is 1 to 31 characters: it is empty";
        if (id.size() > 31) {
          return "a run id is 1 to 31 characters: '" + id + "' has " + std::to_string(id.size());
        }
        for (const char c : id) {
          if (static_cast<unsigned char>(c) <= ' ' || c == 0x7f) {
            return "a run id has no space or control character: '" + id + "'";
          }
          // The run id is a DDS partition, which matches as a pattern: "*" would join every run.
          if (c == '*' || c == '?' || c == '[' || c == ']' || c == '\\') {
            return "a run id has none of * ? [ ] \\ (a DDS partition pattern): '" + id + "'";
          }
        }
        return "";
      },
      "RUN ID (1-31 characters)");
}

CLI::Validator Ipv4Check() {
  return CLI::Validator(
      [](std::string& address) -> std::string {
        in_addr parsed{};
        if (::inet_pton(AF_INET, address.c_str(), &parsed) != 1) {
          return "'" + address + "' is not an IPv4 address (a.b.c.d, each 0-255)";
        }
        return "";
      },
      "IPV4");
}

CLI::Validator NonEmpty() {
  return CLI::Validator(
      [](std::string& value) -> std::string { return value.empty() ? "must not be empty" : ""; },
      "NOT EMPTY");
}

void CommandRegistry::Add(CLI::App* sub, std::function<int()> action) {
  entries_.push_back({sub, std::move(action)});
}

int CommandRegistry::Run() const {
  for (const Entry& e : entries_) {
    if (e.sub->parsed()) return e.action();
  }
  log::Error("no subcommand given (see --help)");
  return kExitUsage;
}

}  // namespace roadrig::cli
