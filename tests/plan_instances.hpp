// Generated STRIPS problems in the IPC's style for the planner's tests and benchmarks: gripper
// (n balls), blocksworld (random towers to random towers) and logistics (cities with a truck
// and locations each, one airport per city, airplanes, packages). The domains are the fixtures
// in fixtures/pddl/ipc/. Deterministic for a seed (the generator's own arithmetic, no library
// distribution).
#pragma once

#include <cstdint>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

namespace btcheck::testing {

inline std::string ipc_fixture(const std::string& name) {
  std::ifstream in(std::string(BTCHECK_SOURCE_DIR) + "/fixtures/pddl/ipc/" + name,
                   std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline std::string gripper_problem(int balls) {
  std::string objects = "rooma roomb left right";
  std::string init =
      "(room rooma) (room roomb) (gripper left) (gripper right) (free left) "
      "(free right) (at-robby rooma)";
  std::string goal;
  for (int b = 1; b <= balls; ++b) {
    const std::string ball = "ball" + std::to_string(b);
    objects += " " + ball;
    init += " (ball " + ball + ") (at " + ball + " rooma)";
    goal += " (at " + ball + " roomb)";
  }
  return "(define (problem gripper-" + std::to_string(balls) + ") (:domain gripper-strips)\n" +
         "(:objects " + objects + ")\n(:init " + init + ")\n(:goal (and" + goal + ")))\n";
}

class InstanceRandom {
 public:
  explicit InstanceRandom(uint32_t seed) : engine_(seed) {}
  // Uniform enough for test instances: the engine's output modulo n.
  int below(int n) { return static_cast<int>(engine_() % static_cast<uint32_t>(n)); }

 private:
  std::mt19937 engine_;
};

// Blocks b1..bn in random towers: each tower is a list from the table up.
inline std::vector<std::vector<std::string>> random_towers(int blocks, InstanceRandom& random) {
  std::vector<std::string> names;
  for (int b = 1; b <= blocks; ++b)
    names.push_back("B" + std::to_string(b));
  for (int i = blocks - 1; i > 0; --i)
    std::swap(names[i], names[random.below(i + 1)]);
  std::vector<std::vector<std::string>> towers;
  for (const auto& name : names) {
    if (towers.empty() || random.below(3) == 0) towers.emplace_back();
    towers.back().push_back(name);
  }
  return towers;
}

inline std::string blocksworld_problem(int blocks, uint32_t seed) {
  InstanceRandom random(seed);
  const auto start = random_towers(blocks, random);
  const auto goal = random_towers(blocks, random);
  std::string objects, init = "(HANDEMPTY)", wanted;
  for (const auto& tower : start) {
    for (std::size_t i = 0; i < tower.size(); ++i) {
      objects += " " + tower[i];
      init +=
          i == 0 ? " (ONTABLE " + tower[i] + ")" : " (ON " + tower[i] + " " + tower[i - 1] + ")";
    }
    init += " (CLEAR " + tower.back() + ")";
  }
  for (const auto& tower : goal) {
    for (std::size_t i = 1; i < tower.size(); ++i)
      wanted += " (ON " + tower[i] + " " + tower[i - 1] + ")";
  }
  return "(define (problem BLOCKS-" + std::to_string(blocks) + "-" + std::to_string(seed) +
         ") (:domain BLOCKS)\n(:objects" + objects + ")\n(:INIT " + init + ")\n(:goal (AND" +
         wanted + ")))\n";
}

// `cities` cities with `locations` locations each (the first is the airport) and a truck;
// `airplanes` airplanes at random airports; `packages` packages from random locations to
// random locations.
inline std::string logistics_problem(int cities, int locations, int airplanes, int packages,
                                     uint32_t seed) {
  InstanceRandom random(seed);
  std::string objects, init;
  auto location = [](int c, int l) { return "loc" + std::to_string(c) + "-" + std::to_string(l); };
  for (int c = 0; c < cities; ++c) {
    const std::string city = "city" + std::to_string(c);
    const std::string truck = "truck" + std::to_string(c);
    objects += " " + city + " " + truck;
    init += " (city " + city + ") (truck " + truck + ") (at " + truck + " " +
            location(c, random.below(locations)) + ")";
    for (int l = 0; l < locations; ++l) {
      objects += " " + location(c, l);
      init += " (location " + location(c, l) + ") (in-city " + location(c, l) + " " + city + ")";
    }
    init += " (airport " + location(c, 0) + ")";
  }
  for (int a = 0; a < airplanes; ++a) {
    const std::string plane = "plane" + std::to_string(a);
    objects += " " + plane;
    init +=
        " (airplane " + plane + ") (at " + plane + " " + location(random.below(cities), 0) + ")";
  }
  std::string goal;
  for (int p = 0; p < packages; ++p) {
    const std::string package = "package" + std::to_string(p);
    objects += " " + package;
    init += " (obj " + package + ") (at " + package + " " +
            location(random.below(cities), random.below(locations)) + ")";
    goal += " (at " + package + " " + location(random.below(cities), random.below(locations)) + ")";
  }
  return "(define (problem logistics-" + std::to_string(cities) + "-" + std::to_string(packages) +
         ") (:domain logistics-strips)\n(:objects" + objects + ")\n(:init" + init +
         ")\n(:goal (and" + goal + ")))\n";
}

}  // namespace btcheck::testing
