#include "state_snapshot.h"

#include <algorithm>

namespace csb {
namespace {

void CopyInto(const mjtNum* from, std::vector<mjtNum>* to) { std::copy(from, from + to->size(), to->begin()); }
void CopyOut(const std::vector<mjtNum>& from, mjtNum* to) { std::copy(from.begin(), from.end(), to); }

}  // namespace

StateSnapshot::StateSnapshot(const mjModel* m, int64_t frame_period_us)
    : nq_(m->nq),
      nv_(m->nv),
      na_(m->na),
      nu_(m->nu),
      nbody6_(6 * m->nbody),
      frame_period_us_(frame_period_us),
      qpos_(nq_),
      qvel_(nv_),
      act_(na_),
      ctrl_(nu_),
      qacc_warmstart_(nv_),
      xfrc_applied_(nbody6_) {}

bool StateSnapshot::Offer(const mjData* d, int64_t now_us) {
  if (last_copy_us_ >= 0 && now_us - last_copy_us_ < frame_period_us_) return false;
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) {
    ++skipped_busy_;  // read under the lock by the viewer when it next takes a copy: never contended for long
    return false;
  }
  last_copy_us_ = now_us;
  time_ = d->time;
  CopyInto(d->qpos, &qpos_);
  CopyInto(d->qvel, &qvel_);
  CopyInto(d->act, &act_);
  CopyInto(d->ctrl, &ctrl_);
  CopyInto(d->qacc_warmstart, &qacc_warmstart_);  // the same constraint solve as the loop's: the same contact forces
  CopyInto(d->xfrc_applied, &xfrc_applied_);      // a push on the pelvis is drawn as an arrow
  ++version_;
  return true;
}

bool StateSnapshot::TakeNewer(mjData* d, int64_t* version) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (version_ == *version) return false;
  d->time = time_;
  CopyOut(qpos_, d->qpos);
  CopyOut(qvel_, d->qvel);
  CopyOut(act_, d->act);
  CopyOut(ctrl_, d->ctrl);
  CopyOut(qacc_warmstart_, d->qacc_warmstart);
  CopyOut(xfrc_applied_, d->xfrc_applied);
  *version = version_;
  return true;
}

int64_t StateSnapshot::offers_taken() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return version_;
}

int64_t StateSnapshot::offers_skipped_busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return skipped_busy_;
}

}  // namespace csb
