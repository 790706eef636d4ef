#pragma once
// The corpus spec (data/parser/corpus.yaml) once read and checked, with every entity's
// phrases worked out per scene. Private to the parser module.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "llmbt/map/semantic_map.hpp"

namespace llmbt::parser {

enum class Role { Target, Destination, Location };
std::optional<Role> role_from_string(std::string_view token);

// A template as literal text and `{name}` placeholders.
struct Segment {
  bool placeholder = false;
  std::string text;  // the literal, or the placeholder's name
};

struct StepTemplate {
  std::string id;
  std::vector<Segment> segments;
  bool held_out = false;
};

struct ListMarker {
  std::string text;
  std::vector<Segment> segments;
  bool held_out = false;
};

struct ActionSpec {
  std::string id;     // its key under `actions:`, what plans name
  std::string lemma;  // what it means: pick, place, move_to, open (the key unless `lemma:`)
  std::vector<std::string> verbs;
  std::map<Role, std::vector<std::string>> roles;  // role -> entity kinds
  std::vector<StepTemplate> templates;
};

// How one entity can be named: an optional determiner (labeled O) and the name's words.
struct Phrase {
  std::string determiner;
  std::string words;
};

struct SceneSpec {
  map::SemanticMap map;
  std::vector<std::vector<std::string>> plans;         // action lemmas
  std::map<std::string, std::vector<Phrase>> phrases;  // entity id -> phrases naming it alone
};

struct CorpusSpec {
  std::vector<std::string> determiners;
  std::vector<std::string> pronouns;
  std::vector<std::string> plural_pronouns;        // for a group of targets ("them")
  std::vector<std::string> conjunctions;           // between two targets ("and")
  std::vector<std::string> joiners;                // between two steps on one line (", then")
  std::vector<std::string> connectors;             // before a step in prose ("After that,")
  std::vector<std::vector<Segment>> asides;        // lines between steps, over {object}; all O
  std::vector<std::string> step_endings;           // after a step, naming nothing (all O)
  std::vector<std::vector<Segment>> explanations;  // reasoning lines, over {object} {location}
  std::vector<std::string> subjects;               // before a step in prose ("the robot should")
  std::vector<std::string> unknown_verbs;          // actions no robot here knows (labeled B-Action)
  std::vector<std::string> unknown_objects;        // names no scene has (labeled as targets)
  std::vector<std::string> preambles;
  std::vector<std::string> closings;
  std::vector<ListMarker> markers;
  // Composed markers: an opening, the step number (digits, a letter or a roman numeral) and a
  // closing; or a bullet. None may spell a held-out marker.
  std::vector<std::string> marker_openings, marker_closings, bullets, number_words;
  std::vector<std::string> step_prefixes;            // between a marker and the step ("I'll")
  std::vector<std::string> gerund_openers;           // prose in gerunds: "Start by picking ...",
  std::vector<std::string> gerund_connectors;        // "... then placing ..."
  std::vector<std::vector<Segment>> header_markers;  // a line above each step, over {n}
  std::vector<ActionSpec> actions;
  int max_tasks = 1;
  std::vector<SceneSpec> scenes;

  const ActionSpec& action(const std::string& id) const;
};

// Throws InputError(path, line, reason) for a bad spec, and the map's InputError for a bad map.
CorpusSpec read_corpus_spec(const std::string& path, const std::string& data_dir);

}  // namespace llmbt::parser
