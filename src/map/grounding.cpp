#include "llmbt/map/grounding.hpp"

#include <algorithm>
#include <cctype>

namespace llmbt::map {
namespace {

// Lower-case words of a text; punctuation and `_` separate words.
std::vector<std::string> words_of(std::string_view text) {
  std::vector<std::string> out;
  std::string word;
  for (char c : text) {
    if (std::isalnum(static_cast<unsigned char>(c))) {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!word.empty()) {
      out.push_back(std::move(word));
      word.clear();
    }
  }
  if (!word.empty()) out.push_back(std::move(word));
  return out;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

std::set<std::string> descriptors(const Object& o) {
  std::set<std::string> d;
  for (const std::string* text : {&o.id, &o.name, &o.color, &o.shape})
    for (auto& w : words_of(*text)) d.insert(std::move(w));
  if (o.category)
    for (auto& w : words_of(*o.category)) d.insert(std::move(w));
  return d;
}

std::set<std::string> descriptors(const Location& l) {
  std::set<std::string> d;
  for (const std::string* text : {&l.id, &l.name})
    for (auto& w : words_of(*text)) d.insert(std::move(w));
  return d;
}

// The words but the ignored ones, save the last: "shelf A" ends in a letter, not an article.
std::vector<std::string> without_ignored(std::vector<std::string> words,
                                         const std::set<std::string>& ignored) {
  std::vector<std::string> kept;
  for (std::size_t i = 0; i < words.size(); ++i)
    if (!ignored.count(words[i]) || (i + 1 == words.size() && i > 0))
      kept.push_back(std::move(words[i]));
  return kept;
}

// Entities whose id or name is exactly the phrase (both without the ignored words).
std::vector<std::string> named(const SemanticMap& m, const std::string& text,
                               const std::set<std::string>& ignored) {
  auto significant = [&](const std::string& s) {
    return joined(without_ignored(words_of(s), ignored));
  };
  std::vector<std::string> by_id, by_name;
  auto check = [&](const auto& e) {
    if (significant(e.id) == text) by_id.push_back(e.id);
    if (significant(e.name) == text) by_name.push_back(e.id);
  };
  for (const auto& o : m.objects) check(o);
  for (const auto& l : m.locations) check(l);
  return by_id.empty() ? by_name : by_id;
}

bool is_number(const std::string& w) {
  return !w.empty() &&
         std::all_of(w.begin(), w.end(), [](unsigned char c) { return std::isdigit(c); });
}

// Each number with the word before it: "position 2 of layer 4" -> position 2, layer 4.
std::set<std::pair<std::string, std::string>> numbered(const std::vector<std::string>& words) {
  std::set<std::pair<std::string, std::string>> pairs;
  for (std::size_t i = 1; i < words.size(); ++i)
    if (is_number(words[i]) && !is_number(words[i - 1])) pairs.emplace(words[i - 1], words[i]);
  return pairs;
}

// Entities whose descriptive words contain every word of the phrase, and whose id or name
// number each thing the phrase numbers as it does ("position 2 of layer 4" is no "position 4
// of layer 2"; "layer 2 position 4" is).
std::vector<std::string> described(const SemanticMap& m, const std::vector<std::string>& phrase) {
  const auto pairs = numbered(phrase);
  std::vector<std::string> ids;
  auto covers = [&](const std::set<std::string>& d, const auto& e) {
    if (!std::all_of(phrase.begin(), phrase.end(), [&](const auto& w) { return d.count(w); }))
      return false;
    auto own = numbered(words_of(e.name));
    own.merge(numbered(words_of(e.id)));
    return std::all_of(pairs.begin(), pairs.end(), [&](const auto& p) { return own.count(p); });
  };
  for (const auto& o : m.objects)
    if (covers(descriptors(o), o)) ids.push_back(o.id);
  for (const auto& l : m.locations)
    if (covers(descriptors(l), l)) ids.push_back(l.id);
  return ids;
}

}  // namespace

std::vector<std::string> ground(const SemanticMap& map, std::string_view phrase,
                                const GroundingWords& words) {
  std::vector<std::string> kept = without_ignored(words_of(phrase), words.ignored);
  if (kept.empty()) return {};
  if (auto ids = named(map, joined(kept), words.ignored); !ids.empty()) return ids;

  // "X on Y": split at the first relation word with a grounded phrase after it.
  for (std::size_t i = 1; i + 1 < kept.size(); ++i) {
    if (!words.relations.count(kept[i])) continue;
    const auto at = kept.begin() + static_cast<std::ptrdiff_t>(i);
    const auto places = ground(map, joined({at + 1, kept.end()}), words);
    if (places.empty()) continue;
    std::vector<std::string> out;
    for (const auto& id : ground(map, joined({kept.begin(), at}), words))
      if (std::any_of(places.begin(), places.end(),
                      [&](const auto& p) { return p != id && within(map, id, p); }))
        out.push_back(id);
    return out;
  }
  return described(map, kept);
}

}  // namespace llmbt::map
