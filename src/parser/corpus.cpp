// The labeled corpus generator. Code decides only the structure (which step follows which,
// which entity fills a role, where labels go); every word comes from corpus.yaml or a map.
#include "llmbt/parser/corpus.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/parser/wordpiece.hpp"
#include "spec.hpp"

namespace llmbt::parser {
namespace {

// Uniform draws of our own: std::uniform_int_distribution differs between standard libraries.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  // Uniform in [0, n), by rejection so that no value is favoured.
  std::size_t below(std::size_t n) {
    const std::uint64_t limit = std::mt19937_64::max() - std::mt19937_64::max() % n;
    std::uint64_t x = engine_();
    while (x >= limit) x = engine_();
    return static_cast<std::size_t>(x % n);
  }
  bool one_in(std::size_t n) { return below(n) == 0; }
  template <class T>
  const T& pick(const std::vector<T>& items) {
    return items.at(below(items.size()));
  }

 private:
  std::mt19937_64 engine_;
};

Label begin_label(Role role) {
  switch (role) {
    case Role::Target:
      return Label::BTarget;
    case Role::Destination:
      return Label::BDestination;
    case Role::Location:
      return Label::BLocation;
  }
  return Label::O;
}

Label inside_label(Role role) {
  return static_cast<Label>(static_cast<int>(begin_label(role)) + 1);
}

// Builds one example: text and labeled words side by side.
class Writer {
 public:
  explicit Writer(Example& example) : example_(example) {}

  void text(std::string_view text, Label label = Label::O) {
    std::string shown(text);
    // The first letter written after capitalize_next(); "**" before it waits.
    if (capitalize_ && !shown.empty() && std::isalpha(static_cast<unsigned char>(shown[0]))) {
      if (shown[0] >= 'a' && shown[0] <= 'z') shown[0] = static_cast<char>(shown[0] - 'a' + 'A');
      capitalize_ = false;
    }
    example_.text += shown;
    std::size_t pos = 0;
    while (pos <= shown.size()) {
      const std::size_t end = std::min(shown.find('\n', pos), shown.size());
      for (auto& word : basic_tokenize(std::string_view(shown).substr(pos, end - pos), false)) {
        example_.words.push_back(std::move(word));
        example_.labels.push_back(label);
        example_.lines.push_back(line_);
      }
      if (end < shown.size()) ++line_;
      pos = end + 1;
    }
  }
  // The first word is B-Action, the rest ("up" of "pick up") O.
  void verb(std::string_view verb) {
    const auto before = example_.words.size();
    text(verb);
    example_.labels.at(before) = Label::BAction;
  }
  // A phrase: the leading determiner O, then B-role for the first word, I-role after it.
  void span(const Phrase& phrase, Role role) {
    if (!phrase.determiner.empty()) text(phrase.determiner + " ");
    const auto before = example_.words.size();
    text(phrase.words, inside_label(role));
    example_.labels.at(before) = begin_label(role);
  }
  void capitalize_next() { capitalize_ = true; }

 private:
  Example& example_;
  bool capitalize_ = false;
  int line_ = 1;
};

// State while writing one answer.
struct Context {
  const SceneSpec& scene;
  bool train;
  std::vector<std::string> held;          // the object(s) picked last
  std::vector<std::string> last_targets;  // for pronouns
  bool particle_verb = false;  // "put down it" is not English: no pronoun after "put down"
  bool bold_verbs = false;     // "**Pick up** the ball"
  bool gerunds = false;        // "Start by picking up the ball"
};

// "picking up" for "pick up": the -ing form of a verb phrase's first word (place -> placing,
// put -> putting, carry -> carrying).
std::string gerund_of(const std::string& verb_phrase) {
  const std::size_t space = verb_phrase.find(' ');
  std::string verb = verb_phrase.substr(0, space);
  const std::string rest = space == std::string::npos ? "" : verb_phrase.substr(space);
  auto vowel = [](char c) { return std::string_view("aeiou").find(c) != std::string_view::npos; };
  const std::size_t n = verb.size();
  if (n > 2 && verb.back() == 'e' && verb[n - 2] != 'e') {
    verb.pop_back();
  } else if (n >= 3 && !vowel(verb[n - 1]) && vowel(verb[n - 2]) && !vowel(verb[n - 3]) &&
             std::string_view("wxy").find(verb[n - 1]) == std::string_view::npos &&
             (n == 3 || (n == 4 && !vowel(verb[0])))) {
    verb += verb.back();  // one syllable: put -> putt, drop -> dropp (not open -> openn)
  }
  return verb + "ing" + rest;
}

template <class T>
std::vector<const T*> allowed(const std::vector<T>& items, bool train) {
  std::vector<const T*> out;
  for (const auto& item : items)
    if (!train || !item.held_out) out.push_back(&item);
  return out;
}

bool starts_with_verb(const StepTemplate& t) {
  return t.segments.front().placeholder && t.segments.front().text == "verb";
}

// An answer is a list (one step per line, a list marker before each; now and then two steps on
// one line or an aside between them) or, in one of five answers, prose (steps after
// connectors, on one or two lines).
class Generator {
 public:
  Generator(const CorpusSpec& spec, std::uint64_t seed) : spec_(spec), rng_(seed) {}

  Example example(bool train) {
    const SceneSpec& scene = spec_.scenes.at(rng_.below(spec_.scenes.size()));
    Context context{scene, train, {}, {}, false};
    Example example;
    example.scene = scene.map.scene;
    Writer writer(example);
    if (rng_.one_in(2)) writer.text(rng_.pick(spec_.preambles) + "\n");
    for (std::size_t i = rng_.one_in(3) ? 1 + rng_.below(2) : 0; i > 0; --i)
      line_of(writer, rng_.pick(spec_.explanations), context);
    std::vector<const ActionSpec*> plan;
    const std::size_t tasks = 1 + rng_.below(static_cast<std::size_t>(spec_.max_tasks));
    for (std::size_t t = 0; t < tasks; ++t)
      for (const auto& id : rng_.pick(scene.plans)) plan.push_back(&spec_.action(id));
    if (rng_.one_in(5))
      write_prose(writer, plan, context, example.steps);
    else
      write_list(writer, plan, context, example.steps);
    if (rng_.one_in(2)) writer.text(rng_.pick(spec_.closings) + "\n");
    return example;
  }

 private:
  void write_list(Writer& writer, const std::vector<const ActionSpec*>& plan, Context& context,
                  std::vector<Step>& steps) {
    const auto markers = allowed(spec_.markers, context.train);
    const ListMarker& marker = *markers.at(rng_.below(markers.size()));
    context.bold_verbs = rng_.one_in(6);
    const std::vector<Segment>* header =
        rng_.one_in(8) ? &rng_.pick(spec_.header_markers) : nullptr;
    const bool compose = rng_.one_in(2);
    const Composition composition{rng_.pick(spec_.marker_openings),
                                  rng_.pick(spec_.marker_closings), rng_.pick(spec_.bullets),
                                  rng_.below(5)};
    for (std::size_t i = 0; i < plan.size(); ++i) {
      if (header) {  // "### Step 2" on a line of its own, the step below it without a marker
        for (const auto& segment : *header)
          writer.text(segment.placeholder ? std::to_string(i + 1) : segment.text);
        writer.text("\n");
      } else {
        writer.text(compose ? composed_marker(composition, static_cast<int>(i) + 1)
                            : render(marker, static_cast<int>(i) + 1));
        writer.text(" ");
      }
      writer.capitalize_next();
      const bool prefixed = rng_.one_in(5);  // "I'll grab ...": a template that opens with the verb
      if (prefixed) writer.text(rng_.pick(spec_.step_prefixes) + " ");
      steps.push_back(rng_.one_in(15) ? unknown_step(writer, context)
                                      : step(writer, *plan[i], context, prefixed));
      if (i + 1 < plan.size() && rng_.one_in(5)) {  // the next step on the same line
        writer.text(rng_.pick(spec_.joiners) + " ");
        steps.push_back(step(writer, *plan[++i], context, true));
      }
      if (rng_.one_in(6)) writer.text(rng_.pick(spec_.step_endings));
      writer.text(".\n");
      if (rng_.one_in(8))
        line_of(writer, rng_.pick(rng_.one_in(2) ? spec_.asides : spec_.explanations), context);
    }
  }

  struct Composition {
    std::string opening, closing, bullet;
    std::size_t style;  // 0 bullet, 1 digits, 2 letter, 3 roman numeral, 4 number word
  };

  static std::string render(const ListMarker& marker, int n) {
    std::string out;
    for (const auto& segment : marker.segments)
      out += segment.placeholder ? std::to_string(n) : segment.text;
    return out;
  }

  // A composed marker; a bullet where it would spell a held-out marker.
  std::string composed_marker(const Composition& c, int n) const {
    static const char* const kRoman[] = {"i",  "ii",  "iii",  "iv", "v",
                                         "vi", "vii", "viii", "ix", "x"};
    if (c.style == 0) return c.bullet;
    const auto index = static_cast<std::size_t>(n - 1);
    const std::string number = c.style == 1   ? std::to_string(n)
                               : c.style == 2 ? std::string(1, static_cast<char>('a' + index % 26))
                               : c.style == 3 ? (n <= 10 ? kRoman[index] : std::to_string(n))
                               : index < spec_.number_words.size() ? spec_.number_words[index]
                                                                   : std::to_string(n);
    std::string text = c.opening + number + c.closing;
    std::replace(text.begin(), text.end(), '_', ' ');
    const auto first = text.find_first_not_of(' '), last = text.find_last_not_of(' ');
    text = text.substr(first, last - first + 1);
    for (const auto& held : spec_.markers)
      if (held.held_out && render(held, n) == text) return c.bullet;
    return text;
  }

  void write_prose(Writer& writer, const std::vector<const ActionSpec*>& plan, Context& context,
                   std::vector<Step>& steps) {
    context.gerunds = rng_.one_in(3);
    for (std::size_t i = 0; i < plan.size(); ++i) {
      if (context.gerunds) {  // "Start by picking ..., then placing ..."; three steps a sentence
        const bool opens = i % 3 == 0;
        writer.text(i == 0 ? "" : opens ? ". " : ", ");
        if (opens) writer.capitalize_next();
        writer.text(rng_.pick(opens ? spec_.gerund_openers : spec_.gerund_connectors) + " ");
        steps.push_back(step(writer, *plan[i], context, true));
        continue;
      }
      if (i > 0) writer.text(rng_.one_in(4) ? "\n" : " ");
      writer.capitalize_next();
      if (rng_.one_in(2)) writer.text(rng_.pick(spec_.connectors) + " ");
      if (rng_.one_in(3)) writer.text(rng_.pick(spec_.subjects) + " ");
      steps.push_back(step(writer, *plan[i], context, true));
      if (rng_.one_in(6)) writer.text(rng_.pick(spec_.step_endings));
      writer.text(".");
    }
    writer.text(context.gerunds ? ".\n" : "\n");
  }

  // A line that asks nothing of the robot, naming random objects and locations: all O.
  void line_of(Writer& writer, const std::vector<Segment>& segments, Context& context) {
    const auto& map = context.scene.map;
    writer.capitalize_next();
    for (const auto& segment : segments) {
      if (!segment.placeholder) {
        writer.text(segment.text);
        continue;
      }
      const std::string& id = segment.text == "object"
                                  ? map.objects.at(rng_.below(map.objects.size())).id
                                  : map.locations.at(rng_.below(map.locations.size())).id;
      const Phrase& phrase = rng_.pick(context.scene.phrases.at(id));
      writer.text(phrase.determiner.empty() ? phrase.words
                                            : phrase.determiner + " " + phrase.words);
    }
    writer.text("\n");
  }

  // A step a parser must report: an unknown verb on a real object, or a known verb on an object
  // no scene has. Later pronouns do not refer to it.
  Step unknown_step(Writer& writer, Context& context) {
    const ActionSpec& pick = spec_.action("pick");
    if (rng_.one_in(2)) {
      writer.verb(rng_.pick(spec_.unknown_verbs));
      writer.text(" ");
      const auto& objects = context.scene.map.objects;
      writer.span(rng_.pick(context.scene.phrases.at(objects.at(rng_.below(objects.size())).id)),
                  Role::Target);
    } else {
      writer.verb(rng_.pick(pick.verbs));
      writer.text(" ");
      writer.span(Phrase{rng_.pick(spec_.determiners), rng_.pick(spec_.unknown_objects)},
                  Role::Target);
    }
    context.last_targets = {""};
    return Step{"unknown", "unknown", {}, {}, {}, {}, false};
  }

  // One step; `verb_first` when it follows a connector or joiner ("..., then grab it").
  Step step(Writer& writer, const ActionSpec& action, Context& context, bool verb_first) {
    std::vector<const StepTemplate*> templates;
    for (const StepTemplate* t : allowed(action.templates, context.train))
      if (!verb_first || starts_with_verb(*t)) templates.push_back(t);
    const StepTemplate& chosen = *templates.at(rng_.below(templates.size()));
    Step step{action.lemma, chosen.id, {}, {}, {}, {}, false};
    for (const auto& segment : chosen.segments) {
      if (!segment.placeholder) {
        writer.text(segment.text);
      } else if (segment.text == "verb") {
        const std::string& verb = rng_.pick(action.verbs);
        context.particle_verb = verb.find(' ') != std::string::npos;
        if (context.bold_verbs) writer.text("**");
        writer.verb(context.gerunds ? gerund_of(verb) : verb);
        if (context.bold_verbs) writer.text("**");
      } else {
        fill(writer, action, *role_from_string(segment.text), context, step);
      }
    }
    return step;
  }

  void fill(Writer& writer, const ActionSpec& action, Role role, Context& context, Step& step) {
    const std::vector<std::string> ids = choose(action.roles.at(role), context, step);
    const bool pronoun = role == Role::Target && ids == context.last_targets &&
                         !context.particle_verb && rng_.one_in(2);
    if (pronoun) {
      const auto& words = ids.size() == 1 ? spec_.pronouns : spec_.plural_pronouns;
      writer.span(Phrase{"", rng_.pick(words)}, role);
    } else {
      for (std::size_t i = 0; i < ids.size(); ++i) {
        if (i > 0) writer.text(" " + rng_.pick(spec_.conjunctions) + " ");
        writer.span(rng_.pick(context.scene.phrases.at(ids[i])), role);
      }
    }
    if (role == Role::Target) {
      context.last_targets = ids;
      step.target = ids.front();
      step.targets = ids;
      step.target_is_pronoun = pronoun;
    } else {
      (role == Role::Destination ? step.destination : step.location) = ids.front();
    }
  }

  // The entities for a role: `object`, `objects` (two), `held`, `support` or location kinds.
  std::vector<std::string> choose(const std::vector<std::string>& kinds, Context& context,
                                  const Step& step) {
    const auto& map = context.scene.map;
    const std::string& kind = kinds.front();
    if (kind == "held" && !context.held.empty()) return context.held;
    if (kind == "held" || kind == "object" || kind == "objects") {
      const std::size_t first = rng_.below(map.objects.size());
      context.held = {map.objects[first].id};
      if (kind == "objects")  // a second, different object
        context.held.push_back(
            map.objects[(first + 1 + rng_.below(map.objects.size() - 1)) % map.objects.size()].id);
      return context.held;
    }
    if (kind == "support") return {support(map, step.target ? *step.target : context.held.front())};
    std::vector<std::string> ids;
    for (const auto& location : map.locations)
      if (std::count(kinds.begin(), kinds.end(), map::to_string(location.kind)))
        ids.push_back(location.id);
    return {rng_.pick(ids)};
  }

  // The location the object rests on, or one of the locations that hold it.
  std::string support(const map::SemanticMap& map, const std::string& object_id) {
    std::vector<std::string> chain;
    const map::Object* object = map.find_object(object_id);
    for (auto at = object ? object->on : std::nullopt; at;) {
      chain.push_back(*at);
      at = map.find_location(*at)->parent;
    }
    if (chain.empty()) throw std::logic_error("support: " + object_id + " rests nowhere");
    return rng_.pick(chain);
  }

  const CorpusSpec& spec_;
  Rng rng_;
};

}  // namespace

CorpusGenerator::CorpusGenerator(const std::string& spec_path, const std::string& data_dir)
    : spec_(std::make_unique<CorpusSpec>(read_corpus_spec(spec_path, data_dir))) {}
CorpusGenerator::~CorpusGenerator() = default;
CorpusGenerator::CorpusGenerator(CorpusGenerator&&) noexcept = default;
CorpusGenerator& CorpusGenerator::operator=(CorpusGenerator&&) noexcept = default;

Corpus CorpusGenerator::generate(const CorpusOptions& options) const {
  Generator generator(*spec_, options.seed);
  Corpus corpus;
  for (int i = 0; i < options.train_size; ++i) corpus.train.push_back(generator.example(true));
  for (int i = 0; i < options.dev_size; ++i) corpus.dev.push_back(generator.example(false));
  for (int i = 0; i < options.test_size; ++i) corpus.test.push_back(generator.example(false));
  return corpus;
}

std::vector<std::string> CorpusGenerator::held_out_templates() const {
  std::vector<std::string> ids;
  for (const auto& action : spec_->actions)
    for (const auto& t : action.templates)
      if (t.held_out) ids.push_back(t.id);
  return ids;
}

std::vector<std::string> CorpusGenerator::held_out_markers() const {
  std::vector<std::string> texts;
  for (const auto& marker : spec_->markers)
    if (marker.held_out) texts.push_back(marker.text);
  return texts;
}

std::string write_conll(const std::vector<Example>& examples) {
  std::string out;
  for (const auto& example : examples) {
    for (std::size_t i = 0; i < example.words.size(); ++i)
      out += example.words[i] + "\t" + to_string(example.labels[i]) + "\n";
    out += "\n";
  }
  return out;
}

std::vector<Example> read_conll(std::string_view text, const std::string& source) {
  std::vector<Example> examples;
  Example current;
  int line = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view row = text.substr(pos, end - pos);
    pos = end + 1;
    ++line;
    if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
    if (row.empty()) {
      if (!current.words.empty()) examples.push_back(std::move(current));
      current = Example{};
      continue;
    }
    const std::size_t tab = row.find('\t');
    if (tab == std::string_view::npos || tab == 0 || row.find('\t', tab + 1) != row.npos)
      throw InputError(source, line, "expected `word<TAB>label`");
    const auto label = label_from_string(row.substr(tab + 1));
    if (!label)
      throw InputError(source, line, "unknown label '" + std::string(row.substr(tab + 1)) + "'");
    current.words.emplace_back(row.substr(0, tab));
    current.labels.push_back(*label);
  }
  if (!current.words.empty()) examples.push_back(std::move(current));
  return examples;
}

}  // namespace llmbt::parser
