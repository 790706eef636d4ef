// Grounding a step's phrases: which ids a phrase names in the steps' world, narrowed by all
// the answer says about them ("the cube" after "the blue cube", "the ball on the table"),
// and the errors when none or several fit. StepReader's members; private to the parser module.
#include <algorithm>

#include "../common/text.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/grounding.hpp"
#include "llmbt/parser/wordpiece.hpp"
#include "step_reader.hpp"

namespace llmbt::parser {
namespace {

using detail::lower;

constexpr std::size_t kLongestPlace = 8;  // words of a place named after a target

}  // namespace

// "the milk on" -> "the milk", "on position 1" -> "position 1", "the chips for me" -> "the
// chips": relations at a phrase's edge, ignored words at its end and politeness belong to no
// name.
std::string StepReader::trimmed(std::string phrase) const {
  for (bool more = true; more;) {
    more = false;
    for (const std::string& polite : spec_.politeness)
      if (phrase.size() > polite.size() && lower(phrase).ends_with(" " + polite)) {
        phrase.erase(phrase.size() - polite.size() - 1);
        more = true;
      }
    if (const std::size_t space = phrase.rfind(' '); space != std::string::npos) {
      const std::string last = lower(phrase.substr(space + 1));
      // "shelf A", "slot 3 of shelf a": a letter that ends a name of the map is no article.
      const bool letter =
          last.size() == 1 && (std::isupper(static_cast<unsigned char>(phrase.back())) != 0 ||
                               is_exact_name(map_, phrase));
      if (spec_.words.relations.count(last) || spec_.step_joiners.count(last) ||
          (spec_.words.ignored.count(last) && !letter)) {
        phrase.erase(space);
        more = true;
      }
    }
  }
  for (std::size_t space; (space = phrase.find(' ')) != std::string::npos &&
                          spec_.words.relations.count(lower(phrase.substr(0, space)));)
    phrase.erase(0, space + 1);
  return phrase;
}

// Which of several things a phrase means, by what the answer and the steps so far say; the ids
// unchanged when nothing does.
// Of `ids`, those whose name holds every word of `phrase` (ignored words aside) at least as
// often as the phrase does.
std::vector<std::string> StepReader::named_as_often(const std::vector<std::string>& ids,
                                                    const std::string& phrase) const {
  std::vector<std::string> words;
  for (auto& w : basic_tokenize(phrase))
    if (!spec_.words.ignored.count(w)) words.push_back(std::move(w));
  std::vector<std::string> out;
  for (const auto& id : ids) {
    const map::Location* l = state_.world.find_location(id);
    const map::Object* o = state_.world.find_object(id);
    const auto name = basic_tokenize(l ? l->name : o ? o->name : id);
    if (std::all_of(words.begin(), words.end(), [&](const auto& w) {
          return std::count(words.begin(), words.end(), w) <=
                 std::count(name.begin(), name.end(), w);
        }))
      out.push_back(id);
  }
  return out;
}

namespace {

// The ids of `ids` that are also in `fits`, in the order of `ids`.
std::vector<std::string> only(const std::vector<std::string>& ids,
                              const std::vector<std::string>& fits) {
  std::vector<std::string> out;
  for (const auto& id : ids)
    if (contains(fits, id)) out.push_back(id);
  return out;
}

}  // namespace

// "the block (object 4)", "the vial (the blue one)", "the red block (the one on layer 1)".
std::vector<std::string> StepReader::by_apposition(const std::vector<std::string>& ids,
                                                   const StepPhrase& phrase) const {
  // The id or name in brackets.
  if (auto said = only(ids, map::ground(state_.world, phrase.apposition, spec_.words));
      said.size() == 1)
    return said;
  // The words in brackets that tell the candidates apart, up to a relation ("the one on layer
  // 1" says where, not which by name; a number is no color).
  std::vector<std::string> fit = ids;
  for (const auto& w : basic_tokenize(phrase.apposition)) {
    if (spec_.words.relations.count(w) || spec_.sources.count(w)) break;
    if (is_number(w)) continue;
    std::vector<std::string> with;
    for (const auto& id : fit)
      if (describes(id, w)) with.push_back(id);
    if (!with.empty()) fit = std::move(with);
  }
  if (fit.size() == 1) return fit;
  // Where the bracket says it stands.
  const auto words = basic_tokenize(phrase.apposition);
  const auto relation = std::find_if(words.begin(), words.end(), [&](const auto& w) {
    return spec_.words.relations.count(w) > 0;
  });
  if (relation == words.end()) return {};
  return only(
      ids, map::ground(state_.world, trimmed(phrase.text) + " " + joined({relation, words.end()}),
                       spec_.words));
}

// "Open the case": the display case, not "position 1 of the display case" — a phrase names the
// things whose head word (the last before "of") is its last word.
std::vector<std::string> StepReader::by_head_word(const std::vector<std::string>& ids,
                                                  const StepPhrase& phrase) const {
  const auto words = basic_tokenize(trimmed(phrase.text));
  if (words.empty()) return {};
  auto head = [](std::vector<std::string> name) {
    name.erase(std::find(name.begin(), name.end(), "of"), name.end());
    while (!name.empty() && is_number(name.back())) name.pop_back();
    return name.empty() ? std::string() : name.back();
  };
  std::vector<std::string> headed;
  for (const auto& id : ids) {
    const map::Location* l = state_.world.find_location(id);
    const map::Object* o = state_.world.find_object(id);
    if (head(basic_tokenize(l ? l->name : o ? o->name : id)) == words.back()) headed.push_back(id);
  }
  return headed;
}

// "the blue cube from position 2", "at position 31", "on layer 3": where it stands now, unless
// those words say where it goes; "the block sitting on position 1", "the cup that is on the
// table": past how it stands.
std::vector<std::string> StepReader::by_where_it_stands(const std::vector<std::string>& ids,
                                                        const StepPhrase& phrase,
                                                        const atl::Atom& condition) const {
  std::size_t at = phrase.end;
  constexpr std::size_t kShortestParticiple = 5;  // "lying"
  while (at + 1 < text_.words.size() && text_.sentences[at] == text_.sentences[phrase.first] &&
         (spec_.states.count(text_.lower(at)) || spec_.subjects.count(text_.lower(at)) ||
          (text_.lower(at).size() >= kShortestParticiple &&
           std::any_of(spec_.participles.begin(), spec_.participles.end(),
                       [&](const auto& e) { return text_.lower(at).ends_with(e); }))))
    ++at;
  if (at + 1 < text_.words.size() && text_.sentences[at] == text_.sentences[phrase.first]) {
    const std::string relation = text_.lower(at);
    const bool source = spec_.sources.count(relation) > 0;
    if (source || (spec_.words.relations.count(relation) && !uses(condition, "destination"))) {
      std::string place;
      for (std::size_t i = at + 1;
           i < text_.words.size() && i - at <= kLongestPlace &&
           text_.sentences[i] == text_.sentences[at] && has_alnum(text_.words[i]);
           ++i) {
        place += " " + text_.words[i];
        // "the blue block on the top layer of the shelf": an ordinal place says where too.
        auto where = map::ground(state_.world, place, spec_.words);
        if (where.size() != 1) where = ordinal_place(place);
        if (where.size() != 1 || map_.find_object(where.front())) continue;
        std::vector<std::string> inside;
        for (const auto& id : ids)
          if (map::within(state_.world, id, where.front())) inside.push_back(id);
        if (inside.size() == 1) return inside;
      }
    }
  }
  return {};
}

// A place the condition does not use: "grasp the blue block on layer 3" tagged as target "blue
// block" and location (or destination) "layer 3". For a thing, not a place after "to": that is
// where it goes ("move the flower from the bucket to the sales counter" with the counter tagged
// as a location).
std::vector<std::string> StepReader::by_other_place(const StepPhrase& phrase,
                                                    const StepKeywords& step,
                                                    const atl::Atom& condition) const {
  const auto targets = step.spans.find("target");
  const bool of_target = targets != step.spans.end() &&
                         std::any_of(targets->second.begin(), targets->second.end(),
                                     [&](const StepPhrase& t) { return t.first == phrase.first; });
  for (const char* role : {"location", "destination"})
    if (!uses(condition, role) && step.spans.count(role) &&
        !(of_target && preceded_by(text_, step.spans.at(role).front().first, spec_, "to"))) {
      auto on = map::ground(state_.world,
                            trimmed(phrase.text) + " on " + step.spans.at(role).front().text,
                            spec_.words);
      if (on.size() == 1) return on;
    }
  return {};
}

// "the cube" after a step named "the blue cube": the one the steps named, when the phrase ends
// in a word of its name or shape ("the blue one" shortens no name) and the step does not say it
// means another ("grab the block as well").
std::vector<std::string> StepReader::by_earlier_mention(const std::vector<std::string>& ids,
                                                        const StepPhrase& phrase,
                                                        const StepKeywords& step,
                                                        const atl::Atom& condition) const {
  auto says_another = [&] {
    for (std::size_t i = step.word;
         i < text_.words.size() && text_.sentences[i] == text_.sentences[step.word]; ++i)
      for (const std::string& other : spec_.others) {
        const auto words = basic_tokenize(other);
        std::size_t n = 0;
        while (n < words.size() && i + n < text_.words.size() && text_.lower(i + n) == words[n])
          ++n;
        if (!words.empty() && n == words.size()) return true;
      }
    return false;
  };
  // Nor does "Pick up the block" after the green block was put down mean that one again.
  auto put_down = [&](const std::string& id) {
    return condition.name == spec_.in_hand &&
           std::any_of(result_.goals.begin(), result_.goals.end(), [&](const Goal& g) {
             return g.target == id && g.condition.name != spec_.in_hand;
           });
  };
  if (auto named = only(ids, state_.mentioned);
      named.size() == 1 && !says_another() && !put_down(named.front())) {
    const auto words = basic_tokenize(trimmed(phrase.text));
    const map::Object* o = state_.world.find_object(named.front());
    const auto name = basic_tokenize(o ? o->name + " " + o->shape : named.front());
    if (!words.empty() && contains(name, words.back())) return named;
  }
  return {};
}

// The rules below, in order; the first that leaves one id decides.
std::vector<std::string> StepReader::narrowed(std::vector<std::string> ids,
                                              const StepPhrase& phrase, const StepKeywords& step,
                                              const atl::Atom& condition) const {
  if (!phrase.apposition.empty())
    if (auto one = by_apposition(ids, phrase); one.size() == 1) return one;
  // "Place the blue cube on position 14" after picking one: the one in hand.
  if (state_.held && condition.name != spec_.in_hand && contains(ids, *state_.held))
    return {*state_.held};
  // "layer 2 position 2": the one whose name holds each word as often as the phrase does
  // (position 2 of layer 2, not position 1 of layer 2).
  if (auto one = named_as_often(ids, trimmed(phrase.text)); one.size() == 1) return one;
  if (auto one = by_head_word(ids, phrase); one.size() == 1) return one;
  if (auto one = by_where_it_stands(ids, phrase, condition); one.size() == 1) return one;
  if (auto one = by_other_place(phrase, step, condition); one.size() == 1) return one;
  if (auto one = by_earlier_mention(ids, phrase, step, condition); one.size() == 1) return one;
  return ids;
}

// Whether every word of a phrase is a word of an object's id, name, color, shape or category.
bool StepReader::describes(const std::string& id, const std::string& phrase) const {
  const map::Object* o = map_.find_object(id);
  if (!o) return false;
  std::set<std::string> words;
  for (const std::string* t : {&o->id, &o->name, &o->color, &o->shape})
    for (auto& w : basic_tokenize(*t)) words.insert(std::move(w));
  if (o->category)
    for (auto& w : basic_tokenize(*o->category)) words.insert(std::move(w));
  bool any = false;
  for (const auto& w : basic_tokenize(trimmed(phrase))) {
    if (spec_.words.ignored.count(w)) continue;
    if (!words.count(w)) return false;
    any = true;
  }
  return any;
}

std::string StepReader::describe(const std::string& id) const {
  if (const auto* o = map_.find_object(id)) return o->color + " " + o->name + " (" + id + ")";
  const auto* l = map_.find_location(id);
  return (l ? l->name : id) + " (" + id + ")";
}

// "both wire spools", "the two balls", "all cups": the things a group word or a plural name
// names, as many as the group word says; none when the phrase names no group so.
std::vector<std::string> StepReader::group_named(const std::string& phrase) const {
  auto words = basic_tokenize(phrase);
  std::erase_if(words, [&](const auto& w) { return spec_.words.ignored.count(w) > 0; });
  if (words.empty()) return {};
  const auto group = spec_.group_words.find(words.front());
  if (group != spec_.group_words.end()) words.erase(words.begin());
  if (words.empty() || known_.count(words.back())) {
    if (group == spec_.group_words.end() || words.empty()) return {};
  } else {
    std::string& head = words.back();  // "spools" -> "spool"
    const std::string plural = head;
    for (const auto& [ending, singular] : spec_.plural_endings)
      if (head == plural && plural.size() > ending.size() + 2 && plural.ends_with(ending) &&
          known_.count(plural.substr(0, plural.size() - ending.size()) + singular))
        head = plural.substr(0, plural.size() - ending.size()) + singular;
    if (head == plural) return {};
  }
  auto ids = map::ground(state_.world, joined(words), spec_.words);
  const bool objects =
      std::all_of(ids.begin(), ids.end(), [&](const auto& id) { return map_.find_object(id); });
  const int wanted = group == spec_.group_words.end() ? 0 : group->second;
  if (!objects || ids.size() < 2 || (wanted > 0 && ids.size() != static_cast<std::size_t>(wanted)))
    return {};
  return ids;
}

bool StepReader::names_a_group(const StepKeywords& step) const {
  const auto targets = step.spans.find("target");
  return targets != step.spans.end() &&
         std::any_of(targets->second.begin(), targets->second.end(),
                     [&](const StepPhrase& p) { return !group_named(trimmed(p.text)).empty(); });
}

// One id per phrase (several for "them"), or none with an error saying why.
std::vector<std::string> StepReader::ground(const StepPhrase& phrase, bool target,
                                            const StepKeywords& step, const atl::Atom& condition,
                                            const std::string& where) {
  // "it flat", "them down": a pronoun and words that name nothing is the pronoun.
  const std::string word = is_pronoun(first_word(phrase.text), spec_) &&
                                   map::ground(state_.world, phrase.text, spec_.words).empty()
                               ? first_word(phrase.text)
                               : lower(phrase.text);
  if (!target && state_.last_place_lacking && spec_.place_pronouns.count(word)) {
    result_.errors.push_back(where + ": '" + phrase.text + "' refers to what the map lacks");
    return {};
  }
  if (target && is_pronoun(word, spec_)) {
    if (state_.last_unknown) {
      result_.errors.push_back(where + ": '" + phrase.text + "' refers to what the map lacks");
      return {};
    }
    // "Pick up the ice cream. Open the chiller. Place it on position 3": what the hand holds.
    if (state_.held && uses(condition, "destination") && !spec_.plural_pronouns.count(word))
      return {*state_.held};
    // "Go to the cupboard and open it": with no thing named yet, the place.
    if (state_.last_targets.empty() && state_.last_place) return {*state_.last_place};
    if (state_.last_targets.empty())
      result_.errors.push_back(where + ": '" + phrase.text + "' refers to nothing yet");
    if (state_.last_targets.empty() || spec_.plural_pronouns.count(word))
      return state_.last_targets;
    // "Put the tea on the shelf. Go to the fridge and open it": the place gone to since, when
    // the step can act on a place and the thing is in none it could mean.
    const std::string id = container_of(state_.last_targets.back(), condition);
    if (state_.went_since_target && state_.last_place && map_.find_object(id) &&
        fits_target(*state_.last_place, condition))
      return {*state_.last_place};
    return {id};
  }
  // "Carry the can" while holding the soda can: the one in hand, even over a thing named so.
  if (target && state_.held && condition.name != spec_.in_hand &&
      describes(*state_.held, phrase.text))
    return {*state_.held};
  if (target)
    if (auto group = group_named(trimmed(phrase.text)); !group.empty()) return group;
  // "put it in the drawer below (drawer 2 of desk 1)": a bracket that is a name says which.
  if (!phrase.apposition.empty() && is_exact_name(map_, phrase.apposition) &&
      !is_exact_name(map_, trimmed(phrase.text)))
    if (auto named = map::ground(state_.world, phrase.apposition, spec_.words);
        named.size() == 1 && (map_.find_object(named.front()) != nullptr) == target)
      return named;
  auto ids = candidates(phrase.text);
  // "the middle of layer 3 (position_33)": what the brackets name when the words fit nothing.
  if (ids.empty() && !phrase.apposition.empty()) ids = candidates(phrase.apposition);
  if (ids.size() > 1) ids = narrowed(std::move(ids), phrase, step, condition);
  if (ids.empty()) {
    result_.errors.push_back(where + ": the map has nothing called '" + trimmed(phrase.text) + "'");
  } else if (ids.size() > 1) {
    std::string which;
    for (std::size_t i = 0; i < ids.size() && i < 4; ++i)
      which += (i ? ", " : "") + describe(ids[i]);
    if (ids.size() > 4) which += " and " + std::to_string(ids.size() - 4) + " more";
    result_.errors.push_back(where + ": '" + trimmed(phrase.text) + "' is ambiguous: " + which);
  }
  return ids.size() == 1 ? ids : std::vector<std::string>{};
}

// The step's targets; several ("the ball and the block") give one condition each.
bool StepReader::ground_targets(const StepKeywords& step, const atl::Atom& condition,
                                const std::string& where, std::vector<std::string>& targets) {
  bool grounded = true;
  const auto& phrases = step.spans.at("target");
  for (std::size_t i = 0; i < phrases.size(); ++i) {
    // "grab the cup and hold it": a pronoun after a name of the same step is that name.
    if (i > 0 && is_pronoun(first_word(phrases[i].text), spec_)) continue;
    // "take the juice out of the fridge": a further target of another kind (a place after an
    // object) is a place the tagger took for a target, not a second thing to act on.
    if (i > 0 && !targets.empty()) {
      const auto ids = map::ground(state_.world, phrases[i].text, spec_.words);
      if (ids.size() == 1 && (map_.find_object(ids.front()) == nullptr) !=
                                 (map_.find_object(targets.front()) == nullptr))
        continue;
    }
    const auto ids = ground(phrases[i], true, step, condition, where);
    grounded = grounded && !ids.empty();
    targets.insert(targets.end(), ids.begin(), ids.end());
  }
  // "(open it first) and put it on the counter": "it" that meant the container of the thing
  // named last still means that thing afterwards.
  const bool container_for_it = is_pronoun(first_word(phrases.front().text), spec_) &&
                                !state_.last_targets.empty() && targets.size() == 1 &&
                                targets.front() != state_.last_targets.back();
  if (grounded && !container_for_it) {
    state_.last_targets = targets;
    state_.went_since_target = false;
    // "open the dishwasher and put the whisk inside": a place acted on is the last place too.
    if (targets.size() == 1 && map_.find_location(targets.front()))
      state_.last_place = targets.front();
  }
  state_.last_unknown = !grounded;
  return grounded;
}

}  // namespace llmbt::parser
