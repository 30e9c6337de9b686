#pragma once
// The file stem of a run's outputs (a job's or a selection's output.name).
#include <string>

namespace graspgen {

// throws Error(file, where) unless name is a plain file stem: valid UTF-8, no '/' or control
// characters, not '.' or '..', at most 200 bytes
void checkOutputName(const std::string& name, const std::string& file, const std::string& where);

}  // namespace graspgen
