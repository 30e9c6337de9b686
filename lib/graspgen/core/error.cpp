#include "graspgen/core/error.hpp"

namespace graspgen {
namespace {
std::string compose(const std::string& file, const std::string& where, const std::string& problem,
                    const std::string& fix) {
  std::string s;
  if (!file.empty()) s += file;
  if (!where.empty()) s += (s.empty() ? "" : ":") + where;
  if (!s.empty()) s += ": ";
  s += problem;
  if (!fix.empty()) s += " (fix: " + fix + ")";
  return s;
}
}  // namespace

Error::Error(std::string file, std::string where, std::string problem, std::string fix,
             ErrorKind kind)
    : std::runtime_error(compose(file, where, problem, fix)),
      file_(std::move(file)),
      where_(std::move(where)),
      problem_(std::move(problem)),
      fix_(std::move(fix)),
      kind_(kind) {}

void ensure(bool cond, const std::string& what) {
  if (!cond) throw Error({}, {}, "internal error: " + what, {}, ErrorKind::Internal);
}

}  // namespace graspgen
