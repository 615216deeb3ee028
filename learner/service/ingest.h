// The learner's ingest bookkeeping, apart from DDS and torch so that it can be tested on its own:
//  * IngestTracker: de-duplication by (actor, episode, segment index) and gap handling. A restarted
//    reward service re-sends the newest segments of every actor; those are duplicates and never
//    train twice. A lost segment (or a learner that joins mid-episode) must not join two pieces of
//    an episode: the segment after a gap starts a fresh piece, a replay-buffer episode of its own
//    (the buffer samples sub-trajectories inside one episode only).
//  * TrainingRewards: the reward the learner trains on, R (the reward service's) or, with a lambda
//    override, R = R_T + lambda * q / l_e * R_S (Eq. 7) from the labelled parts.
//  * EpisodeTotals: the per-episode sums the CSV log reports.
//  * ShareGate: each actor's bounded share of the env steps trained on (docs/reliability.md §6).
//
// Not thread-safe: the ingest thread owns them (the checkpoint reads Save() under the learner's
// ingest lock).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "idl/messages.h"
#include "learner/tdmpc2/replay_buffer.h"

namespace flam::learner {

enum class IngestDecision {
  kContinue,    // extends the episode's open piece
  kStartPiece,  // starts a piece: the episode's first segment, or the first after a gap
  kDuplicate,   // already ingested (or older than everything remembered): drop
};

struct IngestPlan {
  IngestDecision decision = IngestDecision::kDuplicate;
  // The replay-buffer episode this segment goes into: {actor, piece number, episode id}.
  EpisodeKey piece;
  uint64_t piece_first_step = 0;  // the segment's first step within the piece
  // With kStartPiece after a gap: the episode's previous piece, still open in the buffer, which
  // will never be completed and must be abandoned.
  std::optional<EpisodeKey> abandon;
  bool gap = false;  // segments before this one are missing (the episode's start, or between)
};

// Identity of a segment, from its header.
struct SegmentId {
  uint32_t actor = 0;
  uint64_t episode = 0;
  uint32_t segment_index = 0;
  uint64_t first_step = 0;
  uint32_t n_steps = 0;
  bool last = false;
};

class IngestTracker {
 public:
  // Remembers the `finished_per_actor` newest finished episodes of each actor; an unknown episode
  // older than the oldest forgotten one counts as a duplicate.
  explicit IngestTracker(size_t finished_per_actor = 256);

  // What to do with a segment; changes nothing (call Commit once the buffer took it).
  IngestPlan Plan(const SegmentId& id) const;
  // Records a planned segment as ingested at monotonic time `now_s`.
  void Commit(const SegmentId& id, const IngestPlan& plan, double now_s);

  // Open pieces not extended since `now_s - max_idle_s` (their actor went away): forgotten, and
  // returned so that the caller abandons them in the buffer. Their episodes stay known (later
  // segments of them start a fresh piece).
  std::vector<EpisodeKey> ExpireIdle(double now_s, double max_idle_s);

  size_t open_pieces() const;
  // Whether a segment of (actor, episode) was ingested before: false for an episode's first.
  bool Knows(uint32_t actor, uint64_t episode) const;

  // Text form for checkpoints, open pieces included (the replay buffer saves their segments too):
  // after a resume an episode continues in its piece with the segment after the checkpoint. An
  // open piece restored without a continuation expires as any idle piece does.
  std::string Save() const;
  // Replaces the state with a Save()d one. Throws std::runtime_error naming the problem.
  void Load(const std::string& text);

 private:
  struct Episode {
    uint32_t next_segment = 0;
    uint64_t next_step = 0;
    bool finished = false;
    bool piece_open = false;
    uint32_t pieces = 0;  // pieces started (the current one is pieces - 1)
    uint64_t piece_start = 0;
    double last_seen_s = 0;
  };
  struct Actor {
    std::map<uint64_t, Episode> episodes;
    uint64_t floor = 0;  // episodes below this id that are not in `episodes` were finished
    size_t finished = 0;
  };
  void Prune(Actor& actor);

  size_t finished_per_actor_;
  std::map<uint32_t, Actor> actors_;
};

// Bounds each actor's share of the env steps the learner trains on, so that one writer (a buggy or
// hostile member of the run) cannot take the step budget from the others (docs/reliability.md §6).
// An actor may start an episode only while its recent steps are at most `factor` times the mean of
// the other actors' recent steps, plus kSlackSteps; an episode it started is taken whole. Recent:
// steps decayed with time constant kWindowS; the others: actors that sent steps in the last
// kWindowS / 2 (an actor alone, or whose peers all went away, is never held back: a peer that
// stopped keeps >= e^-1/2 of its tally while it counts). factor 0: no bound. Eval segments are not
// trained on and not gated.
class ShareGate {
 public:
  static constexpr double kWindowS = 60;
  static constexpr double kSlackSteps = 1000;  // one episode of the longest task

  explicit ShareGate(double factor) : factor_(factor) {}

  // Whether segment `id` may be ingested at monotonic time `now_s`. `new_episode`: nothing of its
  // episode was ingested yet (IngestTracker::Knows); that is where an actor is held back, and the
  // rest of a refused episode is refused with it.
  bool Admit(const SegmentId& id, bool new_episode, double now_s);
  // Counts `steps` ingested from `actor`.
  void Add(uint32_t actor, uint32_t steps, double now_s);

  // The actor's recent steps, and the mean of the others' (none without peers), as Admit sees
  // them.
  double Recent(uint32_t actor, double now_s) const;
  std::optional<double> MeanOfOthers(uint32_t actor, double now_s) const;

 private:
  static constexpr size_t kMaxRefused = 4096;
  struct Tally {
    double steps = 0;  // decayed to `at_s`
    double at_s = 0;
  };
  static double Decayed(const Tally& t, double now_s);  // the tally's steps decayed to `now_s`
  double factor_;
  std::map<uint32_t, Tally> tallies_;
  std::set<std::pair<uint32_t, uint64_t>> refused_;  // (actor, episode) refused at its start
};

// The reward of every transition: `reward` as labelled, or with `lambda` >= 0,
// R_T + lambda * q / l_e * R_S (Eq. 7) with the segment's q and l_e. Writes s.n_steps() values.
void TrainingRewards(const msg::LabelledSegment& s, double lambda, std::vector<float>& out);

// Sums over one episode as it arrives.
struct EpisodeTotals {
  int64_t steps = 0;
  double reward = 0;            // sum R (what the learner trains on)
  double task_reward = 0;       // sum R_T
  double stab_reward = 0;       // sum R_S (Eq. 5, unscaled)
  uint32_t policy_version = 0;  // of the newest segment
  bool eval = false;
  void Add(const msg::LabelledSegment& s, std::span<const float> rewards);
  // Fraction of the return the stabilizing term contributed: (R - R_T) / R (0 when R is 0).
  double StabShare() const;
};

}  // namespace flam::learner
