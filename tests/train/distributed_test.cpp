#include "train/distributed.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <functional>
#include <thread>

#include "util/error.h"

namespace pcmdm {
namespace {

DistributedOptions two_ranks(int rank, int port) {
  DistributedOptions o;
  o.rank = rank;
  o.world_size = 2;
  o.master_port = port;
  o.timeout_seconds = 20;
  return o;
}

// Runs `body(group)` as ranks 0 and 1 of one group, in two threads of this process.
void with_two_ranks(const std::function<void(DataParallelGroup&)>& body) {
  const int port = free_loopback_port();
  std::exception_ptr errors[2];
  std::thread ranks[2];
  for (int r = 0; r < 2; ++r)
    ranks[r] = std::thread([&, r] {
      try {
        auto group = DataParallelGroup::connect(two_ranks(r, port), torch::kCPU);
        body(*group);
        group->barrier();
      } catch (...) {
        errors[r] = std::current_exception();
      }
    });
  for (auto& t : ranks) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

TEST(Distributed, OptionsRefuseImpossibleRanksPortsAndTimeouts) {
  DistributedOptions o;
  o.validate("test");  // one process
  auto refused = [](DistributedOptions bad, const std::string& words) {
    try {
      bad.validate("flags");
      FAIL() << "accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  DistributedOptions bad = o;
  bad.world_size = 2;
  bad.rank = 2;
  refused(bad, "rank 2 is outside 0..1");
  bad = o;
  bad.world_size = 0;
  refused(bad, "at least 1");
  bad = o;
  bad.master_port = 70000;
  refused(bad, "outside 1..65535");
  bad = o;
  bad.timeout_seconds = 0;
  refused(bad, "timeout");
  EXPECT_THROW(parse_collective_backend("mpi", "--dist-backend"), Error);
}

TEST(Distributed, EnvironmentGivesRankWorldAndAddress) {
  setenv("RANK", "1", 1);
  setenv("WORLD_SIZE", "3", 1);
  setenv("MASTER_ADDR", "10.0.0.7", 1);
  setenv("MASTER_PORT", "1234", 1);
  const DistributedOptions o = apply_distributed_environment({});
  EXPECT_EQ(o.rank, 1);
  EXPECT_EQ(o.world_size, 3);
  EXPECT_EQ(o.master_addr, "10.0.0.7");
  EXPECT_EQ(o.master_port, 1234);
  setenv("WORLD_SIZE", "two", 1);
  EXPECT_THROW(apply_distributed_environment({}), Error);
  for (const char* v : {"RANK", "WORLD_SIZE", "MASTER_ADDR", "MASTER_PORT"}) unsetenv(v);
}

TEST(Distributed, GradientsAreAveragedAndMissingOnesStayMissing) {
  with_two_ranks([](DataParallelGroup& g) {
    const float r = float(g.rank());
    torch::Tensor a = torch::zeros({3}, torch::requires_grad());
    torch::Tensor unused = torch::zeros({2}, torch::requires_grad());   // no gradient anywhere
    torch::Tensor half = torch::zeros({2, 2}, torch::requires_grad());  // a gradient on rank 1 only
    a.mutable_grad() = torch::tensor({1.f, 2.f, 3.f}) * (r + 1);
    if (g.rank() == 1) half.mutable_grad() = torch::full({2, 2}, 4.f);
    // A tiny bucket size: every parameter in its own bucket, as for a large model.
    g.average_gradients({a, unused, half}, 8);
    EXPECT_TRUE(a.grad().allclose(torch::tensor({1.5f, 3.f, 4.5f})));
    EXPECT_FALSE(unused.grad().defined());
    ASSERT_TRUE(half.grad().defined());
    EXPECT_TRUE(half.grad().allclose(torch::full({2, 2}, 2.f)));
    EXPECT_EQ(g.sum({r, 1.0}), (std::vector<double>{1.0, 2.0}));
  });
}

TEST(Distributed, RankZeroStateReachesEveryRank) {
  with_two_ranks([](DataParallelGroup& g) {
    std::vector<torch::Tensor> t{torch::full({4}, float(g.rank() + 7)), torch::tensor({int64_t(g.rank())})};
    g.broadcast_from_root(t);
    EXPECT_TRUE(t[0].equal(torch::full({4}, 7.f)));
    EXPECT_EQ(t[1].item<int64_t>(), 0);
    EXPECT_EQ(g.share_from_root("word", g.is_root() ? "from rank 0" : ""), "from rank 0");
  });
}

TEST(Distributed, AMissingRankIsAClearErrorNotAHang) {
  DistributedOptions o = two_ranks(0, free_loopback_port());
  o.timeout_seconds = 1;
  try {
    DataParallelGroup::connect(o, torch::kCPU);
    FAIL() << "joined a group of 2 alone";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("rendezvous: only 1 of 2 ranks joined within 1 s"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pcmdm
