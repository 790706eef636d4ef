# Keyword parsing (llmbt parser, src/parser/README.md): how labeled keywords of descriptive
# steps become goal conditions.

# Words that do not name anything: dropped before grounding a phrase in the map.
ignored: [the, a, an, my, your, this, that, these, those, some, teh]  # teh: a slip for the
# A word right after one of these (with at most one other word between) is a noun, never an
# action ("turn it to the coldest setting", "a place to put it").
articles: [the, a, an, my, your, teh]
# Words of a verb phrase after the verb ("pick up"): not part of what it names.
particles: [up, down, out, off, over, back, away]
# A step ends at the end of its sentence (and of its line): names after it are no part of it,
# and no name runs across one.
sentence_ends: [".", "!", "?"]
# A table cell ends a name, not its row's step ("| Place | milk | top of the desk |").
cell_ends: ["|"]
# Words that join two steps of a sentence ("go to the table and hand it over"): an action word
# the tagger missed after one is looked for anew.
step_joiners: [and, then, ",", ";", ">", "&"]
# After a step in its sentence, a clause opened by one of these ("pick up the cup -> turn it
# over", "bring it here & wash it") is a step of its own: one whose word no action means is
# reported as an unknown action, unless that word is one of `never_verbs`: words that open no
# clause of their own ("then to the bar") and "release", which ends a place ("place it on
# layer 1 and release the gripper").
clause_joiners: [";", "&", ">", then, and]
never_verbs: [to, towards, toward, for, with, so, as, if, when, while, until, not, also, again,
              too, both, all, each, one, next, only, just, now, here, there, release, releases]
# A clause of only "(then) (back) to <place>" with no verb ("3. then back to the nurse
# station") is a step of `verb`.
elliptic_move: {verb: go, before: [to, towards, toward]}
# "the empty slot between the yellow block and the red block": a word of these (or of a
# place's name) right before "between" opens a place named by the things around it.
spot_words: [slot, spot, gap, space, place, position, room, opening]
# "put it on the empty hook": one of these before the first word of slots' names is the one
# of them that is free.
free_words: [empty, free, vacant, unused, spare]
# "the free spot next to the baguette": the free slot nearest the thing, beside its own.
beside: ["next to", beside, near, "close to", after]
# "the spot right above the juice": the nearest slot straight over (under) the thing's place.
above: [above]
below: [below, under, beneath, underneath]
# Words that may stand between a spot word and the relation after it ("right above").
spot_adverbs: [right, just, directly, immediately]
# "set it down where the red block was": a thing named after one of these says where the step
# goes (the place the thing stood when the answer began), it is not moved itself.
where_words: [where]
# "yellow cylinder -> position 2 of layer 1", "fetch the mug -> front desk top": a place after
# an arrow, with no verb, is a step of `verb` on the thing before it (or in hand). An arrow of
# words ("the blue block goes to position 1") only follows a thing, never an action.
arrow_place: {verb: put, arrows: ["->", "=>", "→", "goes to", "goes onto", "goes into",
                                  "go to", "goes on", "goes in", "go on"]}
# A step whose place is one of these ("set it down there") means the last place named.
place_pronouns: [there]
# Verbs of state: never an action, and an unknown word after one is a state ("is empty").
states: [is, are, was, were, be, been, being, am, stays, remains, has, have, had]
# A step whose sentence has one of these acts on another thing than the ones named before it
# ("then grab the block from layer 2 as well" is not the block just put there).
others: [too, also, "as well", another, other]
# After one of these, up to the end of its sentence, a clause says when or why, never what to
# do ("Wait until the user takes the milk", "... so the robot is ready to fetch more"); not
# when it opens the sentence ("So, pick up the cup first.").
subordinators: [until, till, because, so]
# ... unless one of these follows it in the clause: "so the arm can grab the cylinder" asks.
modals: [can, should, will, must, could, would, may, needs]
# ... and after one of these, what is said ("Tell the user that the juice is ready"): its
# verb of state does not make the clause a state told; nor does one after a verb of saying
# ("tell the user the blocks are sorted"), which is never a state told itself.
complements: [that]
saying_verbs: [tell, say, inform, notify, announce, report, let, ask, remind]
# An unknown verb after one of these tells what is, it asks for nothing ("it sits at the end").
subjects: [it, they, there, which, that, who, you, we, i]
# "X on Y" narrows X to what rests on or in Y ("the ball at position 3" too).
relations: [on, in, from, inside, onto, into, at]
# "X from Y" says where X stands, never where it goes ("move the tea from the bar to the
# counter").
sources: [from, off]
# Said to be polite, or in passing: part of no name ("the chips for me", "the milk please",
# "grab the patch too").
politeness: ["for me", please, "thank you", thanks, kindly, "if you can", "if possible", too,
             "as well"]
# Ordinal places: "the second position of layer 3" is the 2nd of layer 3's places named
# "position ..." (by the number in their names, else in map order); "the top layer" the highest.
# -1 is the last, 0 the middle one of an odd number.
ordinals: {first: 1, second: 2, third: 3, fourth: 4, fifth: 5, sixth: 6, seventh: 7,
           eighth: 8, ninth: 9, tenth: 10, 1st: 1, 2nd: 2, 3rd: 3, 4th: 4, 5th: 5, last: -1,
           middle: 0, center: 0, centre: 0}
# "both wire spools", "the two balls", "all the cups", "the cylinders": a thing's name with a
# plural ending (read off by these) names the things of that name, as many as the group word
# says (0: any number).
group_words: {both: 2, two: 2, three: 3, four: 4, all: 0, each: 0, every: 0}
plural_endings: {ies: y, es: "", s: ""}
extremes: {top: highest, topmost: highest, highest: highest, upper: highest, uppermost: highest,
           bottom: lowest, lowest: lowest, lower: lowest, bottommost: lowest}
# A sentence that opens with one of these takes back the step before it ("Wait - position 21
# is taken. Instead: ..."), every step before it when a list begun again at 1 follows, or list
# item N when it names one ("Correction: step 2 should be ..."). Only the step right after it
# in its own sentence asks for something; the rest of that sentence says why.
corrections: [wait, actually, correction, corrected, instead, oops, sorry, "scratch that",
              "on second thought", "let me correct", "let me fix", "let me redo", hmm, no,
              "i mean", "let me start over", "let me start again", "let me try again",
              "starting over", "start over", "let me restart", restarting, restart]
# After one of these a correction may open its clause ("on position 1 - wait, position 3",
# "on position 3 of layer 2, wait no - position 4").
clause_marks: ["-", "—", "–", ","]
# A correction word followed by one of these is no correction ("instead of", "wait until").
not_corrections_before: [of, until, till, for]
# A correction whose sentence is only a new phrase, with these words around it, repeats the
# step before with that phrase ("set it on layer 1. Actually, make that layer 2 instead."), or
# the list item it names ("Correction: step 5 should be position 16").
rewordings: [make, that, it, rather, i, mean, use, instead, better, no, not, should, be, read]
# A clause opening with one of these repeats the step before it on the thing named after it
# ("Do the same with the candy.", "Same for the yellow cylinder.", "Repeat for object 4."); a
# place named there replaces the step's place. Its last word stands for the step's verb.
repeats: ["do the same", "the same", "same", "repeat", "do likewise", "likewise"]
# A paragraph opened by one of these and ":" is the model thinking aloud before its list, not
# steps ("Reasoning: the milk is on the bar, so ..."); <think> blocks are passed over too.
reasoning_labels: [reasoning, thinking, thoughts, "thought process", analysis, rationale, plan]
# An answer with a line that opens with one of these (markdown aside) asks the user instead of
# giving steps: it gives no goals (as data/reasoning/filter.yaml's question_markers).
question_markers: ["QUESTION:", "CLARIFY:"]
# Words before a list item's number ("Step 3:").
list_words: [step, task, action]
# A target that is one of these means the last target named before it ...
pronouns: [it]
# ... and one of these all the targets of the last step that named any ("them").
plural_pronouns: [them, both]

# The action word (labeled B-Action) names an action lemma. A word under several lemmas
# ("move") takes the first whose condition has all its roles in the step: "carry the nut to
# the desk" places it, "carry the nut over" takes it.
actions:
  place: [place, put, set, drop, lay, move, bring, deliver, leave, carry, transfer, return,
          position, deposit, relocate, hand, stash, store, stow, shift, insert, load]
  pick: [pick, grab, grasp, take, lift, fetch, get, retrieve, collect, hold, seize, snatch,
         carry, bring]
  move_to: [go, move, navigate, drive, head, walk, come, proceed, travel, approach, return,
            roll, goto]
  open: [open]

# Inflected action words ("the robot places it", "after picking it up"): a word not under
# `actions` is tried without each suffix (with the replacement), then with an `e`, then with a
# doubled last letter undone; irregular forms are looked up.
suffixes: {ies: y, ied: y, ing: "", es: "", ed: "", s: ""}
# A list item opening in lower case with a word of 6 letters or more ending in one of these is
# a note ("- needed to write on the box"), never an action outside the allowed ones.
participles: [ed, ing]
# Numbers in words after a word the map numbers things by ("desk one" -> "desk 1").
number_words: {one: 1, two: 2, three: 3, four: 4, five: 5, six: 6, seven: 7, eight: 8,
               nine: 9, ten: 10}
# Short forms before a number, read in full before tagging ("pos 34", "obj_5").
abbreviations: {pos: position, posn: position, obj: object, loc: location}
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
# Conditions a robot whose ATL cannot achieve them passes over with a note, not an error: "go
# to the table" to a fixed arm.
optional: [Near]
# The condition that says the target is in the hand: the hand holds one thing, and a later
# step that names one of several things without saying which means the one in hand.
in_hand: Holding
