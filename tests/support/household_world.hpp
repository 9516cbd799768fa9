// SPDX-License-Identifier: MIT
#pragma once
/// \file The household world of issue 12 and the demo (four rooms, a kitchen, a hall, bins,
/// two desks; vacuuming and mopping each room, dishes, laundry, trash, watering the plants;
/// a book, juice and a cup), for the tests that speak about it.

#include <string>
#include <vector>

#include <tandem/nl/vocabulary.hpp>

namespace tandem::testing {

inline const std::vector<std::string>& household_names() {
  static const std::vector<std::string> names = {
      "room1",        "room2",     "room3",        "room4",        "kitchen",      "hall",
      "bins",         "desk_a",    "desk_b",       "vacuum_room1", "vacuum_room2", "vacuum_room3",
      "vacuum_room4", "mop_room1", "mop_room2",    "mop_room3",    "mop_room4",    "dishes",
      "laundry",      "trash",     "water_plants", "book",         "juice",        "cup"};
  return names;
}

inline const nl::Vocabulary& household_vocabulary() {
  static const nl::Vocabulary v = nl::Vocabulary::from_names(household_names());
  return v;
}

}  // namespace tandem::testing
