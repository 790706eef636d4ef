# Keyword parsing (llmbt parser, src/parser/README.md): how labeled keywords of descriptive
# steps become goal conditions.

# Words that do not name anything: dropped before grounding a phrase in the map.
ignored: [the, a, an, my, your, this, that, these, those]
# Words of a verb phrase after the verb ("pick up"): not part of what it names.
particles: [up, down, out, off, over, back, away]
# A step ends at the end of its sentence (and of its line): names after it are no part of it,
# and no name runs across one (a table cell's "|" too).
sentence_ends: [".", "!", "?", "|"]
# Verbs of state: never an action, and an unknown word after one is a state ("is empty").
states: [is, are, was, were, be, been, being, am, stays, remains]
# An unknown verb after one of these tells what is, it asks for nothing ("it sits at the end").
subjects: [it, they, there, which, that, who]
# "X on Y" narrows X to what rests on or in Y.
relations: [on, in, from, inside, onto, into]
# A target that is one of these means the last target named before it ...
pronouns: [it]
# ... and one of these all the targets of the last step that named any ("them").
plural_pronouns: [them]

# The action word (labeled B-Action) names an action lemma. A word under several lemmas
# ("move") takes the first whose condition has all its roles in the step.
actions:
  pick: [pick, grab, grasp, take, lift, fetch, get, retrieve, collect, hold]
  place: [place, put, set, drop, lay, move, bring, deliver, leave, carry, transfer, return, position]
  move_to: [go, move, navigate, drive, head, walk, come, proceed, travel, approach, return]
  open: [open]

# Inflected action words ("the robot places it", "after picking it up"): a word not under
# `actions` is tried without each suffix (with the replacement), then with an `e`, then with a
# doubled last letter undone; irregular forms are looked up.
suffixes: {ies: y, ied: y, ing: "", es: "", ed: "", s: ""}
irregular: {took: take, taken: take, got: get, brought: bring, held: hold, went: go, drove: drive, came: come, laid: lay, left: leave, put: put, set: set}

# The condition that holds after a step of each lemma; arguments are the roles target,
# destination, location. Its predicate must be one the ATL can achieve.
conditions:
  pick: Holding(target)
  place: On(target, destination)
  move_to: Near(location)
  open: Open(target)

# Conditions that last only until the next step (the robot drives on).
transient: [Near]
