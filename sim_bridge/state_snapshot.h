// The hand-over of the simulation state from the 2 kHz loop to a viewer thread. The loop offers its state after a
// step; at most one copy per frame period of wall time is taken, into buffers allocated at construction, and only
// when the viewer is not reading at that moment (try_lock): the loop never waits and never allocates. The viewer
// takes the newest copy into its own mjData and recomputes everything it draws from it (mj_forward).
#pragma once

#include <cstdint>
#include <mutex>
#include <vector>

#include <mujoco/mujoco.h>

namespace csb {

class StateSnapshot {
 public:
  // Sizes the buffers for model m; frame_period_us is the least wall time between two copies (16667: 60 Hz).
  StateSnapshot(const mjModel* m, int64_t frame_period_us);

  // Called by the loop after a step: copies d when a frame period has passed since the last copy and the reader
  // does not hold the lock. True when it copied.
  bool Offer(const mjData* d, int64_t now_us);

  // Called by the viewer: when a copy newer than *version exists, writes it into d (a data of the same model) and
  // updates *version. True when d changed.
  bool TakeNewer(mjData* d, int64_t* version);

  int64_t offers_taken() const;   // copies made, for the viewer's summary
  int64_t offers_skipped_busy() const;  // copies skipped because the viewer held the lock

 private:
  int nq_ = 0, nv_ = 0, na_ = 0, nu_ = 0, nbody6_ = 0;
  int64_t frame_period_us_ = 0;
  int64_t last_copy_us_ = -1;  // only the loop thread touches it

  mutable std::mutex mutex_;  // guards everything below
  int64_t version_ = 0;
  int64_t skipped_busy_ = 0;
  double time_ = 0.0;
  std::vector<mjtNum> qpos_, qvel_, act_, ctrl_, qacc_warmstart_, xfrc_applied_;
};

}  // namespace csb
