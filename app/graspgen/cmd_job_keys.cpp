// graspgen job-keys: prints the table of the job file's keys (meaning, default) that
// docs/job-reference.md holds, made from the keys' rows (job/job_options.hpp).
#include <CLI/CLI.hpp>
#include <iostream>

#include "common/command.hpp"
#include "graspgen/job/job_options.hpp"

namespace {

graspgen::app::Register reg({"job-keys", "print the job file's keys as a Markdown table (docs/job-reference.md)", [](CLI::App&) {
  return [] {
    std::cout << graspgen::jobKeyTable();
    return 0;
  };
}});

}  // namespace
