#pragma once
// The label mends shared by label_mends.cpp (passes over single labels, and mend_labels, which
// runs every pass) and span_mends.cpp (passes over spans and list items). Private to the parser.
#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "keyword_spec.hpp"
#include "keyword_steps.hpp"
#include "llmbt/map/semantic_map.hpp"
#include "llmbt/parser/label.hpp"

namespace llmbt::parser::mends {

inline constexpr std::size_t kLongestName = 8;  // words a name the tagger missed may take

// --- label_mends.cpp ---

// A label of a name: anything but O and B-Action.
bool is_name_label(Label l);
// Words of the map that name a thing by what it is (names, ids, shapes, categories).
std::set<std::string> naming_words(const map::SemanticMap& map);
// The words of a name the tagger left untagged that starts at word i; 0 when none does.
std::size_t untagged_name_at(const LabeledText& text, const std::vector<Label>& labels,
                             std::size_t i, const map::SemanticMap& map,
                             const std::set<std::string>& naming, const KeywordSpec& spec);
// Labels words [i, i + n) as the name they are; false when they are not one.
bool label_as_named(const LabeledText& text, const map::SemanticMap& map, const KeywordSpec& spec,
                    std::size_t i, std::size_t n, std::vector<Label>& labels);
// The I- label that continues a B- label.
Label inside(Label begin);

// --- span_mends.cpp: the passes mend_labels runs ---

void widen_to_map_names(const LabeledText& text, const map::SemanticMap& map,
                        const KeywordSpec& spec, std::vector<Label>& labels);
void names_across_spans(const LabeledText& text, const map::SemanticMap& map,
                        const std::set<std::string>& known, std::vector<Label>& labels);
void verbs_inside_names(const LabeledText& text, const map::SemanticMap& map,
                        const std::set<std::string>& known, std::vector<Label>& labels);
void spots_between(const LabeledText& text, const map::SemanticMap& map, const KeywordSpec& spec,
                   std::vector<Label>& labels);
void nouns_after_articles(const LabeledText& text, const std::set<std::string>& known,
                          const KeywordSpec& spec, std::vector<Label>& labels);
void subordinate_clauses(const LabeledText& text, const KeywordSpec& spec,
                         std::vector<Label>& labels);
void repeat_openings(const LabeledText& text, std::vector<Label>& labels,
                     std::vector<bool>& inferred, const KeywordSpec& spec);
std::vector<bool> missed_actions(const LabeledText& text, const std::vector<Label>& labels,
                                 const std::vector<bool>& names, const KeywordSpec& spec);
void list_item_verbs(const LabeledText& text, std::vector<Label>& labels,
                     std::vector<bool>& inferred, const KeywordSpec& spec);
void misspelt_item_verbs(const LabeledText& text, const std::set<std::string>& known,
                         std::vector<Label>& labels, std::vector<bool>& inferred,
                         const KeywordSpec& spec);
void reason_after_quote(const LabeledText& text, std::size_t item, std::vector<Label>& labels);
bool corrected_item_at(const LabeledText& text, std::size_t i, const KeywordSpec& spec);
void corrected_items(const LabeledText& text, const map::SemanticMap& map,
                     const std::set<std::string>& known, std::vector<Label>& labels,
                     std::vector<bool>& inferred, const KeywordSpec& spec);

}  // namespace llmbt::parser::mends
