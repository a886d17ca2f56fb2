#pragma once
// `animconv farm submit|status|wait` (docs/farm.md), registered on the program's command line
// beside the pipeline's stages.
#include <CLI/CLI.hpp>

namespace animconv::farm {

// Exit codes of `farm status` and `farm wait`, beside the program's 0, 1 and 2.
inline constexpr int kExitStillRunning = 3;  // status: some run has not ended yet

// Adds the `farm` subcommand; the chosen subcommand's exit code is stored in `exitCode`.
void addFarmCommand(CLI::App& app, int& exitCode);

}  // namespace animconv::farm
