#include "learner/service/ingest.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/flam_reward.h"

namespace flam::learner {
namespace {

constexpr const char* kMagic = "flam-ingest-tracker";
// 1: open pieces saved as closed; 2: open pieces kept (the replay buffer saves them too).
constexpr int kVersion = 2;

}  // namespace

IngestTracker::IngestTracker(size_t finished_per_actor)
    : finished_per_actor_(finished_per_actor == 0 ? 1 : finished_per_actor) {}

IngestPlan IngestTracker::Plan(const SegmentId& id) const {
  IngestPlan plan;
  auto start_piece = [&](uint32_t piece_number, bool gap) {
    plan.decision = IngestDecision::kStartPiece;
    plan.piece = {id.actor, piece_number, id.episode};
    plan.piece_first_step = 0;
    plan.gap = gap;
  };
  const auto actor = actors_.find(id.actor);
  if (actor == actors_.end()) {
    start_piece(0, id.segment_index != 0 || id.first_step != 0);
    return plan;
  }
  const auto ep = actor->second.episodes.find(id.episode);
  if (ep == actor->second.episodes.end()) {
    if (id.episode < actor->second.floor) return plan;  // finished and forgotten: a re-send
    start_piece(0, id.segment_index != 0 || id.first_step != 0);
    return plan;
  }
  const Episode& e = ep->second;
  if (e.finished || id.segment_index < e.next_segment || id.first_step < e.next_step) return plan;
  if (id.segment_index == e.next_segment && id.first_step == e.next_step && e.piece_open) {
    plan.decision = IngestDecision::kContinue;
    plan.piece = {id.actor, e.pieces - 1, id.episode};
    plan.piece_first_step = id.first_step - e.piece_start;
    return plan;
  }
  // A gap inside the episode, or its open piece was lost (resume, expiry): a fresh piece.
  start_piece(e.pieces, true);
  if (e.piece_open) plan.abandon = EpisodeKey{id.actor, e.pieces - 1, id.episode};
  return plan;
}

void IngestTracker::Commit(const SegmentId& id, const IngestPlan& plan, double now_s) {
  if (plan.decision == IngestDecision::kDuplicate) return;
  Actor& actor = actors_[id.actor];
  Episode& e = actor.episodes[id.episode];
  if (plan.decision == IngestDecision::kStartPiece) {
    e.pieces = static_cast<uint32_t>(plan.piece.env) + 1;
    e.piece_start = id.first_step;
  }
  e.next_segment = id.segment_index + 1;
  e.next_step = id.first_step + id.n_steps;
  e.piece_open = !id.last;
  e.last_seen_s = now_s;
  if (id.last) {
    e.finished = true;
    ++actor.finished;
    Prune(actor);
  }
}

void IngestTracker::Prune(Actor& actor) {
  while (actor.finished > finished_per_actor_) {
    for (auto it = actor.episodes.begin(); it != actor.episodes.end(); ++it) {
      if (!it->second.finished) continue;
      actor.floor = std::max(actor.floor, it->first + 1);
      actor.episodes.erase(it);
      --actor.finished;
      break;
    }
  }
}

std::vector<EpisodeKey> IngestTracker::ExpireIdle(double now_s, double max_idle_s) {
  std::vector<EpisodeKey> expired;
  for (auto& [actor_id, actor] : actors_) {
    for (auto& [episode_id, e] : actor.episodes) {
      if (e.piece_open && now_s - e.last_seen_s > max_idle_s) {
        expired.push_back({actor_id, e.pieces - 1, episode_id});
        e.piece_open = false;
      }
    }
  }
  return expired;
}

size_t IngestTracker::open_pieces() const {
  size_t n = 0;
  for (const auto& [actor_id, actor] : actors_) {
    for (const auto& [episode_id, e] : actor.episodes) n += e.piece_open ? 1 : 0;
  }
  return n;
}

bool IngestTracker::Knows(uint32_t actor, uint64_t episode) const {
  const auto it = actors_.find(actor);
  return it != actors_.end() &&
         (episode < it->second.floor || it->second.episodes.count(episode) > 0);
}

std::string IngestTracker::Save() const {
  std::ostringstream os;
  os << kMagic << ' ' << kVersion << ' ' << actors_.size() << '\n';
  for (const auto& [actor_id, actor] : actors_) {
    os << "actor " << actor_id << ' ' << actor.floor << ' ' << actor.episodes.size() << '\n';
    for (const auto& [episode_id, e] : actor.episodes) {
      os << "episode " << episode_id << ' ' << e.next_segment << ' ' << e.next_step << ' '
         << (e.finished ? 1 : 0) << ' ' << e.pieces << ' ' << (e.piece_open ? 1 : 0) << ' '
         << e.piece_start << '\n';
    }
  }
  return os.str();
}

void IngestTracker::Load(const std::string& text) {
  std::istringstream is(text);
  auto fail = [](const std::string& what) {
    throw std::runtime_error("ingest state in the checkpoint is malformed: " + what);
  };
  std::string magic;
  int version = 0;
  size_t n_actors = 0;
  if (!(is >> magic >> version >> n_actors) || magic != kMagic) fail("no header");
  if (version < 1 || version > kVersion) fail("version " + std::to_string(version));
  std::map<uint32_t, Actor> actors;
  for (size_t i = 0; i < n_actors; ++i) {
    std::string tag;
    uint32_t actor_id = 0;
    size_t n_episodes = 0;
    Actor actor;
    if (!(is >> tag >> actor_id >> actor.floor >> n_episodes) || tag != "actor") {
      fail("actor record " + std::to_string(i));
    }
    for (size_t j = 0; j < n_episodes; ++j) {
      uint64_t episode_id = 0;
      int finished = 0;
      Episode e;
      if (!(is >> tag >> episode_id >> e.next_segment >> e.next_step >> finished >> e.pieces) ||
          tag != "episode") {
        fail("episode record " + std::to_string(j) + " of actor " + std::to_string(actor_id));
      }
      if (version >= 2) {
        int open = 0;
        if (!(is >> open >> e.piece_start)) {
          fail("episode record " + std::to_string(j) + " of actor " + std::to_string(actor_id));
        }
        e.piece_open = open != 0 && e.pieces > 0;
      }
      e.finished = finished != 0;
      actor.finished += e.finished ? 1 : 0;
      actor.episodes[episode_id] = e;
    }
    actors[actor_id] = std::move(actor);
  }
  actors_ = std::move(actors);
}

bool ShareGate::Admit(const SegmentId& id, bool new_episode, double now_s) {
  const std::pair<uint32_t, uint64_t> key{id.actor, id.episode};
  if (const auto it = refused_.find(key); it != refused_.end()) {
    if (id.last) refused_.erase(it);
    return false;
  }
  if (!new_episode || factor_ <= 0) return true;
  const std::optional<double> others = MeanOfOthers(id.actor, now_s);
  if (!others || Recent(id.actor, now_s) <= factor_ * *others + kSlackSteps) return true;
  if (!id.last) refused_.insert(key);
  // An actor that never finishes its refused episodes must not grow the set without bound.
  while (refused_.size() > kMaxRefused) refused_.erase(refused_.begin());
  return false;
}

void ShareGate::Add(uint32_t actor, uint32_t steps, double now_s) {
  Tally& t = tallies_[actor];
  t.steps = Decayed(t, now_s) + steps;
  t.at_s = now_s;
  if (tallies_.size() > 1024) {  // forget actors gone for 10 windows
    std::erase_if(tallies_, [&](const auto& kv) { return now_s - kv.second.at_s > 10 * kWindowS; });
  }
}

double ShareGate::Decayed(const Tally& t, double now_s) {
  return t.steps * std::exp(-(now_s - t.at_s) / kWindowS);
}

double ShareGate::Recent(uint32_t actor, double now_s) const {
  const auto it = tallies_.find(actor);
  return it == tallies_.end() ? 0 : Decayed(it->second, now_s);
}

std::optional<double> ShareGate::MeanOfOthers(uint32_t actor, double now_s) const {
  double sum = 0;
  int n = 0;
  for (const auto& [other, t] : tallies_) {
    if (other == actor || now_s - t.at_s > kWindowS / 2) continue;
    sum += Decayed(t, now_s);
    ++n;
  }
  if (n == 0) return std::nullopt;
  return sum / n;
}

void TrainingRewards(const msg::LabelledSegment& s, double lambda, std::vector<float>& out) {
  const size_t n = s.n_steps();
  out.resize(n);
  if (lambda < 0) {
    for (size_t t = 0; t < n; ++t) out[t] = s.reward()[t];
    return;
  }
  for (size_t t = 0; t < n; ++t) {
    out[t] = static_cast<float>(common::FlamReward(s.task_reward()[t], s.stab_reward()[t], lambda,
                                                   s.expected_return(), s.max_episode_length()));
  }
}

void EpisodeTotals::Add(const msg::LabelledSegment& s, std::span<const float> rewards) {
  steps += s.n_steps();
  for (float r : rewards) reward += r;
  for (float r : s.task_reward()) task_reward += r;
  for (float r : s.stab_reward()) stab_reward += r;
  policy_version = s.header().policy_version();
  eval = s.eval();
}

double EpisodeTotals::StabShare() const {
  return reward == 0 ? 0.0 : (reward - task_reward) / reward;
}

}  // namespace flam::learner
