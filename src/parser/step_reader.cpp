#include "step_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include "../common/text.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/grounding.hpp"
#include "llmbt/parser/wordpiece.hpp"

namespace llmbt::parser {
bool uses(const atl::Atom& condition, const std::string& role) {
  return std::count(condition.args.begin(), condition.args.end(), role) > 0;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

bool contains(const std::vector<std::string>& ids, const std::string& id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

StepReader::StepReader(const KeywordSpec& spec, const LabeledText& text,
                       const map::SemanticMap& map, const atl::Library& library,
                       ParseResult& result)
    : spec_(spec),
      text_(text),
      map_(map),
      library_(library),
      never_(library.unachievable_predicates()),
      known_(map_words(map)),
      result_(result),
      state_{map, std::nullopt, {}, false, {}, std::nullopt, false, false} {
  find_list_lines();
}

void StepReader::read(StepKeywords step, const std::string& where) {
  // "All set, the juice will be waiting at the bar.": below the list, past a blank line, a
  // verb that does not open its line tells what the list did.
  if (!step.corrects && closes_the_list(step) && !opens_line(step.word, true)) return;
  // "Got it, you want the red objects on layer 3. Here are the steps:": before the list, a
  // verb in another form than the spec's, one the tagger did not find ("so the cylinder goes
  // to position 1"), or one on a group ("I'll bring the snacks over") tells; it never asks.
  if (step.line < first_list_line() &&
      (step.inferred || !is_listed_verb(step.verb, spec_) || names_a_group(step)))
    return;
  const std::size_t errors_before = result_.errors.size();
  const StepState before = state_;
  // Any later step ends a transient condition, even one that turns out faulty.
  std::erase_if(result_.goals,
                [&](const Goal& g) { return spec_.transient.count(g.condition.name); });
  if (read_untagged(step, where)) {
    things_that_say_where(step);
    part_of_place(step);
    free_spot_in_place(step);
    place_pronoun(step);
    bool known = false;
    const atl::Atom* condition = condition_for(step, known);
    if (const std::string fixed = known ? "" : respelt_verb(step.verb); !fixed.empty()) {
      result_.notes.push_back("read '" + step.verb + "' as '" + fixed + "'");
      step.verb = fixed;
      condition = condition_for(step, known);
    }
    if (!known) {
      if (!tells_a_state(step))
        result_.errors.push_back(where + ": unknown action '" + step.verb + "'");
    } else if (condition) {
      // "Carry the chips to the sofa": a verb of carrying that also places, with words after
      // "to" the tagger left out and the map lacks, is no mere pick.
      if (const std::string lacking = untagged_destination(step, *condition); !lacking.empty()) {
        result_.errors.push_back(where + ": the map has nothing called '" + lacking + "'");
        state_.last_place_lacking = true;
      } else {
        read_condition(step, *condition, where);
      }
    } else if (!step.inferred || opens_line(step.word)) {
      // A verb we supplied that fits nothing was a word of prose, unless it opens its line.
      const std::string untagged = untagged_object(text_, step.word, spec_);
      if (const std::string lacking = untagged_place(step, true); !lacking.empty()) {
        result_.errors.push_back(where + ": the map has nothing called '" + lacking + "'");
        state_.last_place_lacking = true;
      } else if (!untagged.empty() && !step.spans.count("target")) {
        result_.errors.push_back(where + ": the map has nothing called '" + untagged + "'");
        state_.last_unknown = true;
      } else if (acts_on_a_thing(step) && !verb_uses(step.verb, "target", spec_)) {
        result_.errors.push_back(where + ": '" + step.verb + "' does not act on '" +
                                 trimmed(step.spans.at("target").front().text) + "'");
      } else {
        result_.errors.push_back(where + ": its keywords do not fill any of its conditions");
      }
    }
  }
  // A verb in another form than the spec's ("once it is holding the ball", "the robot got the
  // juice"), on a line that leads into the list ("so I'd store it in the fridge:") or before
  // the list ("I'll move the two round items ..."), tells instead of asking: when such a step
  // does not work out, it is no step.
  // So does any verb the spec does not know in the prose before the list ("Plan: ... and the
  // robot to wait by the desk").
  const bool narrates = (is_action_word(step.verb, spec_) &&
                         (!is_listed_verb(step.verb, spec_) || leads_into_list(step.word))) ||
                        step.line < first_list_line();
  if (narrates && result_.errors.size() > errors_before) {
    result_.errors.resize(errors_before);
    state_ = before;
  } else if (result_.errors.size() > errors_before) {
    drop_pick_of_failed_place(step);
  }
}

// "3. Pick up the red cylinder. 4. Place it on the conveyor belt." with no conveyor belt:
// the pick was for a place that failed, so it asks for nothing either; holding the cylinder
// at the end was never the task.
void StepReader::drop_pick_of_failed_place(const StepKeywords& step) {
  if (!state_.held || !verb_uses(step.verb, "destination", spec_)) return;
  if (const auto targets = step.spans.find("target"); targets != step.spans.end()) {
    const std::string& phrase = targets->second.front().text;
    if (!is_pronoun(first_word(phrase), spec_) && !describes(*state_.held, phrase)) return;
  }
  std::erase_if(result_.goals, [&](const Goal& g) {
    return g.condition.name == spec_.in_hand && g.target == state_.held;
  });
}

// "take the juice out of the fridge (open it first)": "it" for an object in a container (or
// taken out of one), for a condition whose target may be the container (Open), is the
// container; else `id`.
// The type the condition's target takes in the ATL, or null when it names none.
const atl::TypeSpec* StepReader::target_type(const atl::Atom& condition) const {
  const atl::Predicate* predicate = library_.find_predicate(condition.name);
  const auto role = std::find(condition.args.begin(), condition.args.end(), "target");
  if (!predicate || role == condition.args.end()) return nullptr;
  const auto at = static_cast<std::size_t>(role - condition.args.begin());
  return at < predicate->params.size() ? library_.find_type(predicate->params[at].type) : nullptr;
}

bool StepReader::fits_target(const std::string& id, const atl::Atom& condition) const {
  const atl::TypeSpec* type = target_type(condition);
  return !type || library_.is_of_type(id, *type, state_.world);
}

std::string StepReader::container_of(const std::string& id, const atl::Atom& condition) const {
  const atl::TypeSpec* type = target_type(condition);
  const map::Object* object = state_.world.find_object(id);
  if (!type || !object) return id;
  // Just taken into the hand: where the map had it.
  const map::Object* given = map_.find_object(id);
  std::optional<std::string> place = object->on || !given ? object->on : given->on;
  // Bounded by the map's depth: parents form no cycle (map::validate).
  for (std::size_t depth = 0; place && depth <= state_.world.locations.size(); ++depth) {
    const map::Location* l = state_.world.find_location(*place);
    if (!l) break;
    if (l->kind == map::LocationKind::Container)
      return library_.is_of_type(l->id, *type, state_.world) ? l->id : id;
    place = l->parent;
  }
  return id;
}

// "bring it to the counter and set it down there", "... and drop it in": a step that names no
// place but "there", or a relation with nothing after it, in its clause puts the thing on the
// last place named.
void StepReader::place_pronoun(StepKeywords& step) const {
  if ((!state_.last_place && !state_.last_place_lacking) || step.spans.count("destination") ||
      step.spans.count("location"))
    return;
  for (std::size_t i = step.word + 1;
       i < text_.words.size() && text_.sentences[i] == text_.sentences[step.word] &&
       !is_action_word(text_.words[i], spec_) && !spec_.clause_joiners.count(text_.lower(i));
       ++i) {
    // "drop it in": a relation with nothing after it in its clause means the last place too.
    const bool bare_relation =
        spec_.words.relations.count(text_.lower(i)) &&
        (i + 1 >= text_.words.size() || text_.sentences[i + 1] != text_.sentences[step.word] ||
         !has_alnum(text_.words[i + 1]) || spec_.clause_joiners.count(text_.lower(i + 1)));
    if (spec_.place_pronouns.count(text_.lower(i)) || bare_relation) {
      // "take it to the dining room and put it down there" with no dining room: there is
      // what the map lacks (ground says so).
      step.spans["destination"] = {
          {state_.last_place_lacking ? text_.lower(i) : *state_.last_place, i, i + 1, {}}};
      return;
    }
  }
}

// A step the tagger found no name in: the words after its verb name its target when the map
// grounds them ("grab the hot sauce"), "it"/"them" untagged is its target, and other words
// after a known verb are what the map lacks. False when the step is read no further.
bool StepReader::read_untagged(StepKeywords& step, const std::string& where) {
  if (step.spans.count("target")) return true;
  // "and place both on ...": a pronoun right after the verb (or its particle).
  std::size_t next = step.word + 1;
  while (next < text_.words.size() && spec_.particles.count(text_.lower(next))) ++next;
  if (next < text_.words.size() && text_.line_of(next) == step.line &&
      is_pronoun(text_.lower(next), spec_)) {
    step.spans["target"] = {{text_.lower(next), next, next + 1, {}}};
    return true;
  }
  const std::string untagged = untagged_object(text_, step.word, spec_);
  // "Move the beer from the bar to ...", "bring the chocolat to the top of the counter": with
  // the places tagged, words before them still name the thing, when they name one.
  std::size_t first = step.word + 1;
  while (first < text_.words.size() &&
         (spec_.particles.count(text_.lower(first)) ||
          spec_.words.ignored.count(text_.lower(first)) || text_.lower(first) == "to" ||
          text_.words[first] == "(" || text_.words[first] == "["))
    ++first;
  const auto ids = untagged.empty() ? std::vector<std::string>{} : candidates(untagged);
  const bool one_thing =
      ids.size() == 1 && map_.find_object(ids.front()) &&
      std::none_of(step.spans.begin(), step.spans.end(), [&](const auto& role) {
        return std::any_of(role.second.begin(), role.second.end(),
                           [&](const StepPhrase& p) { return p.first == first; });
      });
  // "bring the beer to the table" with no beer: the words before the places name what the map
  // lacks, the step is not on what the hand last held.
  std::size_t places = text_.words.size();
  for (const auto& [role, phrases] : step.spans)
    for (const StepPhrase& p : phrases) places = std::min(places, p.first);
  std::string thing;
  for (std::size_t i = first;
       i < places && text_.sentences[i] == text_.sentences[step.word] &&
       starts_with_letter(text_.words[i]) && !spec_.words.relations.count(text_.lower(i)) &&
       text_.lower(i) != "to";
       ++i)
    thing += (thing.empty() ? "" : " ") + text_.words[i];
  const bool after_article = first > 0 && spec_.articles.count(text_.lower(first - 1)) > 0;
  if (!step.spans.empty() && !thing.empty() && after_article &&
      verb_uses(step.verb, "target", spec_) && candidates(thing).empty() &&
      !known_.count(detail::lower(first_word(thing)))) {
    result_.errors.push_back(where + ": the map has nothing called '" + thing + "'");
    state_.last_unknown = true;
    return false;
  }
  if (!step.spans.empty() && (untagged.empty() || (!names_a_source(step) && !one_thing)))
    return true;
  if (!ids.empty()) {
    // A place is the step's location ("go to the trolley"); condition_for moves it where the
    // condition wants it ("open the cupboard").
    const bool places =
        std::none_of(ids.begin(), ids.end(), [&](const auto& id) { return map_.find_object(id); });
    step.spans[places ? "location" : "target"] = {{untagged, first, first, {}}};
    return true;
  }
  // A verb we supplied is a word of prose unless it opens its line ("5. Go to the sink.").
  // "fetch the sandwich and put it on ...": a later "it" means what the map lacks.
  if ((!step.inferred || opens_line(step.word)) && !untagged.empty() &&
      is_action_word(step.verb, spec_)) {
    result_.errors.push_back(where + ": the map has nothing called '" + untagged + "'");
    state_.last_unknown = true;
  }
  return false;
}

// For a condition without a destination, of a verb that also places things: the untagged
// words after "to" in the step's clause when they name nothing of the map, else "".
std::string StepReader::untagged_destination(const StepKeywords& step,
                                             const atl::Atom& condition) const {
  if (!uses(condition, "target") || uses(condition, "destination")) return "";
  return untagged_place(step, false);
}

// For a step of a verb that places things and names no place: the untagged words after "to"
// (or after any relation but a source, with `any_relation`) in its clause when they name
// nothing of the map ("place the yellow block in the bin"), else "".
std::string StepReader::untagged_place(const StepKeywords& step, bool any_relation) const {
  // "move the mug from table 3 to the dish kart": where it comes from is no place to put it.
  const auto location = step.spans.find("location");
  const bool source_only = location != step.spans.end() &&
                           std::all_of(location->second.begin(), location->second.end(),
                                       [&](const StepPhrase& p) { return is_source(p); });
  // "take the candy to the bedroom": after "to" and an article, a verb that only takes carries
  // it there ("collect the sphere to make room" says why).
  const bool only_takes = !verb_uses(step.verb, "destination", spec_);
  if (step.spans.count("destination") || (location != step.spans.end() && !source_only) ||
      (only_takes && any_relation))
    return "";
  auto tagged = [&](std::size_t i) {
    return std::any_of(step.spans.begin(), step.spans.end(), [&](const auto& role) {
      return std::any_of(role.second.begin(), role.second.end(),
                         [&](const StepPhrase& p) { return p.first <= i && i < p.end; });
    });
  };
  std::string words;
  bool after_to = false;
  for (std::size_t i = step.word + 1; i < text_.words.size() && text_.line_of(i) == step.line;
       ++i) {
    const std::string w = text_.lower(i);
    if (!has_alnum(w) || spec_.step_joiners.count(w) ||
        (after_to && (tagged(i) || is_action_word(w, spec_))))
      break;
    if (after_to && words.empty() && only_takes && !spec_.articles.count(w) &&
        !spec_.words.ignored.count(text_.lower(i - 1)))
      return "";
    if (after_to && !spec_.words.ignored.count(w)) words += (words.empty() ? "" : " ") + w;
    after_to = after_to || w == "to" ||
               (any_relation && spec_.words.relations.count(w) && !spec_.sources.count(w));
  }
  return !words.empty() && candidates(words).empty() ? words : "";
}

// Whether the step names a place as where its thing comes from ("from the bar").
bool StepReader::names_a_source(const StepKeywords& step) const {
  return std::any_of(step.spans.begin(), step.spans.end(), [&](const auto& role) {
    return std::any_of(role.second.begin(), role.second.end(), [&](const StepPhrase& p) {
      std::size_t before = p.first;
      while (before > step.word + 1 && spec_.words.ignored.count(text_.lower(before - 1))) --before;
      return before > step.word + 1 && spec_.sources.count(text_.lower(before - 1)) > 0;
    });
  });
}

// Of several places, those said to be where the target comes from ("from the bar") are not
// where it goes, when another place is.
// Whether a place phrase says where a thing comes from: "from (the) side table".
bool StepReader::is_source(const StepPhrase& p) const {
  std::size_t before = p.first;
  while (before > 0 && spec_.words.ignored.count(text_.lower(before - 1))) --before;
  return before > 0 && spec_.sources.count(text_.lower(before - 1)) > 0;
}

void StepReader::drop_sources(std::vector<StepPhrase>& places) const {
  auto source = [&](const StepPhrase& p) { return is_source(p); };
  if (places.size() > 1 && !std::all_of(places.begin(), places.end(), source))
    std::erase_if(places, source);
}

// "Relocate the cylinder from position 21 to the bin" with only the source tagged: the step
// does not say where it goes (and the untagged rest is reported), the source is no destination.
void StepReader::drop_lone_source(StepKeywords& step, const atl::Atom& condition) const {
  auto it = step.spans.find("destination");
  if (!uses(condition, "destination") || it == step.spans.end() || it->second.size() != 1) return;
  const StepPhrase& p = it->second.front();
  if (!is_source(p)) return;
  const std::size_t after = p.end;
  if (after < text_.words.size() && text_.sentences[after] == text_.sentences[p.first] &&
      text_.lower(after) == "to")
    step.spans.erase(it);
}

// "Place / the block on position 2 of layer 3" tagged as one target: the place after a
// relation is where it goes, when the condition wants a place and the step names none.
void StepReader::split_target_place(StepKeywords& step, const atl::Atom& condition) const {
  const char* role = uses(condition, "destination") ? "destination"
                     : uses(condition, "location")  ? "location"
                                                    : nullptr;
  auto targets = step.spans.find("target");
  if (!role || targets == step.spans.end()) return;
  StepPhrase& phrase = targets->second.back();
  // "place the tea on position 15 of the table, i mean position 16": with a place of its own,
  // the step's target is split only when it names nothing as a whole; the place goes.
  const bool placed = step.spans.count(role) > 0;
  if (placed && !candidates(phrase.text, false).empty()) return;
  const auto words = basic_tokenize(phrase.text);
  // "the ball of twine on slot 6 of the potting / bench": the rest of the place right after.
  const StepPhrase* next = placed && step.spans.at(role).front().first == phrase.end
                               ? &step.spans.at(role).front()
                               : nullptr;
  for (std::size_t i = 1; i + 1 < words.size(); ++i) {
    if (!spec_.words.relations.count(words[i])) continue;
    std::vector<std::string> after(words.begin() + static_cast<long>(i) + 1, words.end());
    if (next) {
      const std::string whole = joined(after) + " " + next->text;
      if (const auto place = map::ground(map_, whole, spec_.words);
          place.size() == 1 && !map_.find_object(place.front()))
        step.spans[role] = {{whole, phrase.first + i + 1, next->end, {}}};
    }
    // "put the gloves on the bench" with two benches: split so that the place is reported.
    const auto place = map::ground(map_, joined(after), spec_.words);
    if (place.empty() || std::any_of(place.begin(), place.end(),
                                     [&](const auto& id) { return map_.find_object(id); }))
      continue;
    const std::size_t at = phrase.first + i;
    if (!placed) step.spans[role] = {{joined(after), at + 1, phrase.end, {}}};
    phrase.text = joined({words.begin(), words.begin() + static_cast<long>(i)});
    phrase.end = at;
    return;
  }
}

// "Open / the cupboard" with the container tagged as a place: the condition's target, when
// the place is what the verb acts on (right after it) and the condition uses no place. "Place /
// the black marker / in the drawer" with both tagged as places: the first, an object, is the
// target.
void StepReader::place_as_target(StepKeywords& step, const atl::Atom& condition) const {
  if (!uses(condition, "target") || step.spans.count("target")) return;
  std::size_t object = step.word + 1;
  // "Open | the fridge", "**Open** the fridge": markup and particles before what it acts on.
  while (object < text_.words.size() &&
         (spec_.particles.count(text_.lower(object)) ||
          spec_.words.ignored.count(text_.lower(object)) || !has_alnum(text_.words[object])))
    ++object;
  for (const char* role : {"destination", "location"}) {
    auto it = step.spans.find(role);
    if (it == step.spans.end() || it->second.front().first != object) continue;
    if (!uses(condition, role)) {
      step.spans["target"] = it->second;
      step.spans.erase(it);
      return;
    }
    const auto ids = candidates(it->second.front().text);
    if (it->second.size() > 1 && !ids.empty() && map_.find_object(ids.front())) {
      step.spans["target"] = {it->second.front()};
      it->second.erase(it->second.begin());
      return;
    }
  }
}

// "grab the tape and / the bottle of water" with the second thing tagged as a place, for a
// condition with no place: after "and", an object is one more target.
void StepReader::places_as_further_targets(StepKeywords& step, const atl::Atom& condition) const {
  if (!uses(condition, "target") || !step.spans.count("target")) return;
  for (const char* role : {"destination", "location"}) {
    auto it = step.spans.find(role);
    if (it == step.spans.end() || uses(condition, role)) continue;
    std::erase_if(it->second, [&](const StepPhrase& p) {
      std::size_t before = p.first;
      while (before > 0 && spec_.words.ignored.count(text_.lower(before - 1))) --before;
      const auto ids = candidates(p.text);
      const bool another = before > 0 && text_.lower(before - 1) == "and" && ids.size() == 1 &&
                           map_.find_object(ids.front());
      if (another) step.spans["target"].push_back(p);
      return another;
    });
    if (it->second.empty()) step.spans.erase(it);
  }
}

// "Go to / the trolley" with the place tagged as a target: the condition's place, when it
// acts on no target. "put (it) / on slot 2" with the hand full and the pronoun untagged: the
// place is where the object in hand goes.
void StepReader::target_as_place(StepKeywords& step, const atl::Atom& condition) const {
  auto targets = step.spans.find("target");
  if (targets == step.spans.end()) return;
  if (uses(condition, "target")) {
    if (!state_.held || targets->second.size() != 1 || !uses(condition, "destination") ||
        step.spans.count("destination"))
      return;
    const auto ids = candidates(targets->second.front().text);
    if (ids.size() != 1 || map_.find_object(ids.front())) return;
    step.spans["destination"] = targets->second;
    targets->second = {StepPhrase{
        spec_.pronouns.empty() ? "it" : *spec_.pronouns.begin(), step.word, step.word, {}}};
    return;
  }
  for (const char* role : {"location", "destination"}) {
    if (!uses(condition, role) || step.spans.count(role)) continue;
    const auto ids = candidates(targets->second.front().text);
    if (ids.empty() || map_.find_object(ids.front())) return;
    step.spans[role] = targets->second;
    step.spans.erase(targets);
    return;
  }
}

// "pick up object 5 -> place on position 22": a step that names where but not what, for a
// condition that acts on a target other than taking it, acts on the object in hand, or on
// the thing last named ("bring it to the desk -> put on top of the desk").
void StepReader::held_as_target(StepKeywords& step, const atl::Atom& condition) const {
  if ((!state_.held && state_.last_targets.empty()) || condition.name == spec_.in_hand ||
      !uses(condition, "target") || step.spans.count("target") ||
      // A place named as either role counts: condition_for fills one from the other.
      !std::any_of(condition.args.begin(), condition.args.end(), [&](const auto& role) {
        return role != "target" &&
               (step.spans.count("destination") || step.spans.count("location"));
      }))
    return;
  step.spans["target"] = {StepPhrase{
      spec_.pronouns.empty() ? "it" : *spec_.pronouns.begin(), step.word, step.word, {}}};
}

// The first lemma of the verb whose condition finds all its roles in the step. Destination
// and location are both places: a step that names one where its condition wants the other
// ("head to the kitchen" tagged as a destination) fills it with it; a place tagged as a second
// target ("drop it onto position 5") is where it goes.
const atl::Atom* StepReader::condition_for(StepKeywords& step, bool& known) const {
  if (const atl::Atom* carried = carried_to_a_place(step)) {
    known = true;
    return carried;
  }
  const std::vector<std::string> forms = verb_forms(step.verb, spec_);
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& [lemma, verbs] : spec_.actions) {
      if (!any_form_in(forms, verbs)) continue;
      known = true;
      const atl::Atom& c = spec_.conditions.at(lemma);
      places_as_further_targets(step, c);
      if (pass == 0 && (step.spans.count("destination") || step.spans.count("location")))
        split_target_place(step, c);
      // "move the block to position 5": of a verb's lemmas, one that acts on the target the
      // step names comes before one that ignores it (driving).
      if (pass == 0 && step.spans.count("target") && !uses(c, "target")) continue;
      if (pass == 1 && !uses(c, "target") && acts_on_a_thing(step)) continue;
      // "bring it to the drying rack" with the rack tagged as a second thing: where it goes,
      // before a lemma that only takes things ("bring" is one too) is settled for.
      if (pass == 0) further_targets_as_places(step, c);
      if (pass == 1) {
        split_target_place(step, c);
        place_as_target(step, c);
        target_as_place(step, c);
        held_as_target(step, c);
        for (const auto& [want, have] :
             {std::pair{"destination", "location"}, {"location", "destination"}})
          if (uses(c, want) && !step.spans.count(want) && step.spans.count(have))
            step.spans[want] = step.spans.at(have);
        further_targets_as_places(step, c);
      }
      // "move the tea from the bar to the counter"
      for (const char* role : {"destination", "location"})
        if (auto it = step.spans.find(role); it != step.spans.end()) drop_sources(it->second);
      if (pass == 1) drop_lone_source(step, c);
      if (std::all_of(c.args.begin(), c.args.end(),
                      [&](const auto& r) { return step.spans.count(r); }))
        return &c;
    }
  return nullptr;
}

// "take the milk to the pantry shelf": a verb that only takes things, with a thing and "to
// <place>", carries the thing there: the condition of placing, with that place.
const atl::Atom* StepReader::carried_to_a_place(StepKeywords& step) const {
  if (!step.spans.count("target") || !verb_uses(step.verb, "target", spec_) ||
      verb_uses(step.verb, "destination", spec_) ||
      step.spans.count("destination") + step.spans.count("location") > 1)
    return nullptr;
  auto after_to = [&](const StepPhrase& p) { return preceded_by(text_, p.first, spec_, "to"); };
  // "take the ear defenders and the safety glasses to bin 2" with the bin tagged as a thing.
  auto& targets = step.spans.at("target");
  for (std::size_t i = 1;
       i < targets.size() && !step.spans.count("destination") && !step.spans.count("location"); ++i)
    if (const auto ids = candidates(targets[i].text);
        after_to(targets[i]) && ids.size() == 1 && map_.find_location(ids.front())) {
      step.spans["location"] = {targets[i]};
      targets.erase(targets.begin() + static_cast<long>(i));
    }
  auto places = step.spans.find("location");
  if (places == step.spans.end()) places = step.spans.find("destination");
  if (places == step.spans.end()) return nullptr;
  if (places->second.size() != 1 || !after_to(places->second.front())) return nullptr;
  for (const auto& [lemma, verbs] : spec_.actions) {
    const atl::Atom& c = spec_.conditions.at(lemma);
    if (c.args.size() == 2 && uses(c, "target") && uses(c, "destination")) {
      const std::vector<StepPhrase> place = places->second;
      step.spans.erase(places);
      step.spans["destination"] = place;
      return &c;
    }
  }
  return nullptr;
}

// "roll the bread over to the fruit stand": the verb acts on a thing right after it, so a
// condition without a target (driving) cannot be what it asks for.
bool StepReader::acts_on_a_thing(const StepKeywords& step) const {
  const auto it = step.spans.find("target");
  if (it == step.spans.end()) return false;
  std::size_t next = step.word + 1;
  while (next < text_.words.size() &&
         (spec_.particles.count(text_.lower(next)) || spec_.words.ignored.count(text_.lower(next))))
    ++next;
  const StepPhrase& first = it->second.front();
  if (first.first != next || is_pronoun(first_word(first.text), spec_)) return false;
  const auto ids = candidates(first.text);
  return ids.size() == 1 && map_.find_object(ids.front());
}

// A place tagged as a further target ("drop it onto position 5") fills the place role the
// condition lacks.
void StepReader::further_targets_as_places(StepKeywords& step, const atl::Atom& condition) const {
  const auto it = step.spans.find("target");
  if (it == step.spans.end()) return;
  auto& targets = it->second;
  for (const char* want : {"destination", "location"})
    for (std::size_t i = 1; i < targets.size() && !step.spans.count(want); ++i) {
      const auto ids = candidates(targets[i].text);
      if (uses(condition, want) && ids.size() == 1 && !map_.find_object(ids.front())) {
        step.spans[want] = {targets[i]};
        targets.erase(targets.begin() + static_cast<long>(i));
      }
    }
  if (targets.empty()) step.spans.erase(it);
}

// Whether the step stands below the answer's list with a blank line between.
bool StepReader::closes_the_list(const StepKeywords& step) const {
  const auto after_item = std::lower_bound(item_lines_.begin(), item_lines_.end(), step.line);
  if (after_item == item_lines_.begin() ||
      (after_item != item_lines_.end() && *after_item == step.line))  // a list item itself
    return false;
  const int last_item = *std::prev(after_item);
  const auto blank = blank_lines_.upper_bound(last_item);
  return blank != blank_lines_.end() && *blank < step.line;
}

// The lines that open a list item, in order, and the lines without a word between.
// A list item's line opens with a number and a mark ("2."), or, after markup, with a list
// word and a number ("- **Step 1:**"), or with a bullet ("-", "•", one "*" but not bold "**").
void StepReader::find_list_lines() {
  std::set<int> worded;
  auto same_line = [&](std::size_t a, std::size_t b) {
    return b < text_.words.size() && text_.line_of(a) == text_.line_of(b);
  };
  for (std::size_t i = 0; i < text_.words.size(); ++i) {
    worded.insert(text_.line_of(i));
    if (i > 0 && text_.line_of(i) == text_.line_of(i - 1)) continue;
    const std::string& w = text_.words[i];
    const bool numbered = is_number(w) && same_line(i, i + 1) && !has_alnum(text_.words[i + 1]);
    const bool bullet = (w == "-" || w == "•" || w == "*") &&
                        !(w == "*" && same_line(i, i + 1) && text_.words[i + 1] == "*");
    std::size_t first = i;
    while (same_line(i, first) && !has_alnum(text_.words[first])) ++first;
    const bool named = same_line(i, first + 1) && spec_.list_words.count(text_.lower(first)) &&
                       is_number(text_.words[first + 1]);
    if (numbered || bullet || named) item_lines_.push_back(text_.line_of(i));
  }
  for (int line = 1; !worded.empty() && line < *worded.rbegin(); ++line)
    if (!worded.count(line)) blank_lines_.insert(line);
}

// Whether only a list marker stands before word `i` on its line ("2. Relocate ..."), or also
// step joiners ("Then put ...") when `after_joiners`.
bool StepReader::opens_line(std::size_t i, bool after_joiners) const {
  for (std::size_t j = i; j-- > 0 && text_.line_of(j) == text_.line_of(i);)
    if (starts_with_letter(text_.words[j]) &&
        !(after_joiners && spec_.step_joiners.count(text_.lower(j))))
      return false;
  return true;
}

// Whether the line of word `i` ends with ":", leading into what follows.
bool StepReader::leads_into_list(std::size_t i) const {
  std::size_t last = i;
  while (last + 1 < text_.words.size() && text_.line_of(last + 1) == text_.line_of(i)) ++last;
  return text_.words[last] == ":";
}

// "the table is empty", "it sits at the end": a state told, not an action asked for. After
// "the" it is no verb at all ("the top layer").
bool StepReader::tells_a_state(const StepKeywords& step) const {
  const std::string before =
      step.word > 0 && text_.line_of(step.word - 1) == step.line ? text_.lower(step.word - 1) : "";
  return spec_.states.count(step.verb) || spec_.states.count(before) ||
         spec_.subjects.count(before) || spec_.words.ignored.count(before);
}

void StepReader::read_condition(const StepKeywords& step, const atl::Atom& condition,
                                const std::string& where) {
  // A robot that cannot achieve an optional condition passes the step over: "go to the
  // table" to a fixed arm.
  if (spec_.optional.count(condition.name) &&
      (!library_.find_predicate(condition.name) || contains(never_, condition.name))) {
    result_.notes.push_back(where + ": no action of the ATL achieves " + condition.name +
                            "; the step is passed over");
    return;
  }
  std::vector<std::string> targets;
  bool grounded = true;
  if (uses(condition, "target"))
    grounded = ground_targets(step, condition, where, targets);
  else
    targets.emplace_back();  // one condition, without a target
  // destination, location -> one id, or one per target: "put them on position 1 of layer 3
  // and position 2 of layer 3 (respectively)" pairs as many places with as many things.
  std::map<std::string, std::vector<std::string>> others;
  for (const std::string& role : condition.args) {
    if (role == "target") continue;
    const auto& phrases = step.spans.at(role);
    const std::size_t n =
        targets.size() > 1 && phrases.size() == targets.size() ? phrases.size() : 1;
    for (std::size_t i = 0; i < n; ++i) {
      const auto ids = ground(phrases[i], false, step, condition, where);
      state_.last_place_lacking = ids.empty();
      if (ids.empty()) {
        grounded = false;
      } else {
        others[role].push_back(ids.front());
        state_.last_place = ids.front();
        state_.went_since_target = !uses(condition, "target");
      }
    }
  }
  if (!grounded) return;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const std::string& target = targets[t];
    Goal goal{{condition.name, {}}, {}, {}, {}};
    for (const std::string& role : condition.args) {
      const std::string& id =
          role == "target" ? target : others.at(role)[std::min(t, others.at(role).size() - 1)];
      goal.condition.args.push_back(id);
      (role == "target"        ? goal.target
       : role == "destination" ? goal.destination
                               : goal.location) = id;
    }
    add_goal(std::move(goal), where);
  }
}

// Checks a step's condition and adds it, dropping the goals it replaces or undoes.
void StepReader::add_goal(Goal goal, const std::string& where) {
  try {
    library_.check_goal(goal.condition, &map_, where, 0);
  } catch (const InputError& e) {
    result_.errors.push_back(e.what());
    return;
  }
  if (contains(never_, goal.condition.name)) {
    result_.errors.push_back(where + ": no action of the ATL achieves " + goal.condition.name);
    return;
  }
  auto& goals = result_.goals;
  // A later condition on the same thing replaces the earlier one (picking up what was placed).
  std::erase_if(goals, [&](const Goal& g) { return g.target && g.target == goal.target; });
  for (const atl::ActionTemplate& a : library_.actions)
    for (const atl::Term& post : a.post) {
      if (post.name != goal.condition.name || post.args.size() != goal.condition.args.size())
        continue;
      std::map<std::string, std::string> binding;
      for (std::size_t i = 0; i < post.args.size(); ++i)
        binding[post.args[i]] = goal.condition.args[i];
      for (const atl::Term& del : a.del) {
        atl::Atom undone{del.name, {}};
        for (const auto& arg : del.args)
          if (binding.count(arg)) undone.args.push_back(binding[arg]);
        if (undone.args.size() != del.args.size()) continue;  // not all bound: unknown which
        std::erase_if(goals, [&](const Goal& g) { return g.condition == undone; });
      }
    }
  follow(goal);
  goals.push_back(std::move(goal));
}

// The world after a goal's step: what the hand took, where the object now stands.
void StepReader::follow(const Goal& goal) {
  if (!goal.target) return;
  state_.mentioned.push_back(*goal.target);
  map::Object* o = nullptr;
  for (auto& candidate : state_.world.objects)
    if (candidate.id == *goal.target) o = &candidate;
  if (goal.condition.name == spec_.in_hand) {
    state_.held = goal.target;
    if (o) {
      o->on.reset();
      o->holder = state_.world.robot.id;
    }
  } else if (goal.destination) {
    if (state_.held == goal.target) state_.held.reset();
    if (o) {
      o->on = goal.destination;
      o->holder.reset();
    }
  }
}

}  // namespace llmbt::parser
