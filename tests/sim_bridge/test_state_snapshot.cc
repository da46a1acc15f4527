// The loop-to-viewer hand-over: at most one copy per frame period, the newest state arrives whole, the viewer
// recomputes the same contacts from it.
#include "state_snapshot.h"

#include <string>

#include <gtest/gtest.h>

#include "csb/cassie_board_sim/cassie_board_sim.h"

namespace csb {
namespace {

constexpr int64_t kPeriodUs = 16667;

class StateSnapshotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    sim_ = CassieBoardSim::Load(std::string(CSB_MODEL_DIR) + "/scene_flat.xml", &error);
    ASSERT_TRUE(sim_) << error;
    ASSERT_TRUE(sim_->ResetToStandingPose(&error)) << error;
    viewer_data_ = MakeMjData(sim_->model());
  }
  std::unique_ptr<CassieBoardSim> sim_;
  MjDataPtr viewer_data_;
};

TEST_F(StateSnapshotTest, CopiesAtMostOncePerFramePeriod) {
  StateSnapshot snapshot(sim_->model(), kPeriodUs);
  int copies = 0;
  // 100 ms of steps at 2 kHz wall time: 6 frame periods, so 6 or 7 copies, not 200.
  for (int64_t t_us = 0; t_us < 100000; t_us += 500) {
    sim_->Step();
    copies += snapshot.Offer(sim_->data(), t_us);
  }
  EXPECT_GE(copies, 6);
  EXPECT_LE(copies, 7);
  EXPECT_EQ(snapshot.offers_taken(), copies);
}

TEST_F(StateSnapshotTest, TheViewerGetsTheNewestStateAndTheSameContacts) {
  StateSnapshot snapshot(sim_->model(), kPeriodUs);
  int64_t version = 0;
  EXPECT_FALSE(snapshot.TakeNewer(viewer_data_.get(), &version));  // nothing offered yet
  for (int i = 0; i < 40; ++i) sim_->Step();
  ASSERT_TRUE(snapshot.Offer(sim_->data(), 0));
  for (int i = 0; i < 3; ++i) sim_->Step();
  EXPECT_FALSE(snapshot.Offer(sim_->data(), 1000));  // within the frame period: the first copy stays
  ASSERT_TRUE(snapshot.TakeNewer(viewer_data_.get(), &version));
  EXPECT_FALSE(snapshot.TakeNewer(viewer_data_.get(), &version));  // nothing newer since
  ASSERT_TRUE(snapshot.Offer(sim_->data(), kPeriodUs));
  ASSERT_TRUE(snapshot.TakeNewer(viewer_data_.get(), &version));

  const mjModel* m = sim_->model();
  const mjData* d = sim_->data();
  EXPECT_EQ(viewer_data_->time, d->time);
  for (int i = 0; i < m->nq; ++i) ASSERT_EQ(viewer_data_->qpos[i], d->qpos[i]) << i;
  for (int i = 0; i < m->nv; ++i) ASSERT_EQ(viewer_data_->qvel[i], d->qvel[i]) << i;
  // The drawing recomputes the contacts from the copy: Cassie's feet on the pads, the wheels on the ground.
  mj_forward(m, viewer_data_.get());
  ASSERT_GT(d->ncon, 4);
  EXPECT_EQ(viewer_data_->ncon, d->ncon);
  double loop_normal = 0, viewer_normal = 0;
  for (int c = 0; c < d->ncon; ++c) {
    mjtNum f[6];
    mj_contactForce(m, d, c, f);
    loop_normal += f[0];
  }
  for (int c = 0; c < viewer_data_->ncon; ++c) {
    mjtNum f[6];
    mj_contactForce(m, viewer_data_.get(), c, f);
    viewer_normal += f[0];
  }
  EXPECT_GT(loop_normal, 50.0);  // the feet and wheels carry load (measured 122 N after 43 unactuated steps)
  EXPECT_NEAR(viewer_normal, loop_normal, 0.05 * loop_normal);
}

}  // namespace
}  // namespace csb
