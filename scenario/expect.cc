#include "scenario/expect.h"

#include <algorithm>
#include <cmath>

namespace roadrig::scenario {

namespace {

// The shortest text that reads back as `v` (nlohmann's), "null" for a value that is not finite.
std::string Text(double v) { return nlohmann::json(v).dump(); }

// A count (deadline misses, held steps) as a whole number where it is one.
std::string Text(double v, bool count) {
  if (count && std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15) {
    return std::to_string(static_cast<long long>(v));
  }
  return Text(v);
}

std::string Describe(const Bound& b, bool count) {
  if (b.min && b.max) return "in " + Text(*b.min, count) + " .. " + Text(*b.max, count);
  if (b.min) return "at least " + Text(*b.min, count);
  return "at most " + Text(*b.max, count);
}

bool Within(const Bound& b, double v) {
  if (!std::isfinite(v)) return false;
  if (b.min && v < *b.min) return false;
  if (b.max && v > *b.max) return false;
  return true;
}

// `value` of the summary at `path` ("plant", "deadline_misses") as a number, or `absent` when a
// part of the path is missing (a run in process has no plant account).
double NumberAt(const nlohmann::json& summary, std::initializer_list<const char*> path,
                double absent) {
  const nlohmann::json* node = &summary;
  for (const char* key : path) {
    if (!node->is_object() || !node->contains(key)) return absent;
    node = &(*node)[key];
  }
  return node->is_number() ? node->get<double>() : std::nan("");
}

std::string XmlEscaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // XML 1.0 has no other control character than tab, newline and carriage return.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
          out += '?';
        } else {
          out += c;
        }
    }
  }
  return out;
}

}  // namespace

const std::vector<std::string>& ExpectableMetrics() {
  static const std::vector<std::string> kNames = {"max_roll_deg",
                                                  "max_pitch_deg",
                                                  "yaw_end_deg",
                                                  "max_abs_yaw_deg",
                                                  "max_yaw_rate_deg_per_s",
                                                  "max_ay_m_per_s2",
                                                  "max_az_m_per_s2",
                                                  "max_v_m_per_s",
                                                  "max_abs_y_m",
                                                  "y_end_m",
                                                  "min_fz_n"};
  return kNames;
}

std::optional<Expectations> ParseExpectations(const nlohmann::ordered_json& block, bool has_track,
                                              std::string* key, std::string* reason) {
  const auto fail = [&](const std::string& k, const std::string& why) {
    *key = k;
    *reason = why;
    return std::nullopt;
  };
  if (!block.is_object()) return fail("", "expected a mapping of expectations");
  if (block.empty()) return fail("", "no expectation in it");
  Expectations e;
  e.written = block;
  const std::vector<std::string>& metrics = ExpectableMetrics();
  for (const auto& [name, value] : block.items()) {
    Expectation x;
    x.name = name;
    if (name == "lane_kept" || name == "recording_complete") {
      if (!value.is_boolean()) return fail(name, "expected true or false");
      if (name == "lane_kept" && !has_track) {
        return fail(name,
                    "needs the closed-loop driver on the built-in ISO 3888-1 track (steering: "
                    "{type: path_follower, path: iso3888})");
      }
      x.flag = value.get<bool>();
    } else if (name == "deadline_misses" || name == "held_steps" ||
               std::find(metrics.begin(), metrics.end(), name) != metrics.end()) {
      if (!value.is_object()) return fail(name, "expected {min: A}, {max: B} or both");
      for (const auto& [end, v] : value.items()) {
        if (end != "min" && end != "max") return fail(name + "." + end, "unknown key");
        if (!v.is_number() || !std::isfinite(v.get<double>())) {
          return fail(name + "." + end, "expected a number");
        }
        (end == "min" ? x.bound.min : x.bound.max) = v.get<double>();
      }
      if (!x.bound.min && !x.bound.max) return fail(name, "expected {min: A}, {max: B} or both");
      if (x.bound.min && x.bound.max && *x.bound.min > *x.bound.max) {
        return fail(name, "min " + Text(*x.bound.min) + " is above max " + Text(*x.bound.max));
      }
    } else {
      std::string list;
      for (const std::string& m : metrics) list += m + ", ";
      return fail(name, "unknown expectation: one of " + list +
                            "lane_kept, recording_complete, deadline_misses, held_steps");
    }
    e.items.push_back(std::move(x));
  }
  return e;
}

std::vector<Outcome> Judge(const Expectations& e, const RecordingFacts& facts) {
  std::vector<Outcome> out;
  const nlohmann::json& summary = facts.summary;
  for (const Expectation& x : e.items) {
    Outcome o;
    o.name = x.name;
    if (x.name == "lane_kept") {
      o.expected = *x.flag ? "true" : "false";
      if (!facts.worst_gate_m) {
        o.value = "no track";
      } else {
        const bool kept = *facts.worst_gate_m <= 0.0;
        o.value = std::string(kept ? "true" : "false") + " (the footprint reached " +
                  Text(*facts.worst_gate_m) + " m " + (kept ? "inside" : "outside") +
                  " the gates at worst)";
        o.passed = kept == *x.flag;
      }
    } else if (x.name == "recording_complete") {
      o.expected = *x.flag ? "true" : "false";
      const nlohmann::json* rec =
          summary.contains("recording") ? &summary["recording"] : nullptr;  // absent: in process
      const bool steps = rec == nullptr || rec->value("complete", false);
      const std::string recorded = summary.value("trace_csv_sha256", std::string());
      const bool whole = !recorded.empty() && recorded == facts.trace_sha256;
      const bool complete = steps && whole;
      o.value = complete ? "true"
                : !steps ? "false (steps are missing: summary.json, \"recording\")"
                         : "false (trace.csv is not the file the summary's SHA-256 names)";
      o.passed = complete == *x.flag;
    } else {
      double v = 0.0;
      if (x.name == "deadline_misses") {
        v = NumberAt(summary, {"plant", "deadline_misses"}, 0.0);
      } else if (x.name == "held_steps") {
        v = 0.0;
        if (summary.contains("plant") && summary["plant"].contains("inputs")) {
          for (const auto& [topic, account] : summary["plant"]["inputs"].items()) {
            v += NumberAt(account, {"held"}, std::nan(""));
          }
        }
      } else {
        v = NumberAt(summary, {"metrics", x.name.c_str()}, std::nan(""));
      }
      const bool count = x.name == "deadline_misses" || x.name == "held_steps";
      o.value = Text(v, count);
      o.expected = Describe(x.bound, count);
      o.passed = Within(x.bound, v);
    }
    out.push_back(std::move(o));
  }
  return out;
}

std::string JunitXml(const std::string& suite, const std::vector<Outcome>& outcomes) {
  int failures = 0;
  for (const Outcome& o : outcomes) failures += o.passed ? 0 : 1;
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites>\n";
  xml += "  <testsuite name=\"" + XmlEscaped(suite) + "\" tests=\"" +
         std::to_string(outcomes.size()) + "\" failures=\"" + std::to_string(failures) +
         "\" errors=\"0\">\n";
  for (const Outcome& o : outcomes) {
    xml +=
        "    <testcase classname=\"" + XmlEscaped(suite) + "\" name=\"" + XmlEscaped(o.name) + "\"";
    if (o.passed) {
      xml += "/>\n";
    } else {
      const std::string message = o.name + " = " + o.value + ", expected " + o.expected;
      xml += ">\n      <failure message=\"" + XmlEscaped(message) + "\">" + XmlEscaped(message) +
             "</failure>\n    </testcase>\n";
    }
  }
  xml += "  </testsuite>\n</testsuites>\n";
  return xml;
}

}  // namespace roadrig::scenario
