// SPDX-License-Identifier: MIT
#pragma once
/// \file The demo's world and words: the person's three sentences, the 100x100 office map and
/// the scenario (CLI.md's JSON) that `tandem demo` writes out and runs.
///
/// The office: four rooms on top and three below a corridor with pillars, bins in the
/// bottom-middle room; tasks `vacuum_roomK`, `mop_roomK` (K = 1..4) and `trash`; robots in
/// the corridor and a human.

#include <cstddef>
#include <string>
#include <vector>

#include <boost/json.hpp>

namespace tandem::cli::demo_detail {

/// What the person says (the offline translator handles these phrasings; see the report).
inline const std::string command_text =
    "Vacuum room 1 before you mop it. Vacuum room 2 before you mop it. "
    "Vacuum room 3 before you mop it. Vacuum room 4 before you mop it. "
    "Do not enter room 1 or room 2, I will clean them myself.";
inline const std::string preference_text =
    "I'll vacuum room 1 and mop room 1 myself, and I'll vacuum room 2 and mop room 2 myself.";
inline const std::string second_text = "Also take the trash out before you finish.";

/// The office: outer wall; rooms 1-4 on top (x 1-24, 26-49, 51-74, 76-98; y 1-43) with
/// 3-wide doors into the corridor (y 45-54, pillars at y 49-50); rooms 5-7 below (x 1-32,
/// 34-65, 67-98; y 56-98), a few tables.
inline std::vector<std::string> office_rows() {
  constexpr int n = 100;
  std::vector<std::string> rows(n, std::string(n, '.'));
  auto wall = [&](int x, int y) {
    rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] = '@';
  };
  for (int i = 0; i < n; ++i) {
    wall(i, 0);
    wall(i, n - 1);
    wall(0, i);
    wall(n - 1, i);
    wall(i, 44);
    wall(i, 55);
  }
  for (int y = 1; y <= 43; ++y)
    for (int x : {25, 50, 75}) wall(x, y);
  for (int y = 56; y <= 98; ++y)
    for (int x : {33, 66}) wall(x, y);
  auto open = [&](int x0, int y) {
    for (int x = x0; x < x0 + 3; ++x)
      rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] = '.';
  };
  for (int x : {11, 36, 61, 86}) open(x, 44);
  for (int x : {15, 49, 82}) open(x, 55);
  for (int x : {10, 30, 50, 70, 90})
    for (int y : {49, 50}) wall(x, y);
  // Tables (obstacles 'T') in the rooms.
  auto table = [&](int x0, int y0, int w, int h) {
    for (int y = y0; y < y0 + h; ++y)
      for (int x = x0; x < x0 + w; ++x)
        rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)] = 'T';
  };
  table(8, 15, 8, 3);
  table(33, 20, 6, 6);
  table(58, 12, 8, 3);
  table(84, 25, 4, 8);
  table(12, 75, 10, 4);
  table(44, 62, 3, 12);
  table(78, 80, 12, 3);
  return rows;
}

inline std::string office_map_text() {
  std::string s = "type octile\nheight 100\nwidth 100\nmap\n";
  for (const auto& r : office_rows()) s += r + "\n";
  return s;
}

inline boost::json::array rect(int x0, int y0, int x1, int y1) {
  boost::json::array rects;
  rects.push_back(boost::json::array{x0, y0, x1, y1});
  return rects;
}

/// The scenario, as CLI.md's JSON (the texts stand for the formulas).
inline boost::json::object scenario_json(int robots) {
  boost::json::object regions;
  regions["room1"] = rect(1, 1, 24, 43);
  regions["room2"] = rect(26, 1, 49, 43);
  regions["room3"] = rect(51, 1, 74, 43);
  regions["room4"] = rect(76, 1, 98, 43);
  regions["bins"] = rect(55, 92, 60, 97);
  boost::json::object tasks;
  for (int k = 1; k <= 4; ++k) {
    const std::string room = "room" + std::to_string(k);
    tasks["vacuum_" + room] = boost::json::object{{"region", room}, {"duration", 10}};
    tasks["mop_" + room] = boost::json::object{{"region", room}, {"duration", 12}};
  }
  tasks["trash"] = boost::json::object{{"region", "bins"}, {"duration", 5}};
  static const int starts[][2] = {{40, 47}, {58, 52}, {78, 47}, {22, 52}, {64, 47}, {84, 52}};
  boost::json::array rs;
  for (int i = 0; i < robots; ++i)
    rs.push_back(boost::json::object{{"name", "r" + std::to_string(i + 1)},
                                     {"start", boost::json::array{starts[i][0], starts[i][1]}}});
  boost::json::object o;
  o["map"] = "office.map";
  o["regions"] = std::move(regions);
  o["tasks"] = std::move(tasks);
  o["robots"] = std::move(rs);
  o["human"] = boost::json::object{{"name", "human"}, {"start", boost::json::array{5, 50}}};
  o["command"] = command_text;
  o["preference_text"] = preference_text;
  return o;
}

}  // namespace tandem::cli::demo_detail
