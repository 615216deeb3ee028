// Writes the seed corpus of every fuzzer into DIR/<fuzzer>/ (the committed tests/fuzz/corpus/ was
// made with it): valid inputs of each format, from the project's own writers, so that the fuzzers
// start past the magic numbers and checksums.
//   make_seeds DIR
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "learner/service/checkpoint_store.h"
#include "learner/tdmpc2/replay_buffer.h"
#include "reward_service/prior/model_file.h"
#include "tests/transport/test_samples.h"

namespace {

namespace fs = std::filesystem;
using namespace flam;

void Write(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

template <class T>
std::string Wire(char type, const T& sample) {
  const std::vector<char> cdr = transport::testing::SerializeCdr(sample);
  return std::string(1, type) + std::string(cdr.begin(), cdr.end());
}

constexpr const char* kBvh = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT LeftUpLeg
  {
    OFFSET 1 0 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 -4 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.0333333
0 90 0 0 0 0 10 0 0
0 91 0 5 0 0 20 0 0
)";

constexpr const char* kAsf = R"(:version 1.10
:name fuzz
:units
  mass 1.0
  length 0.45
  angle deg
:documentation
:root
   order TX TY TZ RX RY RZ
   axis XYZ
   position 0 0 0
   orientation 0 0 0
:bonedata
  begin
     id 1
     name lfemur
     direction 0 -1 0
     length 7
     axis 0 0 20  XYZ
    dof rx ry rz
    limits (-160.0 20.0)
           (-70.0 70.0)
           (-60.0 70.0)
  end
:hierarchy
  begin
    root lfemur
  end
)";

constexpr const char* kAmc = R"(:FULLY-SPECIFIED
:DEGREES
1
root 0 17 0 0 0 0
lfemur 10 0 0
2
root 0 17 1 0 5 0
lfemur 20 0 0
)";

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_seeds DIR\n";
    return 2;
  }
  const fs::path dir = argv[1];
  using transport::testing::MakeLabelled;
  using transport::testing::MakeSegment;
  Write(dir / "wire_fuzzer" / "segment", Wire(0, MakeSegment(1, 0, 4, 5, 2)));
  Write(dir / "wire_fuzzer" / "labelled", Wire(1, MakeLabelled(1, 0, 4, 5, 2)));
  Write(dir / "wire_fuzzer" / "weights", Wire(2, transport::testing::MakeWeights(3, 16)));
  Write(dir / "wire_fuzzer" / "status", Wire(3, transport::testing::MakeStatus(2)));

  Write(dir / "mocap_fuzzer" / "bvh", std::string(1, 0) + kBvh);
  Write(dir / "mocap_fuzzer" / "asf_amc", std::string(1, 1) + kAsf + "\n#AMC#\n" + kAmc);

  const fs::path tmp = fs::temp_directory_path() / "flam-make-seeds";
  fs::create_directories(tmp);
  reward_service::PriorModelData model;
  model.version = "fuzz-seed";
  model.skeleton_height = 1.7;
  model.features = 4;
  model.projection = reward_service::kProjection;
  model.mean = {0, 0, 0, 0};
  model.std = {1, 1, 1, 1};
  model.training_json = "{}";
  model.tensors.push_back({"w", {2, 2}, {1, 2, 3, 4}});
  reward_service::WriteModelFile(tmp / "model", model);
  Write(dir / "model_file_fuzzer" / "model", std::string(1, 0) + ReadAll(tmp / "model"));

  learner::ReplayBuffer buffer(3, 2, 64, 3);
  const std::vector<float> obs(6 * 3, 0.5f), action(5 * 2, 0.25f), reward(5, 1.0f);
  buffer.AddEpisode({1, 0, 7}, obs, action, reward, false, true);
  buffer.Append({{2, 0, 8},
                 0,
                 std::span<const float>(obs).first(4 * 3),
                 std::span<const float>(action).first(3 * 2),
                 std::span<const float>(reward).first(3),
                 false,
                 false,
                 false});
  buffer.Save(tmp / "replay");
  Write(dir / "replay_fuzzer" / "replay", std::string(1, 0) + ReadAll(tmp / "replay"));

  learner::CheckpointStore store(tmp / "run", 1);
  const fs::path checkpoint =
      store.Write([](const fs::path& d) { std::ofstream(d / "weights.bin") << "weights"; });
  Write(dir / "checkpoint_fuzzer" / "manifest",
        std::string(1, 0) + ReadAll(checkpoint / learner::kCheckpointManifest));

  Write(dir / "run_file_fuzzer" / "run",
        "run:\n  task: h1-stand-v0\n  seed: 3\n  actor_ids: '0-7'\ntransport:\n  dds: cyclone\n"
        "  limits: {max_abs_obs: 1000}\nactor:\n  envs: 2\nlearner:\n  steps: 100\n"
        "\n#SET#\nrun.segment_steps=100\nlearner.batch_size=64\n");
  fs::remove_all(tmp);
  std::cout << "seeds written to " << dir << "\n";
  return 0;
}
