// Settings of the synchronous trainer: run length, warm-up with random actions, logging and checkpoints.
// Defaults are the released code's (spec §6.6, §6.9) and the (log every 1 000, checkpoint every 5
// 000).
#pragma once

namespace aprl {

struct TrainSettings {
  int steps = 40000;              // environment steps of the run
  int start_training = 1000;      // random actions and no updates before this step
  double exploration_eps = 0.15;  // warm-up: chance of random actions scaled by 1.5 A instead of A
  int log_every = 1000;           // steps per metrics row
  int checkpoint_every = 5000;    // steps between checkpoints (also on SIGINT / SIGTERM and at the end)
  int keep_checkpoints = 2;       // newest checkpoints kept
  double eval_seconds = 20.0;     // deterministic evaluation at the end of the run; 0 = none
  int video_every = 0;  // steps between video clips of the deterministic policy (run/videos/); 0 = none
  double video_seconds = 5.0;  // simulated length of each clip, s
  // Fine-tuning (aprl finetune sets finetune_start): the actor is pulled towards the policy it started
  // from, so that it cannot follow critics that are still wrong about the new dynamics far from its gait.
  int finetune_start = 0;        // the step fine-tuning started at; 0 = not a fine-tune
  double finetune_anchor = 100;  // w of the pull w‖a − a₀(s)‖² towards the start policy; 0 = off
};

}  // namespace aprl
