// The fixed queue behind the pairing of samples: first in, first out across the wrap of its storage, a full queue
// refuses without changing, and popping an empty one does nothing.
#include <csb/fixed_queue.h>

#include <gtest/gtest.h>

namespace csb {
namespace {

TEST(FixedQueue, KeepsArrivalOrderAcrossTheWrapOfItsStorage) {
  FixedQueue<int, 3> q;
  EXPECT_TRUE(q.empty());
  int next_in = 0, next_out = 0;
  for (int round = 0; round < 10; ++round) {  // two in, two out: the head walks round the storage
    ASSERT_TRUE(q.push_back(next_in++));
    ASSERT_TRUE(q.push_back(next_in++));
    ASSERT_EQ(q.size(), 2);
    EXPECT_EQ(q.at(1), next_out + 1);
    EXPECT_EQ(q.front(), next_out++);
    q.pop_front();
    EXPECT_EQ(q.front(), next_out++);
    q.pop_front();
  }
  EXPECT_TRUE(q.empty());
}

TEST(FixedQueue, AFullQueueRefusesAndAnEmptyOnePopsNothing) {
  FixedQueue<int, 2> q;
  q.pop_front();
  EXPECT_EQ(q.size(), 0);
  EXPECT_TRUE(q.push_back(7));
  EXPECT_TRUE(q.push_back(8));
  EXPECT_TRUE(q.full());
  EXPECT_FALSE(q.push_back(9));
  EXPECT_EQ(q.size(), 2);
  EXPECT_EQ(q.front(), 7);
  EXPECT_EQ(q.at(1), 8);
}

}  // namespace
}  // namespace csb
