// Reading which places and things a phrase names: as the map has it, as the steps left the
// world, by ordinal ("the second slot"), by what is around it ("between", "next to"), and with
// misspelt words read as the map's. StepReader's members; private to the parser module.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "llmbt/map/grounding.hpp"
#include "llmbt/parser/wordpiece.hpp"
#include "step_reader.hpp"

namespace llmbt::parser {
namespace {

// The number in a location's name ("slot 3 of shelf 1": 3), for ordering; -1 for none.
int first_number(const std::string& name) {
  for (const auto& w : basic_tokenize(name))
    if (std::isdigit(static_cast<unsigned char>(w[0]))) return std::atoi(w.c_str());
  return -1;
}

// The number of words of the first of `phrases` ("next to") at words[i], or 0.
std::size_t words_at(const std::vector<std::string>& words, std::size_t i,
                     const std::vector<std::string>& phrases) {
  for (const std::string& phrase : phrases) {
    const auto want = basic_tokenize(phrase);
    if (!want.empty() && i + want.size() <= words.size() &&
        std::equal(want.begin(), want.end(), words.begin() + static_cast<long>(i)))
      return want.size();
  }
  return 0;
}

// The edit distance of two words (insertions, deletions, substitutions and swaps of two
// neighbours), or `bound` + 1 when it is more than `bound`.
std::size_t distance(const std::string& a, const std::string& b, std::size_t bound) {
  if ((a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) > bound) return bound + 1;
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return std::min(d[a.size()][b.size()], bound + 1);
}

}  // namespace

// The phrase with each word the map lacks replaced by the one map word nearest to it with the
// same first letter (a slip seldom hits the first: "till" is no "sill"): one edit for words of
// 5 to 7 letters, two from 8 on, and for a word of 3 or 4 letters only one letter left out,
// one doubled, or two swapped ("blu", "mugg", "opne"); a word with two nearest stays.
std::string respelt(const std::string& phrase, const std::set<std::string>& known) {
  constexpr std::size_t kShort = 3, kShortest = 5, kLong = 8, kLongestWord = 40;
  std::string out;
  for (const std::string& word : basic_tokenize(phrase)) {
    std::string best = word;
    if (word.size() >= kShort && word.size() <= kLongestWord && !known.count(word) &&
        std::all_of(word.begin(), word.end(), [](unsigned char c) { return std::isalpha(c); })) {
      const std::size_t bound = word.size() >= kLong ? 2 : 1;
      const bool short_word = word.size() < kShortest;
      std::size_t nearest = bound + 1;
      int ties = 0;
      for (const std::string& k : known) {
        // A short word only with a letter left out or two swapped ("blu", "opne").
        const bool doubled = word.size() == k.size() + 1 && word.back() == word[word.size() - 2];
        const bool slip =
            k.size() == word.size() + 1 || doubled ||
            (k.size() == word.size() && std::is_permutation(k.begin(), k.end(), word.begin()));
        if (k.empty() || k.front() != word.front() || (short_word && !slip)) continue;
        const std::size_t d = distance(word, k, bound);
        if (d < nearest) {
          nearest = d;
          best = k;
          ties = 1;
        } else if (d == nearest) {
          ++ties;
        }
      }
      if (nearest > bound || ties != 1) best = word;
    }
    out += (out.empty() ? "" : " ") + best;
  }
  return out;
}

// The ids a phrase names as the map has it, the way the system prompt asks a model to name
// things ("the cuboid on position 5" after picking it); when the map's words fit none or
// several, as the steps have left the world ("the cube on position 14" after placing it
// there); an ordinal place ("the second slot of shelf 2", "the top layer") when neither fits
// one.
std::vector<std::string> StepReader::candidates(const std::string& phrase, bool respell) const {
  auto ids = map::ground(map_, trimmed(phrase), spec_.words);
  if (ids.size() == 1) return ids;
  if (auto now = map::ground(state_.world, trimmed(phrase), spec_.words);
      now.size() == 1 || ids.empty())
    ids = std::move(now);
  if (ids.size() != 1)
    if (auto place = ordinal_place(trimmed(phrase)); place.size() == 1) return place;
  if (ids.size() != 1)
    if (auto place = free_slot_named(trimmed(phrase)); place.size() == 1) return place;
  // Several free spots next to a thing are reported as such.
  if (ids.size() != 1)
    if (auto place = relative_place(trimmed(phrase));
        place.size() == 1 || (ids.empty() && !place.empty()))
      return place;
  if (ids.empty())
    if (auto place = with_the_maps_spot_word(trimmed(phrase)); place.size() == 1) return place;
  // "the yelow cylinder on positon 3": a name that fits nothing is read with its misspelt
  // words as the map's, once, when that fits something.
  if (const std::string fixed = respelt(trimmed(phrase), known_);
      ids.empty() && respell && fixed != trimmed(phrase))
    if (auto again = candidates(fixed, false); again.size() == 1) {
      const std::string note = "read '" + trimmed(phrase) + "' as '" + fixed + "'";
      if (!contains(result_.notes, note)) result_.notes.push_back(note);
      return again;
    }
  return ids;
}

// "slot 3 of layer 2" on a map whose slots are "position 3 of layer 2": a spot word the map
// does not use read as each one it does; the one place that fits, if one does.
std::vector<std::string> StepReader::with_the_maps_spot_word(const std::string& phrase) const {
  auto words = basic_tokenize(phrase);
  std::set<std::string> fits;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (!spec_.spot_words.count(words[i]) || known_.count(words[i])) continue;
    const std::string said = words[i];
    for (const std::string& spot : spec_.spot_words) {
      if (!known_.count(spot)) continue;
      words[i] = spot;
      if (const auto ids = map::ground(state_.world, joined(words), spec_.words); ids.size() == 1)
        fits.insert(ids.front());
    }
    words[i] = said;
  }
  return fits.size() == 1 ? std::vector<std::string>{*fits.begin()} : std::vector<std::string>{};
}

// "palce it on top of the desk": an action word the spec lacks read as the one spec verb
// nearest to it, the way `respelt` reads names; "" when none or several are.
std::string StepReader::respelt_verb(const std::string& verb) const {
  std::set<std::string> verbs;
  for (const auto& [lemma, forms] : spec_.actions)
    for (const std::string& form : forms)
      if (form.find(' ') == std::string::npos) verbs.insert(form);
  const std::string fixed = respelt(verb, verbs);
  return fixed != verb && verbs.count(fixed) ? fixed : "";
}

// "the empty hook": of the slots whose names open with the word after a word of
// `free_words`, the ones nothing stands on.
std::vector<std::string> StepReader::free_slot_named(const std::string& phrase) const {
  std::vector<std::string> words;
  for (auto& w : basic_tokenize(phrase))
    if (!spec_.words.ignored.count(w)) words.push_back(std::move(w));
  if (words.size() != 2 || !spec_.free_words.count(words[0])) return {};
  const std::set<std::string> taken = taken_places();
  std::vector<std::string> free;
  for (const auto& l : state_.world.locations) {
    const auto name = basic_tokenize(l.name);
    if (l.kind == map::LocationKind::Slot && !name.empty() && name.front() == words[1] &&
        !taken.count(l.id))
      free.push_back(l.id);
  }
  return free;
}

// The places something stands on in the world as the steps left it.
std::set<std::string> StepReader::taken_places() const {
  std::set<std::string> taken;
  for (const auto& o : state_.world.objects)
    if (o.on) taken.insert(*o.on);
  return taken;
}

// Where a thing stands now: its place's base point, else its own position.
std::optional<map::Vec3> StepReader::where_now(const std::string& id) const {
  if (const auto* o = state_.world.find_object(id)) {
    if (o->on)
      if (const auto* l = state_.world.find_location(*o->on)) return l->position;
    return o->position;
  }
  if (const auto* l = state_.world.find_location(id)) return l->position;
  return std::nullopt;
}

// A place named by the things around it: "the free spot in front of the coke" is the one in
// front of the coke's place; "the empty slot between the yellow block and the red block" the
// spot on the line between their places, nearest its middle.
std::vector<std::string> StepReader::relative_place(const std::string& phrase) const {
  const auto words = basic_tokenize(phrase);
  auto one = [&](std::size_t from, std::size_t to) {
    auto ids = map::ground(
        state_.world,
        joined({words.begin() + static_cast<long>(from), words.begin() + static_cast<long>(to)}),
        spec_.words);
    return ids.size() == 1 ? std::optional<std::string>(ids.front()) : std::nullopt;
  };
  for (std::size_t i = 0; i + 1 < words.size(); ++i) {
    if (words[i] == "of") {
      const auto object = one(i + 1, words.size());
      const auto* o = object ? state_.world.find_object(*object) : nullptr;
      const auto* at = o && o->on ? state_.world.find_location(*o->on) : nullptr;
      if (!at) continue;
      std::vector<std::string> rebuilt(words.begin(), words.begin() + static_cast<long>(i) + 1);
      rebuilt.push_back(at->name);
      if (auto ids = map::ground(state_.world, joined(rebuilt), spec_.words); ids.size() == 1)
        return ids;
    }
    const std::size_t beside = words_at(words, i, spec_.beside),
                      above = words_at(words, i, spec_.above),
                      below = words_at(words, i, spec_.below);
    if (const std::size_t n = std::max({beside, above, below}); n > 0) {
      const auto thing = one(i + n, words.size());
      // "the flask next to the blue beaker": beside a thing, the spots taken or not.
      const bool of_things = !head_things(words, i).empty();
      if (const map::Object* o = thing ? state_.world.find_object(*thing) : nullptr; o && o->on)
        return things_at(
            words, i, beside > 0 ? spot_beside(*o->on, !of_things) : spot_over(*o->on, above > 0));
    }
    if (words[i] != "between") continue;
    const auto split = std::find(words.begin() + static_cast<long>(i), words.end(), "and");
    const auto and_at = static_cast<std::size_t>(split - words.begin());
    auto a = one(i + 1, and_at);
    const auto b = and_at < words.size() ? one(and_at + 1, words.size()) : std::nullopt;
    // "between the blue block and the yellow block on layer 2": where the second stands says
    // where the first does too, when the first alone fits several.
    const auto relation = std::find_if(
        split, words.end(), [&](const auto& w) { return spec_.words.relations.count(w); });
    if (!a && b && relation != words.end()) {
      std::vector<std::string> with(words.begin() + static_cast<long>(i) + 1, split);
      with.insert(with.end(), relation, words.end());
      const auto ids = map::ground(state_.world, joined(with), spec_.words);
      if (ids.size() == 1) a = ids.front();
    }
    const auto pa = a ? where_now(*a) : std::nullopt, pb = b ? where_now(*b) : std::nullopt;
    if (pa && pb) return things_at(words, i, spot_between(*pa, *pb));
  }
  return {};
}

// "the drink between the water and the milk": when the words before the relation name things
// (not a spot), the things of that name standing on the spots found; else the spots.
std::vector<std::string> StepReader::head_things(const std::vector<std::string>& words,
                                                 std::size_t relation) const {
  auto head = map::ground(state_.world,
                          joined({words.begin(), words.begin() + static_cast<long>(relation)}),
                          spec_.words);
  if (!std::all_of(head.begin(), head.end(), [&](const auto& id) { return map_.find_object(id); }))
    head.clear();
  return head;
}

std::vector<std::string> StepReader::things_at(const std::vector<std::string>& words,
                                               std::size_t relation,
                                               std::vector<std::string> spots) const {
  auto head = head_things(words, relation);
  if (head.empty()) return spots;
  if (head.size() == 1) return head;  // "the flask next to the beaker": the one flask
  std::vector<std::string> things;
  for (const std::string& id : head)
    if (const auto* o = state_.world.find_object(id);
        o && o->on && std::find(spots.begin(), spots.end(), *o->on) != spots.end())
      things.push_back(id);
  return things;
}

// The slot nearest straight over (`up`) or under slot or place `at`: within its footprint,
// the next one up or down.
std::vector<std::string> StepReader::spot_over(const std::string& at, bool up) const {
  const map::Location* place = state_.world.find_location(at);
  if (!place) return {};
  constexpr double kNoSize = 0.1;  // the footprint of a place the map gives no size
  const map::Vec3 size = place->size.value_or(map::Vec3{kNoSize, kNoSize, kNoSize});
  const double half_x = std::max(size.x, 0.02) / 2, half_y = std::max(size.y, 0.02) / 2;
  const map::Location* best = nullptr;
  for (const auto& l : state_.world.locations) {
    const double rise = (l.position.z - place->position.z) * (up ? 1 : -1);
    if (l.kind != map::LocationKind::Slot || l.id == at || rise <= 1e-6 ||
        std::abs(l.position.x - place->position.x) > half_x ||
        std::abs(l.position.y - place->position.y) > half_y)
      continue;
    if (!best || rise < (best->position.z - place->position.z) * (up ? 1 : -1)) best = &l;
  }
  return best ? std::vector<std::string>{best->id} : std::vector<std::string>{};
}

// A thing named to say where the step goes is not moved itself. "set it down where the red
// block was (, position 13)": the place the block stood when the answer began, unless the
// step names a place too; "put it on the empty spot right next to the red block (on layer
// 1)": the free spot beside the block's place, over the place named with it.
void StepReader::things_that_say_where(StepKeywords& step) const {
  const auto targets = step.spans.find("target");
  if (targets == step.spans.end()) return;
  auto& phrases = targets->second;
  for (std::size_t i = 1; i < phrases.size(); ++i) {
    // "where object 3" tagged as one phrase: the word is no part of the name.
    if (const auto words = basic_tokenize(phrases[i].text);
        words.size() > 1 && spec_.where_words.count(words.front())) {
      phrases[i].text = joined({words.begin() + 1, words.end()});
      phrases[i].first += 1;
    }
    std::size_t before = phrases[i].first;
    while (before > step.word + 1 && spec_.words.ignored.count(text_.lower(before - 1))) --before;
    if (before <= step.word + 1) continue;
    const bool where = spec_.where_words.count(text_.lower(before - 1)) > 0;
    const bool beside = std::any_of(spec_.beside.begin(), spec_.beside.end(), [&](const auto& b) {
      const auto words = basic_tokenize(b);
      if (words.size() >= before - step.word) return false;
      for (std::size_t k = 0; k < words.size(); ++k)
        if (text_.lower(before - words.size() + k) != words[k]) return false;
      return true;
    });
    if (!where && !beside) continue;
    const StepPhrase phrase = phrases[i];
    phrases.erase(phrases.begin() + static_cast<long>(i));
    if (beside) {
      step.spans["destination"] = {
          StepPhrase{spec_.beside.front() + " " + phrase.text, phrase.first, phrase.end, {}}};
      return;
    }
    const auto ids = candidates(phrase.text);
    const map::Object* thing = ids.size() == 1 ? map_.find_object(ids.front()) : nullptr;
    // Where the moved thing comes from ("move it from layer 1 to where ...") is no place of
    // the step's own.
    const auto from = step.spans.find("location");
    const bool only_sources =
        from == step.spans.end() || std::all_of(from->second.begin(), from->second.end(),
                                                [&](const StepPhrase& p) { return is_source(p); });
    if (thing && thing->on && !step.spans.count("destination") && only_sources)
      step.spans["destination"] = {StepPhrase{*thing->on, phrase.first, phrase.end, {}}};
    return;
  }
}

// "set it down on the top layer, position 1", "the empty slot in the parts tray (slot 4)": a
// place of the step, or what stands in brackets after it, that names a part of another place
// of the same role is that part ("position 1 of layer 3").
void StepReader::part_of_place(StepKeywords& step) const {
  for (const char* role : {"destination", "location"}) {
    const auto it = step.spans.find(role);
    if (it == step.spans.end()) continue;
    auto& phrases = it->second;
    for (const StepPhrase& whole : phrases) {
      // The whole by its one id, else as the words say it ("layer 2, position 3": "position 3
      // of layer 2" may fit one where "layer 2" fits two).
      const auto ids = candidates(whole.text);
      const map::Location* place = ids.size() == 1 ? map_.find_location(ids[0]) : nullptr;
      const std::string whole_name = place ? place->name : trimmed(whole.text);
      std::vector<std::string> parts{whole.apposition};
      for (const StepPhrase& p : phrases)
        if (&p != &whole) parts.push_back(p.text);
      for (const std::string& part : parts) {
        if (part.empty()) continue;
        auto named = candidates(trimmed(part) + " of " + whole_name, false);
        // "to the pass, in the free spot between the burger and the bottle": the part alone.
        if (named.size() != 1 && place) named = candidates(trimmed(part), false);
        if (named.size() == 1 && map_.find_location(named[0]) &&
            (place ? named[0] != place->id && map::within(map_, named[0], place->id)
                   : candidates(part, false).size() != 1)) {
          phrases = {StepPhrase{named[0], phrases.front().first, phrases.back().end, {}}};
          return;
        }
      }
    }
    // "put it in the drawer below (drawer 2 of desk 1)": a name of the map that one of the
    // other phrases fits is the place they all mean.
    for (const StepPhrase& exact : phrases) {
      if (!is_exact_name(map_, trimmed(exact.text))) continue;
      const auto id = candidates(exact.text, false);
      const bool fits_all =
          id.size() == 1 && std::all_of(phrases.begin(), phrases.end(), [&](const StepPhrase& p) {
            const auto ids = candidates(trimmed(p.text), false);  // "the drawer below"
            return &p == &exact || std::find(ids.begin(), ids.end(), id.front()) != ids.end();
          });
      if (fits_all && phrases.size() > 1) {
        phrases = {StepPhrase{id.front(), phrases.front().first, phrases.back().end, {}}};
        return;
      }
    }
  }
}

// "to the empty spot on the top shelf": a place after a spot word and a relation is its one
// free slot, when it has exactly one (with several, the place itself will do).
void StepReader::free_spot_in_place(StepKeywords& step) const {
  for (const char* role : {"destination", "location"})
    if (const auto it = step.spans.find(role); it != step.spans.end())
      for (StepPhrase& p : it->second) free_spot_in(step, p);
}

// The free spot a place phrase `p` of `step` is said to have.
void StepReader::free_spot_in(const StepKeywords& step, StepPhrase& p) const {
  std::size_t before = p.first;
  while (before > 0 && spec_.words.ignored.count(text_.lower(before - 1))) --before;
  // "the empty spot on the top shelf", "an empty position of layer 2".
  if (before < 2 || before - 2 <= step.word ||
      (!spec_.words.relations.count(text_.lower(before - 1)) && text_.lower(before - 1) != "of") ||
      !spec_.spot_words.count(text_.lower(before - 2)))
    return;
  const auto ids = candidates(p.text);
  if (ids.size() != 1 || !map_.find_location(ids.front())) return;
  const std::set<std::string> taken = taken_places();
  std::vector<std::string> free;
  for (const auto& l : state_.world.locations)
    if (l.kind == map::LocationKind::Slot && l.id != ids.front() && !taken.count(l.id) &&
        map::within(state_.world, l.id, ids.front()))
      free.push_back(l.id);
  if (free.size() == 1) p.text = free.front();
  // "the empty spot on layer 3" with several free: the spot, which names none of them alone.
  if (free.size() > 1) p.text = words_between(text_, before - 2, p.end);
}

// The free slots (any, without `free_only`) nearest to slot or place `at`, beside it under the
// same parent (or in it): one, or the ones equally near; a surface itself, which has room
// beside what stands on it.
std::vector<std::string> StepReader::spot_beside(const std::string& at, bool free_only) const {
  const map::Location* place = state_.world.find_location(at);
  if (!place) return {};
  // "next to the coke on the counter top": on a surface, beside a thing is the surface.
  if (place->kind == map::LocationKind::Surface) return {at};
  const std::optional<std::string> parent =
      place->kind == map::LocationKind::Slot ? place->parent : std::optional<std::string>(at);
  const std::set<std::string> taken = taken_places();
  std::vector<std::string> best;
  double best_distance = 0;
  for (const auto& l : state_.world.locations) {
    if (l.kind != map::LocationKind::Slot || l.id == at || l.parent != parent ||
        (free_only && taken.count(l.id)))
      continue;
    const double d = std::hypot(l.position.x - place->position.x, l.position.y - place->position.y,
                                l.position.z - place->position.z);
    if (best.empty() || d < best_distance - 1e-9) {
      best = {l.id};
      best_distance = d;
    } else if (d < best_distance + 1e-9) {
      best.push_back(l.id);
    }
  }
  return best;
}

// The slot or surface on the segment from `a` to `b` (not at either end), nearest its middle.
std::vector<std::string> StepReader::spot_between(const map::Vec3& a, const map::Vec3& b) const {
  auto distance = [](const map::Vec3& p, const map::Vec3& q) {
    return std::hypot(p.x - q.x, p.y - q.y, p.z - q.z);
  };
  const double span = distance(a, b);
  const map::Vec3 middle{(a.x + b.x) / 2, (a.y + b.y) / 2, (a.z + b.z) / 2};
  std::string best;
  double best_distance = 0;
  for (const auto& l : state_.world.locations) {
    if (l.kind != map::LocationKind::Slot && l.kind != map::LocationKind::Surface) continue;
    const double to_a = distance(l.position, a), to_b = distance(l.position, b);
    if (to_a < 1e-6 || to_b < 1e-6 || to_a + to_b > span * 1.05 + 0.01) continue;
    if (best.empty() || distance(l.position, middle) < best_distance) {
      best = l.id;
      best_distance = distance(l.position, middle);
    }
  }
  return best.empty() ? std::vector<std::string>{} : std::vector<std::string>{best};
}

// "the second position of layer 3": the places whose name opens with the word after the
// ordinal (or of that kind), within what follows "of", in the order of the number in their
// names (else of the map); "the top layer": the highest of them; "the top shelf" of a piece of
// furniture called shelf: the highest of its parts.
std::vector<std::string> StepReader::ordinal_place(const std::string& phrase) const {
  std::vector<std::string> words;
  const auto all = basic_tokenize(phrase);
  for (std::size_t i = 0; i < all.size(); ++i)  // "of rack A": a last letter is no article
    if (!spec_.words.ignored.count(all[i]) || (i + 1 == all.size() && all[i].size() == 1))
      words.push_back(all[i]);
  if (words.size() < 2) return {};
  // "the frist position": an ordinal misspelt as names are.
  std::set<std::string> ordinal_words;
  for (const auto& [word, n] : spec_.ordinals) ordinal_words.insert(word);
  for (const auto& [word, highest] : spec_.extremes) ordinal_words.insert(word);
  words[0] = respelt(words[0], ordinal_words);
  const auto ordinal = spec_.ordinals.find(words[0]);
  const auto extreme = spec_.extremes.find(words[0]);
  if (ordinal == spec_.ordinals.end() && extreme == spec_.extremes.end()) return {};
  const std::string noun = words[1];
  std::vector<std::string> within;
  if (words.size() > 3 && words[2] == "of") {
    within = candidates(joined({words.begin() + 3, words.end()}));  // "of the bottom shelf"
    if (within.size() != 1) return {};
  }
  std::vector<const map::Location*> places;
  for (const auto& l : map_.locations) {
    const auto name = basic_tokenize(l.name);
    const bool named = (!name.empty() && name.front() == noun) || map::to_string(l.kind) == noun;
    if (named && (within.empty() || (l.id != within[0] && map::within(map_, l.id, within[0]))))
      places.push_back(&l);
  }
  // "the top shelf" where "shelf" is one piece of furniture: its parts.
  if (const auto whole = map::ground(state_.world, noun, spec_.words);
      whole.size() == 1 && within.empty() && places.size() <= 1) {
    places.clear();
    for (const auto& l : map_.locations)
      if (l.parent == whole.front()) places.push_back(&l);
  }
  if (places.empty()) return {};
  if (extreme != spec_.extremes.end()) {
    auto height = [](const map::Location* l) { return map::support_height(*l); };
    const auto it = extreme->second
                        ? std::max_element(places.begin(), places.end(),
                                           [&](auto* a, auto* b) { return height(a) < height(b); })
                        : std::min_element(places.begin(), places.end(),
                                           [&](auto* a, auto* b) { return height(a) < height(b); });
    return {(*it)->id};
  }
  std::stable_sort(places.begin(), places.end(),
                   [](auto* a, auto* b) { return first_number(a->name) < first_number(b->name); });
  const int n = ordinal->second;
  if (n > static_cast<int>(places.size())) return {};
  if (n == 0)  // the middle one: of an even number there is none
    return places.size() % 2 == 1 ? std::vector<std::string>{places[places.size() / 2]->id}
                                  : std::vector<std::string>{};
  return {places[n < 0 ? places.size() - 1 : static_cast<std::size_t>(n - 1)]->id};
}

}  // namespace llmbt::parser
