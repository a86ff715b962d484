#include "vochart/io/result_writer.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/paths.hpp"
#include "support/temp_path.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace fs = std::filesystem;

TEST_CASE("the trajectory CSV has one row per output interval and named columns", "[io][writer]") {
  Scenario s = io::load_scenario_file(std::string(vochart::test::source_dir()) +
                                      "/scenarios/tian2015-scenario2.yaml");
  s.duration_s = 20.0;
  s.output_interval_s = 2.0;
  const std::string csv = io::trajectory_csv(simulate(s));
  std::istringstream in(csv);
  std::string header, line;
  std::getline(in, header);
  CHECK_THAT(header, StartsWith("t_s,x_m,y_m,course_deg"));
  CHECK_THAT(header, Contains("ST_range_m") && Contains("TS2_tcpa_s"));
  int rows = 0;
  const auto columns = std::count(header.begin(), header.end(), ',');
  while (std::getline(in, line)) {
    ++rows;
    REQUIRE(std::count(line.begin(), line.end(), ',') == columns);
  }
  CHECK(rows == 11);  // 0, 2, …, 20 s
}

TEST_CASE("summary.json holds the outcome per target and the resolved parameters", "[io][writer]") {
  const Scenario s = io::load_scenario_file(std::string(vochart::test::source_dir()) +
                                            "/scenarios/tian2015-scenario1.yaml");
  const std::string json = io::summary_json(simulate(s), "9.9");
  for (const char* key :
       {"\"scenario\": \"tian2015-scenario1\"", "\"seed\": 1", "\"min_distance_m\"",
        "\"t_min_distance_s\"", "\"radius_m\": 500.0", "\"violated\": false", "\"keyframes\"",
        "\"label\": \"d\"", "\"action_range_m\": 3000.0", "\"nomoto_gain_per_s\": 26.0",
        "\"version\": \"9.9\"", "\"verdict\": \"pass\""}) {
    CHECK_THAT(json, Contains(key));
  }
}

TEST_CASE("atomic writes replace a file whole and leave no temporary behind", "[io][writer]") {
  const fs::path dir = vochart::test::temp_path("atomic-test");
  fs::remove_all(dir);
  const fs::path file = dir / "sub" / "a.txt";
  io::write_file_atomic(file, "first");
  io::write_file_atomic(file, "second");
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(text == "second");
  CHECK(std::distance(fs::directory_iterator(dir / "sub"), fs::directory_iterator()) == 1);
  // A folder where the file should go cannot be replaced: an error, and the folder survives.
  fs::create_directories(dir / "blocked");
  CHECK_THROWS_AS(io::write_file_atomic(dir / "blocked", "x"), InputError);
  CHECK(fs::is_directory(dir / "blocked"));
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 2);
  fs::remove_all(dir);
}
