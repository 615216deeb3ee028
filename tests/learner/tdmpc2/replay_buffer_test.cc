#include "learner/tdmpc2/replay_buffer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "common/checksum.h"

namespace flam::learner {
namespace {

using ::testing::HasSubstr;

constexpr int kObs = 2;
constexpr int kAct = 1;
constexpr int kH = 3;

// An episode whose obs row t is (episode, t), action t is 1000*episode + t, reward t is t/10.
struct Episode {
  std::vector<float> obs, action, reward;
};
Episode MakeEpisode(int id, int steps) {
  Episode e;
  for (int t = 0; t <= steps; ++t) {
    e.obs.push_back(static_cast<float>(id));
    e.obs.push_back(static_cast<float>(t));
  }
  for (int t = 0; t < steps; ++t) {
    e.action.push_back(1000.0f * id + t);
    e.reward.push_back(t / 10.0f);
  }
  return e;
}

AppendStatus Add(ReplayBuffer& b, int id, int steps, bool terminated = false) {
  const Episode e = MakeEpisode(id, steps);
  return b.AddEpisode({0, 0, static_cast<uint64_t>(id)}, e.obs, e.action, e.reward, terminated,
                      !terminated);
}

// Transitions [first, first + n) of `e` as a segment of episode `key`.
Segment Piece(const Episode& e, EpisodeKey key, uint64_t first, int n) {
  Segment s;
  s.key = key;
  s.first_step = first;
  s.obs = std::span<const float>(e.obs).subspan(first * kObs, (n + 1) * kObs);
  s.action = std::span<const float>(e.action).subspan(first * kAct, n * kAct);
  s.reward = std::span<const float>(e.reward).subspan(first, n);
  return s;
}

std::filesystem::path TempPath(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         (name + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".bin");
}

TEST(ReplayBufferTest, SubTrajectoriesStayInsideOneEpisodeAndAlignActions) {
  ReplayBuffer b(kObs, kAct, 1000, kH);
  ASSERT_EQ(Add(b, 1, 5), AppendStatus::kCommitted);
  ASSERT_EQ(Add(b, 2, 9, /*terminated=*/true), AppendStatus::kCommitted);
  std::mt19937_64 rng(7);
  Batch batch;
  ASSERT_TRUE(b.Sample(64, rng, batch));
  for (int i = 0; i < 64; ++i) {
    const float ep = batch.obs[(0 * 64 + i) * kObs];
    const float t0 = batch.obs[(0 * 64 + i) * kObs + 1];
    for (int t = 0; t <= kH; ++t) {
      EXPECT_EQ(batch.obs[(t * 64 + i) * kObs], ep);
      EXPECT_EQ(batch.obs[(t * 64 + i) * kObs + 1], t0 + t);
    }
    for (int t = 0; t < kH; ++t) {
      // action[t] is the action taken at obs[t] (reference: action[1:] of the slice).
      EXPECT_EQ(batch.action[t * 64 + i], 1000.0f * ep + t0 + t);
      EXPECT_FLOAT_EQ(batch.reward[t * 64 + i], (t0 + t) / 10.0f);
      // Only the last transition of the terminated episode 2 (t = 8) carries the flag.
      EXPECT_EQ(batch.terminated[t * 64 + i], (ep == 2 && t0 + t == 8) ? 1.0f : 0.0f);
    }
  }
}

TEST(ReplayBufferTest, StartsAreUniformOverTransitionsNotOverEpisodes) {
  ReplayBuffer b(kObs, kAct, 1000, kH);
  Add(b, 1, 4);    // 4 - 3 + 1 = 2 valid starts
  Add(b, 2, 100);  // 98 valid starts
  EXPECT_EQ(b.Stats().valid_starts, 100);
  std::mt19937_64 rng(11);
  Batch batch;
  int from_short = 0;
  const int draws = 200;
  const int rounds = 100;
  for (int r = 0; r < rounds; ++r) {
    ASSERT_TRUE(b.Sample(draws, rng, batch));
    for (int i = 0; i < draws; ++i) from_short += batch.obs[i * kObs] == 1.0f;
  }
  // Expected 2% = 400 of 20000 (sd 20); the reference's uniform-over-episodes would give 50%.
  EXPECT_NEAR(from_short, 400, 80);
}

TEST(ReplayBufferTest, FullBufferEvictsWholeOldestEpisodesFirst) {
  ReplayBuffer b(kObs, kAct, 25, kH);
  Add(b, 1, 10);  // 11 entries each
  Add(b, 2, 10);
  Add(b, 3, 10);
  const ReplayStats s = b.Stats();
  EXPECT_EQ(s.episodes, 2);
  EXPECT_EQ(s.evicted_episodes, 1);
  EXPECT_EQ(s.transitions, 20);
  std::mt19937_64 rng(3);
  Batch batch;
  ASSERT_TRUE(b.Sample(200, rng, batch));
  for (int i = 0; i < 200; ++i) EXPECT_NE(batch.obs[i * kObs], 1.0f);
}

TEST(ReplayBufferTest, SegmentsAppendedPieceByPieceEqualTheWholeEpisode) {
  ReplayBuffer whole(kObs, kAct, 1000, kH);
  ReplayBuffer pieces(kObs, kAct, 1000, kH);
  const Episode e = MakeEpisode(4, 340);
  whole.AddEpisode({1, 2, 3}, e.obs, e.action, e.reward, false, true);
  // Segments of 145, 145 and 50 steps; each obs block repeats the previous block's last row.
  uint64_t first = 0;
  for (int n : {145, 145, 50}) {
    Segment s = Piece(e, {1, 2, 3}, first, n);
    s.last = first + n == 340;
    s.truncated = s.last;
    EXPECT_EQ(pieces.Append(s), s.last ? AppendStatus::kCommitted : AppendStatus::kAppended);
    if (!s.last) {
      EXPECT_EQ(pieces.Stats().open_episodes, 1);
    }
    first += n;
  }
  EXPECT_EQ(pieces.Stats().open_episodes, 0);
  std::mt19937_64 r1(5), r2(5);
  Batch b1, b2;
  ASSERT_TRUE(whole.Sample(128, r1, b1));
  ASSERT_TRUE(pieces.Sample(128, r2, b2));
  EXPECT_EQ(b1.obs, b2.obs);
  EXPECT_EQ(b1.action, b2.action);
  EXPECT_EQ(b1.reward, b2.reward);
}

TEST(ReplayBufferTest, BadSegmentsAreRejectedCountedAndChangeNothing) {
  ReplayBuffer b(kObs, kAct, 100, kH);
  const Episode e = MakeEpisode(1, 20);
  auto segment = [&](uint64_t first, int n) { return Piece(e, {0, 0, 1}, first, n); };
  ASSERT_EQ(b.Append(segment(0, 5)), AppendStatus::kAppended);
  EXPECT_EQ(b.Append(segment(0, 5)), AppendStatus::kDuplicate);
  EXPECT_EQ(b.Append(segment(7, 3)), AppendStatus::kGap);
  Segment wrong_row = segment(5, 3);
  wrong_row.obs = std::span<const float>(e.obs).subspan(6 * kObs, 4 * kObs);
  EXPECT_EQ(b.Append(wrong_row), AppendStatus::kObsMismatch);
  Segment short_obs = segment(5, 3);
  short_obs.obs = short_obs.obs.first(3 * kObs);
  EXPECT_EQ(b.Append(short_obs), AppendStatus::kBadSize);
  std::vector<float> nan_reward = {0.0f, std::nanf(""), 0.0f};
  Segment with_nan = segment(5, 3);
  with_nan.reward = nan_reward;
  EXPECT_EQ(b.Append(with_nan), AppendStatus::kNonFinite);
  EXPECT_EQ(b.Append(segment(5, 15)), AppendStatus::kAppended);  // the real continuation still fits

  const Episode big = MakeEpisode(2, 150);
  EXPECT_EQ(b.AddEpisode({0, 0, 2}, big.obs, big.action, big.reward, false, true),
            AppendStatus::kTooLong);
  const ReplayStats s = b.Stats();
  EXPECT_EQ(s.rejected.at("duplicate"), 1);
  EXPECT_EQ(s.rejected.at("gap"), 1);
  EXPECT_EQ(s.rejected.at("obs_mismatch"), 1);
  EXPECT_EQ(s.rejected.at("bad_size"), 1);
  EXPECT_EQ(s.rejected.at("non_finite"), 1);
  EXPECT_EQ(s.rejected.at("too_long"), 1);
  EXPECT_EQ(s.episodes, 0);
  EXPECT_EQ(s.open_episodes, 1);
}

TEST(ReplayBufferTest, NothingIsSampledUntilAnEpisodeHasHorizonPlusOneEntries) {
  ReplayBuffer b(kObs, kAct, 100, kH);
  std::mt19937_64 rng(1);
  Batch batch;
  EXPECT_FALSE(b.Sample(4, rng, batch));
  Add(b, 1, 2);  // 3 entries < H + 1
  EXPECT_FALSE(b.Sample(4, rng, batch));
  Add(b, 2, 3);
  EXPECT_TRUE(b.Sample(4, rng, batch));
}

TEST(ReplayBufferTest, ManyThreadsCanAppendAtOnce) {
  ReplayBuffer b(kObs, kAct, 100000, kH);
  constexpr int kThreads = 4;
  constexpr int kEpisodes = 50;
  std::vector<std::thread> threads;
  threads.reserve(kThreads);
  for (int w = 0; w < kThreads; ++w) {
    threads.emplace_back([&b, w] {
      for (int i = 0; i < kEpisodes; ++i) {
        const Episode e = MakeEpisode(i, 30);
        for (uint64_t first = 0; first < 30; first += 10) {
          Segment s = Piece(e, {static_cast<uint64_t>(w), 0, static_cast<uint64_t>(i)}, first, 10);
          s.last = first == 20;
          b.Append(s);
        }
      }
    });
  }
  for (auto& t : threads) t.join();
  const ReplayStats s = b.Stats();
  EXPECT_EQ(s.episodes, kThreads * kEpisodes);
  EXPECT_EQ(s.transitions, kThreads * kEpisodes * 30);
  EXPECT_TRUE(s.rejected.empty());
}

TEST(ReplayBufferTest, SaveAndLoadRoundTripSamplesIdentically) {
  const auto path = TempPath("flam_replay_roundtrip");
  ReplayBuffer a(kObs, kAct, 40, kH);
  Add(a, 1, 15);  // 16 entries each: the third evicts the first
  Add(a, 2, 15);
  Add(a, 3, 15, true);
  a.Save(path);
  ReplayBuffer b(kObs, kAct, 40, kH);
  Add(b, 9, 5);
  b.Load(path);
  EXPECT_EQ(b.Stats().episodes, 2);
  std::mt19937_64 r1(9), r2(9);
  Batch x, y;
  ASSERT_TRUE(a.Sample(64, r1, x));
  ASSERT_TRUE(b.Sample(64, r2, y));
  EXPECT_EQ(x.obs, y.obs);
  EXPECT_EQ(x.terminated, y.terminated);
  std::filesystem::remove(path);
}

TEST(ReplayBufferTest, AnOpenEpisodeIsSavedAndContinuesAfterTheLoad) {
  // Saved with 2 of its 3 segments, loaded, completed: the same as the whole episode.
  const auto path = TempPath("flam_replay_open");
  const Episode e = MakeEpisode(4, 340);
  ReplayBuffer a(kObs, kAct, 1000, kH);
  ASSERT_EQ(a.Append(Piece(e, {1, 2, 3}, 0, 145)), AppendStatus::kAppended);
  ASSERT_EQ(a.Append(Piece(e, {1, 2, 3}, 145, 145)), AppendStatus::kAppended);
  a.Save(path);
  ReplayBuffer b(kObs, kAct, 1000, kH);
  b.Load(path);
  EXPECT_EQ(b.Stats().open_episodes, 1);
  EXPECT_EQ(b.Stats().episodes, 0);
  Segment last = Piece(e, {1, 2, 3}, 290, 50);
  last.last = true;
  last.truncated = true;
  EXPECT_EQ(b.Append(Piece(e, {1, 2, 3}, 145, 145)), AppendStatus::kDuplicate);
  ASSERT_EQ(b.Append(last), AppendStatus::kCommitted);
  ReplayBuffer whole(kObs, kAct, 1000, kH);
  whole.AddEpisode({1, 2, 3}, e.obs, e.action, e.reward, false, true);
  std::mt19937_64 r1(5), r2(5);
  Batch x, y;
  ASSERT_TRUE(whole.Sample(128, r1, x));
  ASSERT_TRUE(b.Sample(128, r2, y));
  EXPECT_EQ(x.obs, y.obs);
  EXPECT_EQ(x.action, y.action);
  EXPECT_EQ(x.reward, y.reward);
  std::filesystem::remove(path);
}

TEST(ReplayBufferTest, CorruptTruncatedForeignOrMismatchedFilesAreClearErrors) {
  const auto path = TempPath("flam_replay_bad");
  ReplayBuffer a(kObs, kAct, 100, kH);
  Add(a, 1, 12);
  a.Save(path);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  auto write = [&](const std::string& content) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << content;
  };
  ReplayBuffer b(kObs, kAct, 100, kH);
  Add(b, 7, 6);
  auto expect_unchanged_after = [&](const char* why) {
    EXPECT_THAT([&] { b.Load(path); },
                ::testing::ThrowsMessage<std::runtime_error>(HasSubstr(why)));
    EXPECT_EQ(b.Stats().transitions, 6);
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x5A;
  write(flipped);
  expect_unchanged_after("checksum");
  write(bytes.substr(0, bytes.size() - 20));
  expect_unchanged_after("truncated");
  write("this is not a replay buffer, just some text of enough length to read a header");
  expect_unchanged_after("not a FLAM replay buffer");
  write(bytes);
  ReplayBuffer other_dims(kObs + 1, kAct, 100, kH);
  EXPECT_THAT([&] { other_dims.Load(path); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("obs_dim")));
  std::filesystem::remove(path);
  expect_unchanged_after("cannot open");
}

// Found by tests/fuzz/replay_fuzzer: an open episode of INT64_MAX steps overflowed the length
// check (undefined behaviour) instead of failing it, in a file whose checksum is right.
TEST(ReplayBufferTest, AForgedOpenEpisodeLengthIsAClearError) {
  const auto path = TempPath("flam_replay_forged");
  const Episode e = MakeEpisode(4, 20);
  ReplayBuffer a(kObs, kAct, 100, kH);
  ASSERT_EQ(a.Append(Piece(e, {1, 2, 3}, 0, 10)), AppendStatus::kAppended);
  a.Save(path);
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  // magic 8, version/obs/action/horizon 4 each, episodes 8 (= 0), open episodes 8, key 3 x 8.
  constexpr size_t kStepsAt = 8 + 4 * 4 + 8 + 8 + 3 * 8;
  int64_t steps = 0;
  std::memcpy(&steps, bytes.data() + kStepsAt, sizeof steps);
  ASSERT_EQ(steps, 10) << "the file layout changed; update kStepsAt";
  steps = INT64_MAX;
  std::memcpy(bytes.data() + kStepsAt, &steps, sizeof steps);
  const uint64_t sum = common::Fnv1a64Of(bytes.data(), bytes.size() - 8);
  std::memcpy(bytes.data() + bytes.size() - 8, &sum, sizeof sum);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  ReplayBuffer b(kObs, kAct, 100, kH);
  EXPECT_THAT([&] { b.Load(path); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("bad length")));
  EXPECT_EQ(b.Stats().open_episodes, 0);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace flam::learner
