#include "llmbt/reasoning/offline_writer.hpp"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <map>
#include <optional>
#include <set>

#include "../common/yaml_file.hpp"
#include "llmbt/error.hpp"

namespace llmbt::reasoning {

using Words = std::vector<std::string>;

struct OfflineWords {
  std::vector<Words> politeness, joiners, sentence_ends, destination_words, to_the_user;
  std::vector<Words> pronouns, part_of_words;
  std::vector<Words> user_subjects, user_fillers, user_prepositions;
  std::vector<std::pair<std::string, std::vector<Words>>> openings;  // kind -> phrases
  std::map<std::string, std::string> articles, steps, questions;
  std::string conjunction, within_word;
  std::string marks;  // the one-character joiners and sentence ends: tokens of their own
};

namespace {

const std::vector<std::string> kKinds{"deliver", "bring", "place", "pick", "open", "go"};

// Lower-case words (letters, digits, `'`, `_`; a typographic apostrophe is `'`), and each
// character of `marks` as a token of its own; any other character separates words.
Words tokens_of(const std::string& text, const std::string& marks) {
  Words out;
  std::string word;
  auto end_word = [&] {
    if (!word.empty()) out.push_back(std::move(word));
    word.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (text.compare(i, 3, "\u2019") == 0) {
      word += '\'';
      i += 2;
    } else if (std::isalnum(c) || c == '\'' || c == '_') {
      word += static_cast<char>(std::tolower(c));
    } else {
      end_word();
      if (marks.find(static_cast<char>(c)) != std::string::npos) out.emplace_back(1, text[i]);
    }
  }
  end_word();
  return out;
}

std::string joined(const Words& words, std::size_t from, std::size_t to) {
  std::string out;
  for (std::size_t i = from; i < to; ++i) out += (out.empty() ? "" : " ") + words[i];
  return out;
}
std::string joined(const Words& words) { return joined(words, 0, words.size()); }

// The number of words `phrase` takes at `at`, or 0 when the words there are not it.
std::size_t match(const Words& words, std::size_t at, const Words& phrase) {
  if (at + phrase.size() > words.size()) return 0;
  return std::equal(phrase.begin(), phrase.end(), words.begin() + static_cast<long>(at))
             ? phrase.size()
             : 0;
}

// The number of words the longest of `phrases` takes at `at`; 0 when none is there.
std::size_t longest(const Words& words, std::size_t at, const std::vector<Words>& phrases) {
  std::size_t best = 0;
  for (const Words& p : phrases) best = std::max(best, match(words, at, p));
  return best;
}

bool is_one_of(const std::string& word, const std::vector<Words>& phrases) {
  return longest(Words{word}, 0, phrases) == 1;
}

// The words split where one of `joiners` stands, without empty parts.
std::vector<Words> split_at(const Words& words, const std::vector<Words>& joiners) {
  std::vector<Words> parts(1);
  for (const std::string& w : words)
    if (!is_one_of(w, joiners))
      parts.back().push_back(w);
    else if (!parts.back().empty())
      parts.emplace_back();
  if (parts.back().empty()) parts.pop_back();
  return parts;
}

// What a phrase names: one id, or (id empty) the question to ask about it.
struct Grounded {
  std::string id, question;
};

// Steps, each a template of data/reasoning/offline.yaml's `steps` with its values, or (when
// `question` is set) the question to ask instead.
struct Written {
  std::vector<std::pair<std::string, std::map<std::string, std::string>>> lines;
  std::string question;
  std::vector<std::string> named = {};  // the objects the steps move, for "it" after them
};

// An object of a request and where it goes (nothing when the request does not say).
struct Item {
  Grounded object;
  std::optional<std::string> place;
};

// The objects of a request, or the question one of them raises.
struct Items {
  std::vector<Item> items;
  std::string question;
};

// What a request is read with: where the user is, and the objects the request before it
// moved ("grab the green block and put it on layer 2").
struct Context {
  std::optional<std::string> user_at;
  std::vector<std::string> named;
};

// One answer's reading of the user's words against the map.
class Reader {
 public:
  Reader(const OfflineWords& words, const map::GroundingWords& grounding,
         const map::SemanticMap& map);
  std::vector<Words> clauses(const std::string& text) const;
  std::vector<Words> requests_in(std::vector<Words> clauses) const;
  std::optional<Grounded> user_place(const Words& clause) const;
  std::string answer(const std::vector<Words>& requests,
                     const std::optional<Grounded>& user_at) const;

 private:
  std::pair<Words, bool> without(const Words& words, const std::vector<Words>& phrases) const;
  bool in_a_name(const Words& words, std::size_t at, std::size_t n) const;
  bool starts_a_clause(const Words& words, std::size_t at, bool after_joiner,
                       const Words& clause) const;
  bool opens(const Words& words, std::size_t at) const;
  std::optional<std::size_t> place_after_subject(const Words& words, std::size_t at) const;
  Written request(const Words& clause, const Context& context) const;
  Words with_referents(const Words& clause, const std::vector<std::string>& named) const;
  Written reading(const std::string& kind, const Words& rest, const Context& context) const;
  Written visits(const std::string& kind, const Words& rest) const;
  Written picks(const Words& rest, const Context& context) const;
  Written moves(const std::string& kind, const Words& rest, const Context& context) const;
  Items items_of(const std::string& kind, const Words& rest, const Context& context) const;
  Item item_of(const Words& item, bool description_first) const;
  std::string one_spot_question(const std::vector<Item>& items) const;
  Grounded ground(const std::string& phrase, bool objects) const;
  std::vector<std::string> part_of(const std::string& phrase) const;
  std::string name_of(const std::string& id) const;
  std::string listed(const std::vector<Item>& items) const;
  std::string question(const std::string& key,
                       const std::map<std::string, std::string>& values = {}) const;

  const OfflineWords& w_;
  const map::GroundingWords& grounding_;
  const map::SemanticMap& map_;
  std::vector<Words> names_;          // of every object (also with its color) and place
  std::set<std::string> name_words_;  // the words of names_
};

Reader::Reader(const OfflineWords& words, const map::GroundingWords& grounding,
               const map::SemanticMap& map)
    : w_(words), grounding_(grounding), map_(map) {
  for (const auto& o : map.objects) {
    names_.push_back(tokens_of(o.name, ""));
    names_.push_back(tokens_of(o.color + " " + o.name, ""));
  }
  for (const auto& l : map.locations) names_.push_back(tokens_of(l.name, ""));
  for (const Words& name : names_) name_words_.insert(name.begin(), name.end());
}

// The request's clauses, politeness dropped: split at sentence ends, before the user saying
// where they are, and before a request after a joiner ("open the fridge and bring me the
// milk") or after the user's place ("I'm at the desk bring me the milk").
std::vector<Words> Reader::clauses(const std::string& text) const {
  const Words tokens = without(tokens_of(text, w_.marks), w_.politeness).first;
  std::vector<Words> out(1);
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    std::size_t next = i;  // after the joiners from i on
    while (next < tokens.size() && is_one_of(tokens[next], w_.joiners)) ++next;
    if (is_one_of(tokens[i], w_.sentence_ends)) {
      out.emplace_back();
      continue;
    }
    if (next < tokens.size() && starts_a_clause(tokens, next, next > i, out.back())) {
      out.emplace_back();
      i = next;
    }
    out.back().push_back(tokens[i]);
  }
  std::vector<Words> kept;
  for (Words& clause : out) {  // "bring me the milk ," without the dangling joiner
    while (!clause.empty() && is_one_of(clause.back(), w_.joiners)) clause.pop_back();
    if (!clause.empty()) kept.push_back(std::move(clause));
  }
  return kept;
}

// The words without the phrases of a list (politeness, "for me") wherever they stand, unless
// part of a name; and whether one was there.
std::pair<Words, bool> Reader::without(const Words& words,
                                       const std::vector<Words>& phrases) const {
  Words out;
  bool found = false;
  for (std::size_t i = 0; i < words.size();) {
    const std::size_t n = longest(words, i, phrases);
    if (n > 0 && !in_a_name(words, i, n)) {
      found = true;
      i += n;
      // "take the bread, if you can, to ...": the commas around it go with it.
      if (!out.empty() && out.back() == "," && i < words.size() && words[i] == ",") {
        out.pop_back();
        ++i;
      }
    } else {
      out.push_back(words[i++]);
    }
  }
  return {out, found};
}

// Whether words [at, at + n) are part of a name the map has: with the word before or after
// them ("toy robot", "thank you card"), or as a whole name after a determiner ("the robot").
bool Reader::in_a_name(const Words& words, std::size_t at, std::size_t n) const {
  auto named = [&](std::size_t from, std::size_t to) {
    const auto first = words.begin() + static_cast<long>(from);
    const auto last = words.begin() + static_cast<long>(to);
    return std::any_of(names_.begin(), names_.end(), [&](const Words& name) {
      return std::search(name.begin(), name.end(), first, last) != name.end();
    });
  };
  if (at > 0 && named(at - 1, at + n)) return true;
  if (at + n < words.size() && named(at, at + n + 1)) return true;
  const Words phrase(words.begin() + static_cast<long>(at),
                     words.begin() + static_cast<long>(at + n));
  return at > 0 && grounding_.ignored.count(words[at - 1]) &&
         std::find(names_.begin(), names_.end(), phrase) != names_.end();
}

bool Reader::starts_a_clause(const Words& words, std::size_t at, bool after_joiner,
                             const Words& clause) const {
  if (place_after_subject(words, at)) return true;
  return (after_joiner || place_after_subject(clause, 0)) && opens(words, at);
}

// Whether a request opening ("bring me", "put") stands at `at`.
bool Reader::opens(const Words& words, std::size_t at) const {
  return std::any_of(w_.openings.begin(), w_.openings.end(),
                     [&](const auto& opening) { return longest(words, at, opening.second) > 0; });
}

// The clauses that ask for something: one that opens no request and names nothing the map
// has ("I'm hungry", "Snack time!") is passed over beside one that opens a request.
std::vector<Words> Reader::requests_in(std::vector<Words> clauses) const {
  if (std::none_of(clauses.begin(), clauses.end(), [&](const Words& c) { return opens(c, 0); }))
    return clauses;
  std::erase_if(clauses, [&](const Words& c) {
    return !opens(c, 0) &&
           std::none_of(c.begin(), c.end(), [&](const auto& w) { return name_words_.count(w); });
  });
  return clauses;
}

// "i'm sitting at the table" at `at`: where the place's name starts; nothing when the words
// there do not say where the user is.
std::optional<std::size_t> Reader::place_after_subject(const Words& words, std::size_t at) const {
  std::size_t n = longest(words, at, w_.user_subjects);
  if (n == 0) return std::nullopt;
  at += n;
  while ((n = longest(words, at, w_.user_fillers)) > 0) at += n;
  n = longest(words, at, w_.user_prepositions);
  if (n == 0 || at + n >= words.size()) return std::nullopt;
  return at + n;
}

// The place a clause says the user is at (or the question about it); nothing when the clause
// says something else.
std::optional<Grounded> Reader::user_place(const Words& clause) const {
  const auto from = place_after_subject(clause, 0);
  if (!from) return std::nullopt;
  Grounded place = ground(joined(clause, *from, clause.size()), false);
  // "I'm at the desk": things for the user go on its top, the one surface it has.
  std::vector<std::string> surfaces;
  for (const auto& l : map_.locations)
    if (l.parent == place.id && l.kind == map::LocationKind::Surface) surfaces.push_back(l.id);
  if (surfaces.size() == 1) place.id = surfaces.front();
  return place;
}

// The numbered steps of every request in turn, or the first question one of them raises. A
// step the one before it already wrote ("grab the milk and put it ...") is written once.
std::string Reader::answer(const std::vector<Words>& requests,
                           const std::optional<Grounded>& user_at) const {
  if (user_at && user_at->id.empty()) return user_at->question;
  if (requests.empty()) return question("unclear");
  Context context{user_at ? std::optional<std::string>(user_at->id) : std::nullopt, {}};
  std::string out, last;
  int n = 0;
  for (const Words& clause : requests) {
    const Written written = request(clause, context);
    if (!written.question.empty()) return written.question;
    for (const auto& [step, values] : written.lines) {
      const std::string line = fill(w_.steps.at(step), values);
      if (line != last) out += std::to_string(++n) + ". " + line + "\n";
      last = line;
    }
    context.named = written.named;
  }
  return out;
}

// The first reading of the clause's opening that gives steps, else the first question.
Written Reader::request(const Words& clause, const Context& context) const {
  const Words words = with_referents(clause, context.named);
  std::optional<Written> first;
  for (const auto& [kind, phrases] : w_.openings)
    for (const Words& phrase : phrases) {
      const std::size_t n = match(words, 0, phrase);
      if (n == 0 || n >= words.size()) continue;
      Written r = reading(kind, Words(words.begin() + static_cast<long>(n), words.end()), context);
      if (r.question.empty()) return r;
      if (!first) first = std::move(r);
    }
  return first ? *first : Written{{}, question("unclear")};
}

// The clause with "it" as the name of the last object the request before moved; "it" with
// nothing before it stays (and is asked about).
Words Reader::with_referents(const Words& clause, const std::vector<std::string>& named) const {
  Words out;
  for (std::size_t i = 0; i < clause.size(); ++i) {
    if (named.empty() || !is_one_of(clause[i], w_.pronouns)) {
      out.push_back(clause[i]);
      continue;
    }
    for (std::string& word : tokens_of(name_of(named.back()), "")) out.push_back(std::move(word));
  }
  return out;
}

Written Reader::reading(const std::string& kind, const Words& rest, const Context& context) const {
  if (kind == "open" || kind == "go") return visits(kind, rest);
  if (kind == "pick") return picks(rest, context);
  return moves(kind, rest, context);
}

// "open the fridge", "go to the kitchen": one step per place named.
Written Reader::visits(const std::string& kind, const Words& rest) const {
  Written out;
  for (const Words& phrase : split_at(without(rest, w_.to_the_user).first, w_.joiners)) {
    const Grounded place = ground(joined(phrase), false);
    if (place.id.empty()) return {{}, place.question};
    out.lines.push_back({kind, {{kind == "go" ? "location" : "target", name_of(place.id)}}});
  }
  return out;
}

// "take the coke": one object picked up; for several (one hand) where they go is asked. "grab
// the juice for me" brings it to the user.
Written Reader::picks(const Words& rest, const Context& context) const {
  if (without(rest, w_.to_the_user).second) return moves("deliver", rest, context);
  std::vector<Item> items;
  for (const Words& phrase : split_at(rest, w_.joiners)) {
    items.push_back({ground(joined(phrase), true), std::nullopt});
    if (items.back().object.id.empty()) return {{}, items.back().object.question};
  }
  if (items.size() > 1) return {{}, question("nowhere", {{"target", listed(items)}})};
  const std::string& id = items.front().object.id;
  return {{{"pick", {{"target", name_of(id)}}}}, "", {id}};
}

// "put the red block and the blue block on layer 2", "bring me the milk and the juice": each
// object picked up and placed in turn. An object without a place goes where the next one named
// goes, else (deliver, bring) to the user; two objects for one slot are asked about.
Written Reader::moves(const std::string& kind, const Words& rest, const Context& context) const {
  Items found = items_of(kind, rest, context);
  if (!found.question.empty()) return {{}, found.question};
  std::vector<Item>& items = found.items;
  std::optional<std::string> next = kind == "place" ? std::nullopt : context.user_at;
  std::vector<Item> nowhere;
  for (auto it = items.rbegin(); it != items.rend(); ++it) {
    if (!it->place) it->place = next;
    next = it->place;
    if (!next) nowhere.insert(nowhere.begin(), *it);
  }
  if (!nowhere.empty()) return {{}, question("nowhere", {{"target", listed(nowhere)}})};
  if (std::string q = one_spot_question(items); !q.empty()) return {{}, q};
  Written out;
  for (const Item& item : items) {
    out.lines.push_back({"pick", {{"target", name_of(item.object.id)}}});
    out.lines.push_back({"place", {{"destination", name_of(*item.place)}}});
    out.named.push_back(item.object.id);
  }
  return out;
}

// The objects the phrases between joiners name, each with the place it names; one said to be
// "for me" without a place goes to the user (asked where when nobody knows).
Items Reader::items_of(const std::string& kind, const Words& rest, const Context& context) const {
  Items out;
  for (const Words& phrase : split_at(rest, w_.joiners)) {
    const auto [words, to_user] = without(phrase, w_.to_the_user);
    if (words.empty()) continue;
    Item item = item_of(words, kind == "deliver");
    if (item.object.id.empty()) return {{}, item.object.question};
    if (to_user && !item.place && !context.user_at)
      return {{}, question("nowhere", {{"target", name_of(item.object.id)}})};
    if (to_user && !item.place) item.place = context.user_at;
    out.items.push_back(std::move(item));
  }
  return out;
}

// "the red block on layer 2": the object, and the place when a split at a destination word
// names both; a split that names neither asks ("put the ball on layer 2": which ball?); with
// no destination word the whole phrase is the object. With `description_first` a phrase that
// names one object is that object ("get me the juice in the fridge"), a split only otherwise
// ("I need the blue cylinder on position 3 of layer 2").
Item Reader::item_of(const Words& item, bool description_first) const {
  Grounded whole = ground(joined(item), true);
  if (description_first && !whole.id.empty()) return {whole, std::nullopt};
  std::string first_question;
  for (std::size_t i = 1; i + 1 < item.size(); ++i) {
    if (!is_one_of(item[i], w_.destination_words)) continue;
    const Grounded object = ground(joined(item, 0, i), true);
    const Grounded place = ground(joined(item, i + 1, item.size()), false);
    if (!object.id.empty() && !place.id.empty()) return {object, place.id};
    if (first_question.empty())
      first_question = object.id.empty() ? object.question : place.question;
  }
  if (!first_question.empty()) return {{"", first_question}, std::nullopt};
  return {whole, std::nullopt};
}

// The question when two objects are to go on one slot, which holds one; empty otherwise.
std::string Reader::one_spot_question(const std::vector<Item>& items) const {
  for (const Item& item : items) {
    const map::Location* place = map_.find_location(*item.place);
    if (!place || place->kind != map::LocationKind::Slot) continue;
    std::vector<Item> there;
    std::copy_if(items.begin(), items.end(), std::back_inserter(there),
                 [&](const Item& other) { return other.place == item.place; });
    if (there.size() > 1)
      return question("one_spot",
                      {{"destination", name_of(*item.place)}, {"targets", listed(there)}});
  }
  return "";
}

// One object (objects) or one place (!objects) for a phrase, or the question to ask.
Grounded Reader::ground(const std::string& phrase, bool objects) const {
  std::vector<std::string> ids = map::ground(map_, phrase, grounding_);
  std::erase_if(ids, [&](const auto& id) { return (map_.find_object(id) != nullptr) != objects; });
  if (ids.empty() && !objects) ids = part_of(phrase);
  if (ids.size() == 1) return {ids.front(), ""};
  if (ids.empty()) return {"", question("missing", {{"phrase", phrase}})};
  std::string options;
  for (const auto& id : ids) {
    const auto* o = map_.find_object(id);
    const std::string name = o ? o->color + " " + o->name : map_.find_location(id)->name;
    options += (options.empty() ? "" : ", ") + name + " (" + id + ")";
  }
  return {"", question("ambiguous", {{"options", options}})};
}

// "the kitchen counter", "layer 3 of the shelf": the one place named with what it is part of
// (which map::ground does not read), found as "counter in the kitchen", "layer 3 in the shelf".
std::vector<std::string> Reader::part_of(const std::string& phrase) const {
  const Words words = tokens_of(phrase, "");
  for (std::size_t k = 1; k < words.size(); ++k) {
    const bool of = is_one_of(words[k], w_.part_of_words);
    const std::string part = of ? joined(words, 0, k) : joined(words, k, words.size());
    const std::string whole = of ? joined(words, k + 1, words.size()) : joined(words, 0, k);
    std::vector<std::string> ids =
        map::ground(map_, part + " " + w_.within_word + " " + whole, grounding_);
    std::erase_if(ids, [&](const auto& id) { return map_.find_object(id) != nullptr; });
    if (ids.size() == 1) return ids;
  }
  return {};
}

// A name that grounds to exactly `id` again, for the parser to read back.
std::string Reader::name_of(const std::string& id) const {
  std::vector<std::string> tries;
  if (const auto* o = map_.find_object(id))
    tries = {"the " + o->name, "the " + o->color + " " + o->name};
  else if (const auto* l = map_.find_location(id); l) {
    const auto article = w_.articles.find(map::to_string(l->kind));
    tries = {(article != w_.articles.end() ? article->second : "") + l->name};
  }
  for (const auto& t : tries)
    if (map::ground(map_, t, grounding_) == std::vector<std::string>{id}) return t;
  std::string spaced = id;
  std::replace(spaced.begin(), spaced.end(), '_', ' ');
  return spaced;
}

// "the milk, the juice and the coke"
std::string Reader::listed(const std::vector<Item>& items) const {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i)
    out += (i == 0                  ? ""
            : i + 1 == items.size() ? " " + w_.conjunction + " "
                                    : ", ") +
           name_of(items[i].object.id);
  return out;
}

std::string Reader::question(const std::string& key,
                             const std::map<std::string, std::string>& values) const {
  return "QUESTION: " + fill(w_.questions.at(key), values);
}

// What the user said: the request, then each answer to a question.
std::vector<std::string> user_turns(const Conversation& conversation) {
  std::vector<std::string> out{conversation.request};
  for (const Turn& t : conversation.turns)
    if (t.kind == Turn::Kind::UserAnswer) out.push_back(t.text);
  return out;
}

// data/reasoning/offline.yaml; InputError (file:line) for what is missing or malformed.
class WordFile {
 public:
  explicit WordFile(std::string path)
      : path_(std::move(path)), root_(detail::read_yaml_file(path_)) {
    if (!root_.IsMap()) fail(root_, "must be a mapping");
  }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    throw InputError(path_, at.Mark().line + 1, what);
  }
  const YAML::Node& root() const { return root_; }
  YAML::Node mapping(const YAML::Node& parent, const std::string& key) const {
    if (!parent[key] || !parent[key].IsMap()) fail(parent, "'" + key + "' must be a mapping");
    return parent[key];
  }
  std::map<std::string, std::string> texts(const std::string& key,
                                           const std::vector<std::string>& required) const {
    auto m = mapping(root_, key).as<std::map<std::string, std::string>>();
    for (const auto& r : required)
      if (!m.count(r)) fail(root_[key], "'" + key + "' lacks '" + r + "'");
    return m;
  }
  std::string word(const std::string& key) const {
    if (!root_[key] || !root_[key].IsScalar()) fail(root_, "'" + key + "' must be a word");
    return root_[key].as<std::string>();
  }
  // The one-character entries of the lists, as tokens_of's marks.
  std::string marks(const std::vector<std::string>& keys) const {
    std::string out;
    for (const auto& key : keys)
      for (const auto& m : detail::read_strings(root_, key, path_))
        if (m.size() == 1 && !std::isalnum(static_cast<unsigned char>(m[0]))) out += m;
    return out;
  }
  std::vector<Words> phrases(const YAML::Node& parent, const std::string& key,
                             const std::string& marks) const {
    std::vector<Words> out;
    for (const auto& p : detail::read_strings(parent, key, path_)) {
      out.push_back(tokens_of(p, marks));
      if (out.back().empty()) fail(parent[key], "'" + key + "' has an empty phrase");
    }
    return out;
  }

 private:
  std::string path_;
  YAML::Node root_;
};

OfflineWords read_words(const std::string& path) {
  const WordFile file(path);
  OfflineWords w;
  w.marks = file.marks({"joiners", "sentence_ends"});
  auto phrases = [&](const YAML::Node& parent, const std::string& key) {
    return file.phrases(parent, key, w.marks);
  };
  auto words = [&](const std::string& key) {
    std::vector<Words> out = phrases(file.root(), key);
    for (const Words& word : out)
      if (word.size() != 1) file.fail(file.root()[key], "'" + key + "' must be single words");
    return out;
  };
  w.politeness = phrases(file.root(), "politeness");
  w.joiners = words("joiners");
  w.sentence_ends = words("sentence_ends");
  w.destination_words = words("destination_words");
  w.to_the_user = phrases(file.root(), "to_the_user");
  w.pronouns = words("pronouns");
  w.part_of_words = words("part_of_words");
  const YAML::Node user = file.mapping(file.root(), "user_place");
  w.user_subjects = phrases(user, "subjects");
  w.user_fillers = phrases(user, "fillers");
  w.user_prepositions = phrases(user, "prepositions");
  const YAML::Node openings = file.mapping(file.root(), "openings");
  for (const auto& kind : kKinds) w.openings.emplace_back(kind, phrases(openings, kind));
  w.articles = file.texts("articles", {});
  w.steps = file.texts("steps", {"pick", "place", "open", "go"});
  w.questions = file.texts("questions", {"unclear", "ambiguous", "missing", "nowhere", "one_spot"});
  w.conjunction = file.word("conjunction");
  w.within_word = file.word("within_word");
  return w;
}

}  // namespace

OfflineStepWriter::OfflineStepWriter(const std::string& words_path, map::GroundingWords grounding,
                                     UserPlaces user_places)
    : words_(std::make_unique<OfflineWords>(read_words(words_path))),
      grounding_(std::move(grounding)),
      user_places_(std::move(user_places)) {}

OfflineStepWriter::~OfflineStepWriter() = default;

// Where the user is: the place they last said they are at, else the scene's (users.yaml). The
// request: the clauses of the latest turn that asks for something, so an answer that only says
// where the user is ("I'm at the table") completes the request before it.
std::string OfflineStepWriter::write(const Conversation& conversation,
                                     const map::SemanticMap& map) const {
  const Reader reader(*words_, grounding_, map);
  std::optional<Grounded> user_at;
  if (const auto user = user_places_.find(map.scene); user != user_places_.end())
    user_at = Grounded{user->second, ""};
  std::vector<Words> requests;
  for (const std::string& text : user_turns(conversation)) {
    std::vector<Words> asked;
    for (Words& clause : reader.clauses(text)) {
      if (auto place = reader.user_place(clause))
        user_at = std::move(place);
      else
        asked.push_back(std::move(clause));
    }
    if (!asked.empty()) requests = reader.requests_in(std::move(asked));
  }
  return reader.answer(requests, user_at);
}

}  // namespace llmbt::reasoning
