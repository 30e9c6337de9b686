#pragma once
// The selection file's keys, declared once. Each key is one row of selectKeys(): the key, the
// member of SelectJob it sets (the selector's options, SelectOptions, or the file's own), its
// range and its line of documentation. The reader (select_job.cpp), the defaults and range tests
// and the table of docs/selection-reference.md (`graspselect --keys`) are all made from the rows.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "graspgen/select/select_job.hpp"

namespace graspgen {

using SelectKeyMember = std::variant<double*, int*, std::uint64_t*, std::string*, YawPolicy*, Pose*>;

enum class SelectKeyUnit {
  Plain,
  Required,      // a number that must be given
  Degrees,       // the file writes degrees, the struct holds radians
  Path,          // resolved against the selection file's folder; absent: that folder
  RequiredPath,  // resolved the same, and the key must be given
};

struct SelectKey {
  const char* key;                        // "ring.yaw": the key yaw of the map ring
  SelectKeyMember (*member)(SelectJob&);  // the member of the job the key sets
  double lo, hi;                          // range of a number (or of an integer)
  const char* doc;                        // the meaning (docs/selection-reference.md)
  const char* default_doc = nullptr;      // the default in words; nullptr: SelectJob{}'s value
  SelectKeyUnit unit = SelectKeyUnit::Plain;
};

// every key of the selection file, in the order the reader reads them
const std::vector<SelectKey>& selectKeys();

// the names the selection file writes for the yaw policies
const char* yawPolicyName(YawPolicy y);
// a key's value as docs/selection-reference.md writes it (in the file's units)
std::string selectKeyText(const SelectKey& k, const SelectJob& job);
// the Markdown table of the keys (docs/selection-reference.md, `graspselect --keys`)
std::string selectKeyTable();

}  // namespace graspgen
