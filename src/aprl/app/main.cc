// `aprl`: the command line. Bad input (config keys, values, options, files) exits with code 2.
#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>

#include "aprl/app/commands.h"
#include "aprl/core/error.h"
#include "aprl/nn/allocator.h"

int main(int argc, char** argv) {
  aprl::TuneAllocator();
  // A video encoder (ffmpeg on a pipe) that dies must surface as a write error, not kill the process.
  std::signal(SIGPIPE, SIG_IGN);
  CLI::App app{"aprl: learning to walk with adaptive policy regularization (APRL) on the Unitree Go1"};
  app.require_subcommand(1);
  aprl::AddTrainCommand(app);
  aprl::AddResumeCommand(app);
  aprl::AddEvalCommand(app);
  aprl::AddFinetuneCommand(app);
  aprl::AddRenderCommand(app);
  aprl::AddShowConfigCommand(app);
  aprl::AddBenchCommand(app);
  aprl::AddEnvCheckCommand(app);
  aprl::AddSweepCommand(app);
  aprl::AddReportCommand(app);
  aprl::AddEmulateGo1Command(app);
  aprl::AddRobotCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const aprl::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
