// flam-fit-collision: fits the built-in H1's primitive collision geoms to Humanoid-Bench's meshes
// (H1 STLs, Shadow hand OBJs) and writes them into the model file.
//
//   flam-fit-collision --meshes <humanoid_bench>/assets/h1/assets
//       --model actors/models/h1.xml --write
//   flam-fit-collision --meshes <humanoid_bench>/assets/h1/assets
//       --meshes <humanoid_bench>/assets/shadow_hand_menagerie/assets
//       --model actors/models/h1hand_body.xml --write
//
// In the model, fitted geoms are the <geom> lines right after a marker comment
//   <!-- fit mesh="left_knee_link" type="capsule" -->
//   <!-- fit mesh="torso_link" type="box capsule box" split="z 0.35 0.5" -->
//   <!-- fit mesh="f_distal_pst" type="capsule" scale="0.001" class="shadow_collision" -->
// (see RefitModel in collision_fit.h). --check exits 1 if the file is not what the meshes give;
// without --write or --check the new model goes to stdout.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "actors/tools/collision_fit.h"

int main(int argc, char** argv) {
  CLI::App app{"Fit the built-in H1's primitive collision geoms to the reference meshes"};
  std::vector<std::string> mesh_dirs;
  std::string model_path;
  bool write = false, check = false;
  app.add_option("--meshes", mesh_dirs,
                 "directory with the meshes (humanoid_bench/assets/h1/assets, "
                 "shadow_hand_menagerie/assets); repeat for several, searched in order")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--model", model_path, "MJCF file with fit markers")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_flag("--write", write, "rewrite the model file in place");
  app.add_flag("--check", check, "exit 1 if the model file differs from the fit");
  CLI11_PARSE(app, argc, argv);
  try {
    std::ifstream in(model_path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::vector<std::filesystem::path> dirs(mesh_dirs.begin(), mesh_dirs.end());
    const std::string out = flam::tools::RefitModel(text, dirs, std::cerr);
    if (check) {
      if (out != text) {
        std::cerr << model_path << " differs from the fit; run with --write\n";
        return 1;
      }
      std::cerr << model_path << " matches the fit\n";
    } else if (write) {
      std::ofstream(model_path) << out;
    } else {
      std::cout << out;
    }
  } catch (const std::exception& e) {
    std::cerr << "flam-fit-collision: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
