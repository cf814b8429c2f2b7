#include "aprl/train/sweep_pool.h"

#include <chrono>
#include <map>
#include <memory>
#include <thread>

#include "aprl/core/child_process.h"
#include "aprl/train/run_progress.h"

namespace aprl {
namespace {

bool Finished(const Sweep& sweep, size_t index) {
  return ReadRunProgress(sweep.RunFolder(index)).state == RunProgress::State::kFinished;
}

std::string Joined(const std::vector<std::string>& words) {
  std::string line;
  for (const auto& word : words) line += (line.empty() ? "" : " ") + word;
  return line;
}

}  // namespace

PoolResult RunSweepLocally(Sweep& sweep, const PoolSettings& settings, const std::atomic<bool>& stop,
                           const std::function<void(const std::string&)>& log) {
  PoolResult result;
  std::vector<size_t> queue;
  for (size_t i = 0; i < sweep.runs().size(); ++i) {
    if (Finished(sweep, i)) {
      ++result.finished;
      if (sweep.runs()[i].state != "finished") sweep.SetState(i, "finished");
    } else {
      queue.push_back(i);
    }
  }
  log(std::to_string(result.finished) + " of " + std::to_string(sweep.runs().size()) + " runs finished; " +
      std::to_string(queue.size()) + " to run, " + std::to_string(settings.jobs) + " at a time");
  std::map<size_t, std::unique_ptr<ChildProcess>> running;
  size_t next = 0;
  while (next < queue.size() || !running.empty()) {
    while (!stop && next < queue.size() && static_cast<int>(running.size()) < settings.jobs) {
      const size_t index = queue[next++];
      const std::vector<std::string> command = sweep.TaskCommand(index, settings.binary);
      running[index] = std::make_unique<ChildProcess>(command, sweep.LogFile(index));
      sweep.SetState(index, "running");
      log("start " + sweep.runs()[index].name() + ": " + Joined(command));
    }
    if (stop && !result.stopped) {  // once: a second SIGTERM would end a child before its checkpoint
      for (auto& [index, child] : running) child->Terminate();
      result.stopped = true;
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(settings.poll_seconds));
    for (auto it = running.begin(); it != running.end();) {
      const std::optional<int> code = it->second->Poll();
      if (!code) {
        ++it;
        continue;
      }
      const size_t index = it->first;
      const bool done = *code == 0 && Finished(sweep, index);
      const std::string state = done ? "finished" : (*code == 130 ? "stopped" : "failed");
      sweep.SetState(index, state, *code);
      result.finished += done ? 1 : 0;
      result.failed += state == "failed" ? 1 : 0;
      log(sweep.runs()[index].name() + " " + state + " (exit " + std::to_string(*code) + "), log " +
          sweep.LogFile(index).string());
      it = running.erase(it);
    }
    if (stop && next < queue.size()) next = queue.size();  // nothing new starts after a stop
  }
  return result;
}

}  // namespace aprl
