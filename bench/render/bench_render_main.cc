// flam-bench-render: frames/s of off-screen rendering and H.264 encoding on one core, against the
// env step of the same task measured in the same run, and the cost of one evaluation video
// (docs/render.md). Prints one JSON document.
//
//   flam-bench-render [--task h1-stand-v0] [--width 640 --height 480] [--frames 300]
//                     [--repeats 3] [--run-wall-s 564]
#include <stdlib.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "bench/render/render_bench.h"
#include "render/gl_context.h"

int main(int argc, char** argv) {
  CLI::App app{"FLAM-DDS rendering benchmark: frames/s on one core and the cost of a video"};
  flam::bench::RenderBenchOptions o;
  int gl_threads = 0;
  app.add_option("--task", o.task, "task whose scene is rendered");
  app.add_option("--width", o.width, "frame width (even)")->check(CLI::Range(16, 8192));
  app.add_option("--height", o.height, "frame height (even)")->check(CLI::Range(16, 8192));
  app.add_option("--frames", o.frames, "frames per repetition")->check(CLI::Range(1, 100000));
  app.add_option("--repeats", o.repeats, "repetitions (the fastest is kept)")
      ->check(CLI::Range(1, 100));
  app.add_option("--seed", o.seed, "seed of the random-action episodes rendered");
  app.add_option("--run-wall-s", o.run_wall_s,
                 "wall time of a run (s) to express one evaluation video as a share of");
  app.add_option("--gl-threads", gl_threads,
                 "llvmpipe rasteriser threads (LP_NUM_THREADS; 0: the calling thread only, one "
                 "core)")
      ->check(CLI::Range(0, 64));
  CLI11_PARSE(app, argc, argv);
  try {
    // Before the context exists: Mesa reads it when the driver loads.
    setenv("LP_NUM_THREADS", std::to_string(gl_threads).c_str(), 1);
    flam::render::GlContext gl;
    nlohmann::json out = flam::bench::MeasureRendering(o);
    out["gl"] = gl.description();
    out["gl_threads"] = gl_threads;
    std::cout << out.dump(2) << "\n";
  } catch (const std::exception& e) {
    std::cerr << "flam-bench-render: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
