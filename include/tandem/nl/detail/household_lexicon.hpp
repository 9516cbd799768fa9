// SPDX-License-Identifier: MIT
#pragma once
/// \file The household lexicon of lemmas: the verbs that name tasks, the things a task can
/// be named by, place nouns, object nouns and number words (data, internal).
///
/// Written by hand. WordNet 3.0 (Debian `wordnet-base`) was read for synonyms and
/// inflections first; its synonym sets are too broad for names a robot acts on ("trash" ~
/// "scum", "vacuum" ~ "void", "washing-up" gives only "wash up, lave"), so the synonyms here
/// are the household sense alone, and inflections come from the rules of
/// `nl/detail/inflect.hpp` (checked against WordNet's exception list). A field that lists
/// several words separates them by '|'. Every word is lower case.

#include <array>
#include <string_view>

namespace tandem::nl::detail::household {

/// A verb that names a task done in a place ("vacuum room 1"), with its synonyms (lemmas;
/// each is inflected as the verb is).
struct TaskVerb {
  std::string_view lemma;
  std::string_view synonyms;
};

inline constexpr std::array<TaskVerb, 23> task_verbs{{
    {"vacuum", "hoover|vacuum clean"},
    {"mop", "wet mop"},
    {"sweep", ""},
    {"dust", ""},
    {"clean", "clean up"},
    {"tidy", "tidy up|declutter"},
    {"wipe", "wipe down"},
    {"scrub", ""},
    {"polish", ""},
    {"wash", ""},
    {"water", ""},
    {"iron", ""},
    {"fold", ""},
    {"empty", ""},
    {"disinfect", "sanitize|sanitise"},
    {"organize", "organise"},
    {"hose", "hose down|hose off"},
    {"feed", "give food to"},
    {"mow", "cut"},
    {"rake", "rake up"},
    {"make", ""},
    {"wax", ""},
    {"weed", ""},
}};

/// A verb that names the tasks of other verbs at a place when the vocabulary has no task of
/// its own there: "clean room 1" is room 1's vacuuming and mopping (the verbs of cleaning,
/// `covers`), "do room 1" every task of room 1 (`covers` "*").
struct GeneralVerb {
  std::string_view lemma;
  std::string_view covers;
};

inline constexpr std::array<GeneralVerb, 2> general_verbs{{
    {"clean", "vacuum|mop|sweep|dust|wipe|scrub|polish|wash|disinfect|hose|hoover"},
    {"do", "*"},
}};

/// A thing that names a task by itself ("dishes": "do the dishes", "the washing-up").
/// `nouns` name the thing (the first is its lemma); `verbs` are done to it (a phrasal verb
/// such as "take out" also takes the thing between its words: "take the trash out");
/// `gerunds` name the task alone ("the watering").
struct TaskThing {
  std::string_view lemma;
  std::string_view nouns;
  std::string_view verbs;
  std::string_view gerunds;
};

inline constexpr std::array<TaskThing, 4> task_things{{
    {"dishes", "dishes|dish|washing-up|washing up|washup|dishwashing", "do|wash|clean|wash up",
     "dishwashing"},
    {"laundry", "laundry|washing|clothes", "do|wash|fold", ""},
    {"trash", "trash|rubbish|garbage|bins|bin|waste|recycling",
     "take out|empty|put out|throw out|bring out|take down|deal with|do", ""},
    {"plants", "plants|plant|houseplants|flowers", "water", "watering"},
}};

/// Nouns whose name is a place ("room", "kitchen", "desk"): a name made of one (and a
/// number or a letter) is a place.
inline constexpr std::string_view place_nouns =
    "room|kitchen|hall|hallway|bathroom|bedroom|lounge|office|garage|garden|corridor|bins|"
    "desk|table|dock|door|doorway|shelf|sofa|couch|counter|closet|pantry|attic|basement|"
    "porch|balcony|entrance|exit|lobby|study|toilet|stairs|staircase|yard|cellar|library|"
    "station|charger|base|window|area|zone|region|corner|wall|bed|living room|dining room|"
    "laundry room|utility room|workshop|storage|storeroom|loft|landing|patio|terrace|deck|"
    "nursery|playroom|den|foyer|mudroom|washroom|restroom|shower|bath|fridge|sink|oven|"
    "cupboard|wardrobe|drawer|bookshelf|bookcase|cabinet|counter top|island|aisle|gate|lab|"
    "home|house|building|floor|wing|tower|shed|barn|street|road|park|shop|store|"
    "market|school|hospital|bank|cafe|restaurant|parking|lot";

/// Nouns whose name is an object a robot picks up and carries ("book", "juice", "cup").
inline constexpr std::string_view object_nouns =
    "book|juice|cup|mug|keys|key|bottle|plate|box|package|parcel|letter|remote|phone|glass|"
    "towel|toy|toys|shoes|bag|laptop|pen|ball|apple|medicine|pills|newspaper|mail|tray|basket|"
    "blanket|pillow|snack|drink|coffee|tea|soda|umbrella|wallet|glasses|tablet|magazine|food|"
    "milk|sandwich|notebook|folder|documents|present|gift|vase|bowl|spoon|fork|knife|jar|"
    "hat|coat|jacket|sock|socks|slippers|pencil|paper|file|charger cable|cable|controller|"
    "bucket|sponge|broom|vacuum cleaner|tool|tools|toolbox|tool "
    "box|toolkit|hammer|screwdriver|ladder|chair|lamp|"
    "water bottle|pizza|fruit|banana|orange|bread|cake|wine|beer|can of soda|card|ticket|"
    "package box|luggage|suitcase|backpack|purse|watch|ring|headphones|camera|battery";

/// Number words read as a place's number ("room one" for `room1`).
inline constexpr std::array<std::string_view, 21> number_words{
    {"zero",     "one",     "two",     "three",     "four",     "five",     "six",
     "seven",    "eight",   "nine",    "ten",       "eleven",   "twelve",   "thirteen",
     "fourteen", "fifteen", "sixteen", "seventeen", "eighteen", "nineteen", "twenty"}};

/// Other words people use for a place or an object the vocabulary names by one of them
/// ("mug" for `cup`, "the lounge" for `living_room`): each group is one thing.
inline constexpr std::array<std::string_view, 14> noun_synonyms{{
    "cup|mug",
    "mail|post|letters",
    "living room|lounge|sitting room",
    "hall|hallway|corridor",
    "coop|chicken coop|hen house",
    "sofa|couch",
    "nightstand|bedside table",
    "desk|table",
    "bins|bin area",
    "gate|front gate",
    "shed|garden shed",
    "garden|yard",
    "parcel|package",
    "chickens|hens",
}};

/// A count said in one word ("vacuum room 3 twice"), and its number.
struct CountWord {
  std::string_view word;
  int count;
};

inline constexpr std::array<CountWord, 3> count_words{{{"once", 1}, {"twice", 2}, {"thrice", 3}}};

}  // namespace tandem::nl::detail::household
