// The exit codes of every `trajlab` command (README, "Exit codes").
#pragma once

namespace trajlab {

constexpr int kExitSuccess = 0;   // the command did what it was asked
constexpr int kExitFailed = 1;    // a plan, search or solve ran and did not succeed
constexpr int kExitBadInput = 2;  // bad arguments, config, map or problem: nothing ran

}  // namespace trajlab
