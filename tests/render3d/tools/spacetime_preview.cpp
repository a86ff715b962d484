// Developer preview of the space-time view, until `vochart render --spacetime` is wired:
//   vochart_spacetime_preview scenario.yaml out.png [azimuth_deg elevation_deg width_px height_px]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "vochart/io/scenario_loader.hpp"
#include "vochart/render3d/spacetime.hpp"
#include "vochart/sim/simulator.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: %s scenario.yaml out.png [azimuth_deg elevation_deg width_px height_px]\n",
                 argv[0]);
    return 2;
  }
  try {
    vochart::scene3d::SpacetimeOptions options;
    if (argc > 3) options.azimuth_deg = std::stod(argv[3]);
    if (argc > 4) options.elevation_deg = std::stod(argv[4]);
    if (argc > 5) options.width_px = std::stoi(argv[5]);
    if (argc > 6) options.height_px = std::stoi(argv[6]);
    const auto result = vochart::simulate(vochart::io::load_scenario_file(argv[1]));
    const auto start = std::chrono::steady_clock::now();
    vochart::render3d::write_spacetime_png(result, argv[2], options);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("wrote %s (%d x %d px) in %.1f ms\n", argv[2], options.width_px, options.height_px,
                ms);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vochart_spacetime_preview: %s\n", e.what());
    return 1;
  }
}
