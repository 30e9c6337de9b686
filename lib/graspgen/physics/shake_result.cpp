#include "graspgen/physics/shake_result.hpp"

#include <nlohmann/json.hpp>

namespace graspgen {

ShakeSummary summarizeShake(const std::vector<ShakeOutcome>& outcomes, double pushed_limit_mm) {
  ShakeSummary s;
  s.pushed_limit_mm = pushed_limit_mm;
  for (const ShakeOutcome& o : outcomes) {
    ++s.shaken;
    s.replayed += o.replayed;
    s.pushed += o.pushed;
    s.pushed_mm.push_back(o.pushed_mm);
    (o.pass ? s.passed : s.failed)++;
    for (size_t d = 0; d < o.trials.size(); ++d)
      if (o.trials[d].run && !o.trials[d].pass) ++s.failed_by_direction[d];
  }
  return s;
}

std::string shakeSummaryJson(const ShakeSummary& s, const std::vector<std::pair<std::string, std::string>>& options,
                             const std::string& input, const std::string& output) {
  nlohmann::ordered_json j;
  j["program_version"] = GRASPGEN_VERSION;
  j["input"] = input;
  j["output"] = output;
  nlohmann::ordered_json o;
  for (const auto& [k, v] : options) o[k] = v;
  j["options"] = o;
  j["counts"] = {{"shaken", s.shaken}, {"passed", s.passed}, {"failed", s.failed}, {"written", s.written}};
  nlohmann::ordered_json dirs;
  for (size_t d = 0; d < kShakeDirections.size(); ++d) dirs[kShakeDirections[d]] = s.failed_by_direction[d];
  j["failed_by_direction"] = dirs;
  // only with replays: the summary of a list without motions stays as it was
  if (s.replayed > 0) {
    nlohmann::ordered_json r;
    r["replayed"] = s.replayed;
    r["pushed_limit_mm"] = s.pushed_limit_mm;
    r["pushed"] = s.pushed;
    r["pushed_mm"] = s.pushed_mm;
    j["replay"] = r;
  }
  j["seconds"] = s.seconds;
  j["threads"] = s.threads;
  // paths are bytes: one that is not UTF-8 is written with U+FFFD for its invalid bytes (JSON
  // holds text only), never an exception after the whole run
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace graspgen
