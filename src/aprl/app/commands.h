// The subcommands of `aprl`, one file each; every file only parses options and calls the library.
#pragma once

#include <CLI/CLI.hpp>

namespace aprl {

// Each adds one subcommand (with its options and callback) to the `aprl` application.
void AddShowConfigCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);
void AddTrainCommand(CLI::App& app);
void AddResumeCommand(CLI::App& app);
void AddEvalCommand(CLI::App& app);
void AddFinetuneCommand(CLI::App& app);
void AddRenderCommand(CLI::App& app);
void AddEnvCheckCommand(CLI::App& app);
void AddSweepCommand(CLI::App& app);
void AddReportCommand(CLI::App& app);
void AddEmulateGo1Command(CLI::App& app);
void AddRobotCommand(CLI::App& app);

}  // namespace aprl
