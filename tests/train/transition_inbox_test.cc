#include "aprl/train/transition_inbox.h"

#include <gtest/gtest.h>

#include <thread>

namespace aprl {
namespace {

TEST(TransitionInboxTest, DrainsEverythingInOrderAcrossThreads) {
  TransitionInbox inbox;
  constexpr int kCount = 20000;
  std::thread control([&] {
    for (int i = 0; i < kCount; ++i) {
      Transition t;
      t.reward = static_cast<float>(i);
      inbox.Push(std::move(t));
    }
  });
  std::vector<float> received;
  while (static_cast<int>(received.size()) < kCount) {
    for (const Transition& t : inbox.Drain()) received.push_back(t.reward);
  }
  control.join();
  ASSERT_EQ(received.size(), static_cast<size_t>(kCount));
  for (int i = 0; i < kCount; ++i) ASSERT_EQ(received[i], static_cast<float>(i));
  EXPECT_TRUE(inbox.Drain().empty());
}

}  // namespace
}  // namespace aprl
