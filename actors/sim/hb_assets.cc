#include "actors/sim/hb_assets.h"

#include <tinyxml2.h>

#include <deque>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <set>

#include "actors/sim/env.h"
#include "common/data_path.h"

namespace flam::sim {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLAttribute;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

// Generated Humanoid-Bench files some checkouts lack, and the project file with the same geometry.
const std::map<std::string, std::string>& GeneratedSubstitutes() {
  static const std::map<std::string, std::string> table = {
      {"generated_xml_hurdles.xml", "actors/scenes/hurdle_course.xml"},
      {"generated_xml_maze.xml", "actors/scenes/maze_blocks.xml"},
      {"generated_xml_poles.xml", "actors/scenes/pole_forest.xml"},
      {"generated_xml_stairs.xml", "actors/scenes/stair_course.xml"},
  };
  return table;
}

struct XmlFile {
  fs::path path;     // where it was read from
  std::string name;  // the name MuJoCo looks it up by
  std::unique_ptr<XMLDocument> doc;
};

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw EnvError("cannot read " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::unique_ptr<XMLDocument> ParseXml(const fs::path& path) {
  const std::string text = ReadFile(path);
  auto doc = std::make_unique<XMLDocument>();
  if (doc->Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw EnvError("malformed XML in " + path.string() + " (line " +
                   std::to_string(doc->ErrorLineNum()) + "): " + doc->ErrorStr());
  }
  if (!doc->RootElement()) throw EnvError("no root element in " + path.string());
  return doc;
}

// Visits every element of `root`'s subtree, parents before children. `visit` may not delete.
void ForEachElement(XMLElement* root, const std::function<void(XMLElement*)>& visit) {
  visit(root);
  for (XMLElement* c = root->FirstChildElement(); c; c = c->NextSiblingElement()) {
    ForEachElement(c, visit);
  }
}

std::string Attr(const XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? v : "";
}

std::string Join(const std::set<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// Patch 8: the contact and constraint capacity of the hand robots, as the built-in h1hand's <size>
// (actors/models/h1hand_body.xml; tests/actors/sim/hb_assets_test.cc checks the two agree).
constexpr int kHandNconmax = 200;
constexpr int kHandNjmax = 1000;

class Patcher {
 public:
  Patcher(fs::path main_dir, std::vector<XmlFile>& files, bool hands)
      : main_dir_(std::move(main_dir)), files_(files), hands_(hands) {}

  void Run() {
    StripWhitespace();
    KvServos();
    SolverOptions();
    GravComp();
    MissingTextures();
    if (hands_) ContactCapacity();
  }

  std::vector<std::string>& log() { return log_; }
  const std::vector<std::pair<std::string, double>>& gravcomp() const { return gravcomp_; }

 private:
  void ForAll(const std::function<void(XMLElement*)>& visit) {
    for (auto& f : files_) ForEachElement(f.doc->RootElement(), visit);
  }

  // Patch 4. 2.2.2's ReadAttr loops on !eof, so "1 2 3 " reads as 1 2 3 3.
  void StripWhitespace() {
    int changed = 0;
    ForAll([&](XMLElement* e) {
      for (const XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
        const std::string v = a->Value();
        const size_t b = v.find_first_not_of(" \t\r\n");
        const size_t t = v.find_last_not_of(" \t\r\n");
        const std::string s = b == std::string::npos ? "" : v.substr(b, t - b + 1);
        if (s != v) {
          e->SetAttribute(a->Name(), s.c_str());  // replaces in place; `a` stays valid
          ++changed;
        }
      }
    });
    if (changed) {
      log_.push_back("stripped whitespace around " + std::to_string(changed) +
                     " attribute value(s) (2.2.2 would repeat the last number)");
    }
  }

  // Patch 1. Converts a position servo to the equivalent <general>.
  static void ToGeneral(XMLElement* e, const std::string& kp, const std::string& kv) {
    e->SetName("general");
    e->DeleteAttribute("kp");
    e->DeleteAttribute("kv");
    e->SetAttribute("gaintype", "fixed");
    e->SetAttribute("biastype", "affine");
    e->SetAttribute("gainprm", kp.c_str());
    e->SetAttribute("biasprm", ("0 -" + kp + " -" + kv).c_str());
  }

  void KvServos() {
    std::map<std::string, std::pair<std::string, std::string>> classes;  // class -> (kp, kv)
    ForAll([&](XMLElement* e) {
      if (std::string_view(e->Name()) != "position" || !e->Attribute("kv")) return;
      const XMLElement* parent = e->Parent() ? e->Parent()->ToElement() : nullptr;
      if (!parent || std::string_view(parent->Name()) != "default") return;
      const std::string kp = e->Attribute("kp") ? Attr(e, "kp") : "1";  // position's default kp
      classes[Attr(parent, "class")] = {kp, Attr(e, "kv")};
      ToGeneral(e, kp, Attr(e, "kv"));
    });
    if (classes.empty()) return;
    int actuators = 0;
    ForAll([&](XMLElement* e) {
      if (std::string_view(e->Name()) != "position") return;
      const XMLElement* parent = e->Parent() ? e->Parent()->ToElement() : nullptr;
      if (!parent || std::string_view(parent->Name()) != "actuator") return;
      const auto it = classes.find(Attr(e, "class"));
      if (it == classes.end()) return;
      if (e->Attribute("kp") || e->Attribute("kv")) {
        ToGeneral(e, e->Attribute("kp") ? Attr(e, "kp") : it->second.first,
                  e->Attribute("kv") ? Attr(e, "kv") : it->second.second);
      } else {
        e->SetName("general");  // inherits the class's <general> gain and bias
      }
      ++actuators;
    });
    std::set<std::string> names;
    for (const auto& [c, gains] : classes) names.insert(c);
    log_.push_back("kv servos: " + std::to_string(classes.size()) + " default class(es) (" +
                   Join(names) + ") and " + std::to_string(actuators) +
                   " actuator(s) <position kp kv> -> <general> gain kp, bias (0, -kp, -kv)");
  }

  // Patches 2 and 3.
  void SolverOptions() {
    ForAll([&](XMLElement* e) {
      const std::string_view name = e->Name();
      if (name == "option") {
        for (const char* attr : {"ls_iterations", "ls_tolerance"}) {
          if (!e->Attribute(attr)) continue;
          const std::string v = Attr(e, attr);
          const bool same = (std::string_view(attr) == "ls_iterations" && v == "50") ||
                            (std::string_view(attr) == "ls_tolerance" && std::stod(v) == 0.01);
          log_.push_back(std::string("removed <option ") + attr + "=\"" + v + "\"> (" +
                         (same
                              ? "2.2.2's fixed value is the same"
                              : "2.2.2 has no such option: it uses 50 / 0.01, so physics differs") +
                         ")");
          e->DeleteAttribute(attr);
        }
      }
    });
    // Flags: delete the attribute, and the element when nothing is left.
    for (auto& f : files_) {
      std::vector<XMLElement*> empty;
      ForEachElement(f.doc->RootElement(), [&](XMLElement* e) {
        if (std::string_view(e->Name()) != "flag" || !e->Attribute("eulerdamp")) return;
        const std::string v = Attr(e, "eulerdamp");
        log_.push_back("removed <flag eulerdamp=\"" + v + "\"> (" +
                       (v == "enable" ? "2.2.2's Euler integrator always damps implicitly"
                                      : "2.2.2 cannot disable implicit damping: physics differs") +
                       ")");
        e->DeleteAttribute("eulerdamp");
        if (!e->FirstAttribute()) empty.push_back(e);
      });
      for (XMLElement* e : empty) e->Parent()->DeleteChild(e);
    }
  }

  // Patch 5.
  void GravComp() {
    ForAll([&](XMLElement* e) {
      if (std::string_view(e->Name()) != "body" || !e->Attribute("gravcomp")) return;
      const std::string body = Attr(e, "name");
      if (body.empty()) throw EnvError("a body with gravcomp has no name; cannot emulate it");
      gravcomp_.emplace_back(body, e->DoubleAttribute("gravcomp"));
      e->DeleteAttribute("gravcomp");
      log_.push_back("removed gravcomp of body '" + body + "' (added in 2.3.1); emulated by an " +
                     "upward force gravcomp * m * |g| at its centre of mass");
    });
  }

  // Patch 6.
  void MissingTextures() {
    fs::path dir = main_dir_;
    ForAll([&](XMLElement* e) {
      if (std::string_view(e->Name()) != "compiler") return;
      if (e->Attribute("assetdir")) dir = main_dir_ / Attr(e, "assetdir");
      if (e->Attribute("texturedir")) dir = main_dir_ / Attr(e, "texturedir");
    });
    ForAll([&](XMLElement* e) {
      if (std::string_view(e->Name()) != "texture" || !e->Attribute("file")) return;
      const std::string file = Attr(e, "file");
      if (fs::exists(dir / file)) return;
      e->DeleteAttribute("file");
      e->DeleteAttribute("gridsize");
      e->DeleteAttribute("gridlayout");
      e->SetAttribute("builtin", "flat");
      e->SetAttribute("rgb1", "0.6 0.5 0.4");
      e->SetAttribute("width", 64);
      e->SetAttribute("height", 64);
      log_.push_back("texture '" + Attr(e, "name") + "': missing file " + file +
                     " replaced by a flat colour (rendering only)");
    });
  }

  // Patch 8. 2.2.2 preallocates 100 contacts and 500 constraint rows and drops what does not fit;
  // MuJoCo 3 allocates as needed. Only where no file sets them.
  void ContactCapacity() {
    bool set = false;
    ForAll([&](XMLElement* e) {
      if (std::string_view(e->Name()) == "size" &&
          (e->Attribute("nconmax") || e->Attribute("njmax")))
        set = true;
    });
    if (set) return;
    XMLElement* root = files_.front().doc->RootElement();
    XMLElement* size = files_.front().doc->NewElement("size");
    size->SetAttribute("nconmax", kHandNconmax);
    size->SetAttribute("njmax", kHandNjmax);
    root->InsertFirstChild(size);
    log_.push_back("contact capacity raised to nconmax " + std::to_string(kHandNconmax) +
                   ", njmax " + std::to_string(kHandNjmax) +
                   " (2.2.2 preallocates 100 contacts and 500 rows and drops the rest; MuJoCo 3 "
                   "allocates as needed)");
  }

  fs::path main_dir_;
  std::vector<XmlFile>& files_;
  bool hands_;
  std::vector<std::string> log_;
  std::vector<std::pair<std::string, double>> gravcomp_;
};

}  // namespace

fs::path HumanoidBenchEnvFile(const fs::path& assets_dir, std::string_view robot,
                              std::string_view task) {
  return assets_dir / "envs" / (std::string(robot) + "_pos_" + std::string(task) + ".xml");
}

LoadedModel LoadHumanoidBenchEnv(const fs::path& assets_dir, std::string_view robot,
                                 std::string_view task) {
  std::error_code ec;
  if (assets_dir.empty()) throw EnvError("no Humanoid-Bench asset directory given");
  if (!fs::is_directory(assets_dir, ec)) {
    throw EnvError("Humanoid-Bench asset directory " + assets_dir.string() +
                   " does not exist or is not a directory");
  }
  if (!fs::is_directory(assets_dir / "envs", ec) || !fs::is_directory(assets_dir / "robots", ec)) {
    throw EnvError(assets_dir.string() +
                   " is not Humanoid-Bench's asset directory: it has no envs/ and robots/ "
                   "(pass the humanoid_bench/assets folder of a Humanoid-Bench checkout)");
  }
  const fs::path main_path = HumanoidBenchEnvFile(assets_dir, robot, task);
  if (!fs::is_regular_file(main_path, ec)) {
    throw EnvError("Humanoid-Bench asset directory " + assets_dir.string() + " has no " +
                   main_path.lexically_relative(assets_dir).string());
  }
  const fs::path main_dir = main_path.parent_path();

  // The env file and its includes, breadth first. MuJoCo resolves includes against the main file's
  // directory and looks them up in the VFS by file name, so names must be unique.
  std::vector<XmlFile> files;
  std::map<std::string, fs::path> by_name;
  std::vector<std::string> substituted;
  std::deque<std::pair<fs::path, std::string>> queue = {{main_path, main_path.filename().string()}};
  by_name.emplace(main_path.filename().string(), main_path);
  while (!queue.empty()) {
    // Named copies, not a structured binding: the lambda below captures them.
    const fs::path path = queue.front().first;
    const std::string file_name = queue.front().second;
    queue.pop_front();
    XmlFile file{path, file_name, ParseXml(path)};
    ForEachElement(file.doc->RootElement(), [&](XMLElement* e) {
      if (std::string_view(e->Name()) != "include") return;
      const std::string rel = Attr(e, "file");
      if (rel.empty()) throw EnvError("<include> without file in " + path.string());
      fs::path target = (main_dir / rel).lexically_normal();
      const std::string name = target.filename().string();
      if (!fs::is_regular_file(target, ec)) {
        const auto sub = GeneratedSubstitutes().find(name);
        if (sub == GeneratedSubstitutes().end()) {
          throw EnvError(path.string() + " includes " + rel + ", which is missing (" +
                         target.string() + ")");
        }
        target = common::FindDataFile(sub->second);
        substituted.push_back(rel + " is missing: used the project's " + sub->second +
                              " (same geometry)");
      }
      const auto [it, fresh] = by_name.emplace(name, target);
      if (fresh) {
        queue.emplace_back(target, name);
      } else if (it->second != target) {
        throw EnvError("two included files share the name " + name + " (" + it->second.string() +
                       ", " + target.string() + "); MuJoCo's VFS cannot hold both");
      }
    });
    files.push_back(std::move(file));
  }

  Patcher patcher(main_dir, files, /*hands=*/robot != "h1");
  patcher.Run();
  std::vector<std::string> patches = substituted;
  patches.insert(patches.end(), patcher.log().begin(), patcher.log().end());

  std::map<std::string, std::string> texts;
  for (const auto& f : files) {
    tinyxml2::XMLPrinter printer;
    f.doc->Print(&printer);
    texts[f.name] = printer.CStr();
  }

  LoadedModel out;
  try {
    out.model = LoadModelFromMemory(main_path, texts);
  } catch (const MujocoError& e) {
    throw EnvError(std::string("Humanoid-Bench model does not compile after patching: ") +
                   e.what());
  }
  out.source = main_path.string();
  out.patches = std::move(patches);
  for (const auto& [body, g] : patcher.gravcomp()) {
    out.gravcomp.push_back({RequireId(*out.model, mjOBJ_BODY, body, "body"), g});
  }
  return out;
}

}  // namespace flam::sim
