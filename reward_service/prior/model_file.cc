#include "reward_service/prior/model_file.h"

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/checksum.h"

namespace flam::reward_service {

namespace {

constexpr char kMagic[8] = {'F', 'L', 'A', 'M', 'P', 'R', 'I', '\x01'};

}  // namespace

void WriteModelFile(const std::filesystem::path& path, const PriorModelData& m) {
  nlohmann::json h;
  h["format"] = "flam-motion-prior";
  h["format_version"] = kModelFormatVersion;
  h["version"] = m.version;
  // The typed configs travel as their YAML dump, read back with the same validation as any config.
  NetworkConfig network = m.network;
  DiffusionConfig diffusion = m.diffusion;
  h["network"] = common::DumpConfig(network);
  h["diffusion"] = common::DumpConfig(diffusion);
  h["skeleton"]["height_m"] = m.skeleton_height;
  h["skeleton"]["joints"] = nlohmann::json::array();
  for (int j = 0; j < kNumJoints; ++j) {
    h["skeleton"]["joints"].push_back({{"name", kJointNames[j]},
                                       {"parent", kParents[j]},
                                       {"rest", {m.rest[j].x(), m.rest[j].y(), m.rest[j].z()}}});
  }
  h["features"] = m.features;
  h["projection"] = m.projection;
  h["mean"] = m.mean;
  h["std"] = m.std;
  h["training"] =
      m.training_json.empty() ? nlohmann::json::object() : nlohmann::json::parse(m.training_json);
  int64_t offset = 0;
  for (const auto& t : m.tensors) {
    h["tensors"].push_back({{"name", t.name}, {"shape", t.shape}, {"offset", offset}});
    offset += static_cast<int64_t>(t.data.size());
  }
  const std::string header = h.dump();
  std::string blob(kMagic, sizeof kMagic);
  const uint64_t len = header.size();
  blob.append(reinterpret_cast<const char*>(&len), sizeof len);
  blob += header;
  for (const auto& t : m.tensors) {
    blob.append(reinterpret_cast<const char*>(t.data.data()), t.data.size() * sizeof(float));
  }
  const uint64_t hash = common::Fnv1a64Of(blob.data(), blob.size());
  blob.append(reinterpret_cast<const char*>(&hash), sizeof hash);
  const auto tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw ModelFileError("cannot write model file '" + tmp + "'");
    out.write(blob.data(), static_cast<std::streamsize>(blob.size()));
    if (!out) throw ModelFileError("failed writing model file '" + tmp + "'");
  }
  std::filesystem::rename(tmp, path);
}

PriorModelData ReadModelFile(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelFileError("cannot open motion prior file '" + name + "'");
  std::string blob((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (blob.size() < sizeof kMagic || std::memcmp(blob.data(), kMagic, sizeof kMagic) != 0) {
    throw ModelFileError("'" + name + "' is not a FLAM motion prior file (bad magic)");
  }
  if (blob.size() < sizeof kMagic + 16) {
    throw ModelFileError("motion prior file '" + name + "' is truncated (" +
                         std::to_string(blob.size()) + " bytes)");
  }
  uint64_t len = 0;
  std::memcpy(&len, blob.data() + sizeof kMagic, sizeof len);
  const size_t header_at = sizeof kMagic + sizeof len;
  if (len > blob.size() - header_at - sizeof(uint64_t)) {
    throw ModelFileError("motion prior file '" + name + "' is truncated: its header says " +
                         std::to_string(len) + " header bytes, the file has " +
                         std::to_string(blob.size()) + " bytes in all");
  }
  nlohmann::json h;
  try {
    h = nlohmann::json::parse(blob.substr(header_at, len));
  } catch (const std::exception& e) {
    throw ModelFileError("motion prior file '" + name + "' has a malformed header: " + e.what());
  }
  PriorModelData m;
  try {
    if (h.at("format") != "flam-motion-prior") {
      throw ModelFileError("'" + name + "' is not a motion prior file");
    }
    const uint32_t fv = h.at("format_version");
    if (fv != kModelFormatVersion) {
      throw ModelFileError("motion prior file '" + name + "' has format version " +
                           std::to_string(fv) + "; this build reads version " +
                           std::to_string(kModelFormatVersion));
    }
    int64_t total = 0;
    for (const auto& t : h.at("tensors")) {
      NamedTensor nt;
      nt.name = t.at("name");
      nt.shape = t.at("shape").get<std::vector<int64_t>>();
      int64_t numel = 1;
      for (auto s : nt.shape) numel *= s;
      nt.data.resize(static_cast<size_t>(numel));
      total += numel;
      m.tensors.push_back(std::move(nt));
    }
    const size_t expected = header_at + len + static_cast<size_t>(total) * sizeof(float) + 8;
    if (blob.size() != expected) {
      throw ModelFileError("motion prior file '" + name + "' is " +
                           (blob.size() < expected ? "truncated" : "too long") + ": " +
                           std::to_string(blob.size()) + " bytes, expected " +
                           std::to_string(expected));
    }
    uint64_t stored = 0;
    std::memcpy(&stored, blob.data() + blob.size() - 8, 8);
    if (stored != common::Fnv1a64Of(blob.data(), blob.size() - 8)) {
      throw ModelFileError("motion prior file '" + name + "' is corrupt (checksum mismatch)");
    }
    const char* data = blob.data() + header_at + len;
    for (auto& t : m.tensors) {
      std::memcpy(t.data.data(), data, t.data.size() * sizeof(float));
      data += t.data.size() * sizeof(float);
    }
    m.version = h.at("version");
    common::LoadConfigFromString(m.network, h.at("network").get<std::string>());
    common::LoadConfigFromString(m.diffusion, h.at("diffusion").get<std::string>());
    m.skeleton_height = h.at("skeleton").at("height_m");
    const auto& joints = h.at("skeleton").at("joints");
    if (joints.size() != kNumJoints)
      throw ModelFileError("'" + name + "': skeleton is not 22 joints");
    for (int j = 0; j < kNumJoints; ++j) {
      const auto r = joints[j].at("rest").get<std::vector<double>>();
      if (joints[j].at("name") != kJointNames[j] || r.size() != 3) {
        throw ModelFileError("'" + name + "': skeleton joint " + std::to_string(j) +
                             " is not SMPL-X joint '" + std::string(kJointNames[j]) + "'");
      }
      m.rest[j] = {r[0], r[1], r[2]};
    }
    m.features = h.at("features");
    m.projection = h.at("projection");
    m.mean = h.at("mean").get<std::vector<float>>();
    m.std = h.at("std").get<std::vector<float>>();
    if (static_cast<int>(m.mean.size()) != m.features ||
        static_cast<int>(m.std.size()) != m.features) {
      throw ModelFileError("'" + name + "': normalisation statistics do not have " +
                           std::to_string(m.features) + " entries");
    }
    m.training_json = h.at("training").dump();
  } catch (const nlohmann::json::exception& e) {
    throw ModelFileError("motion prior file '" + name + "' has a malformed header: " + e.what());
  } catch (const common::ConfigError& e) {
    throw ModelFileError("motion prior file '" + name + "': " + e.what());
  }
  return m;
}

}  // namespace flam::reward_service
