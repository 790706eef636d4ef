# Vocabulary and phrasings of the parser's labeled corpus (see src/parser/README.md).
# Every word the generator writes comes from this file or from the scene maps.
#
# Placeholders: {verb} {target} {destination} {location} in step templates; {det} {name}
# {color} {shape} {category} {id} in phrases ({id} is the map id with `_` read as a space);
# {n} in list markers (the step number).

determiners: [the]
pronouns: [it]
plural_pronouns: [them]
# Between two targets of one step: "the red ball and the blue block".
conjunctions: [and]
# Between two steps written on one line: "Pick up the ball, then place it on layer 2."
step_joiners: [", then", " and", ", and then", "; then", " and then", ";", ", after that"]
# Before a step when an answer is written as prose instead of a list.
prose_connectors: ["First,", "Next,", "Then", "After that,", "Finally,", "Afterwards,", "Now", "Firstly,", "Secondly,", "Lastly,", "To begin,", "Once that is done,"]
# Prose in gerunds ("Start by picking up the ball, then placing it on layer 2."): words before
# each step; the verb takes its -ing form.
gerund_openers: ["Start by", "Begin by", "Continue by", "Finish by"]
gerund_connectors: ["then", "and then", "before", "followed by", "after that"]
# A header line above each step ("### Step 2" then the step on the next line); {n}: the number.
header_markers: ["### Step {n}", "**Step {n}**", "#### {n}.", "Step {n}", "**{n}.**"]

preambles:
  - "Sure! Here are the steps:"
  - "Here is a step-by-step plan:"
  - "To complete the task, the robot should:"
  - "Certainly. The robot can do this in a few steps:"
  - "Okay, here is how to do it:"
  - "The steps are as follows:"
  - "Of course! The robot needs to do the following:"
  - "Here's what the robot should do:"
  - "I will break the task into simple steps."
  - "Based on the semantic map, the plan is:"

closings:
  - "The task is now complete."
  - "Let me know if you need anything else!"
  - "This completes the task."
  - "Done."
  - "After these steps, everything is in place."
  - "That's it!"
  - "Hope this helps."
  - "The robot has now finished the request."

# Lines between steps that name an object but ask nothing of the robot (all labeled O).
asides:
  - "(Make sure {object} stays upright.)"
  - "Note: {object} is close to the edge."
  - "This keeps {object} out of the way."
  - "Be careful not to knock over {object}."
  - "The gripper should be empty at this point."
  - "Check that nothing else is in the way."

# Endings of a step that name nothing (all O): "Place it on layer 2, making sure it stays stable."
step_endings:
  - " so that it does not fall"
  - ", making sure it stays stable"
  - " one after the other"
  - " for the user"
  - " if there is room"
  - " to make room"
  - " without knocking anything over"
  - " as the last step"
  - ", then release it"
  - " where it belongs"
  - " to finish the task"

# Reasoning lines before or between the steps, over {object} and {location} (all labeled O).
explanations:
  - "{object} is on {location}."
  - "Currently, {object} sits at {location}."
  - "According to the map, {object} is located at {location}."
  - "{location} is free, so it is a good place for {object}."
  - "The robot is next to {location} right now."
  - "We need {object}, which is near {location}."
  - "I can see {object} and {object} in the scene."
  - "The gripper can only hold one object at a time."
  - "Since {location} is already taken, another spot is needed."
  - "Looking at the semantic map, {object} is the one the user means."
  - "To do this, {object} has to go to {location} first."
  - "The user wants {object} on {location}."
  - "{object} and {object} are the ones to move."
  - "There are two free spots on {location}."

# Words between a list marker and the step, now and then: "2. I'll grab the cup."
step_prefixes: ["I'll", "I will", "we'll", "you can", "simply", "just", "please", "now", "also", "then", "the arm should", "let the robot", "next I'll", "to start,", "after that I'll"]

# Words before a step written in prose: "After that, the robot should grab the cup."
prose_subjects: [the robot should, it should, the robot will, the robot needs to, we need to, I would]

# Actions no robot here can do and objects no scene has: steps with them are labeled as usual
# (B-Action, B-Target) and a parser must report them.
unknown_verbs: [wipe, rinse, squeeze, weigh, scan, spin, shake, fold, wrap, inspect, rotate, flip, throw, break]
unknown_objects: [stapler, teddy bear, yellow mug, scissors, apple, remote control, wooden spoon, laptop, glass vase]

# How a step line starts. A held-out marker appears only in dev and test.
list_markers:
  - {text: "{n}."}
  - {text: "{n})"}
  - {text: "-"}
  - {text: "*"}
  - {text: "{n}:"}
  - {text: "Step {n}:"}
  - {text: "({n})", held_out: true}

# Half the answers compose their marker instead: opening + number + closing, the number in digits,
# a letter or a roman numeral ("Task b:", "[iii]"), or a bullet; `_` stands for a space. A
# composition that spells a held-out marker is drawn again.
composed_markers:
  openings: ["_", "_", "Step_", "step_", "Task_", "Part_", "(", "[", "#", "**", "**Step_"]
  closings: [".", ")", ":", "_-", "_—", "]", ":**", ".**", "_>", "_"]
  # the number as a word (style 4), for "Step three:"
  number_words: [one, two, three, four, five, six, seven, eight, nine, ten, eleven, twelve]
  bullets: ["-", "*", "+", "•", "·", "–", "o", "=>"]

# Phrases for an object ({support}: the name of the location it rests on), tried in random order; a phrase that also fits another object of the
# scene is skipped, so every phrase names exactly one object ({id} always does).
object_phrases:
  - "{det} {name}"
  - "{det} {color} {name}"
  - "{det} {color} {shape}"
  - "{det} {shape}"
  - "{id}"
  - "{det} {color} {category}"
  - "{det} {name} on {support}"
  - "{det} {shape} on {support}"
  - "{det} {category} on {support}"

# Phrases for a location, by location kind (`default` for the kinds not listed).
location_phrases:
  slot: ["{name}", "{id}", "{det} {name}"]
  layer: ["{name}", "{det} {name}"]
  default: ["{det} {name}"]

# Actions, by the id plans use. `lemma` (default: the id) is what the step means: pick, place,
# move_to, open. `verbs`: the first word is labeled B-Action, the rest O ("pick up").
# `roles`: which entities fill each role: `object` (one), `objects` (two, joined by a
# conjunction), `held` (what the plan picked last; a pronoun for it is `it` or `them`),
# `support` (a location under the target), or location kinds. Templates with
# `held_out: true` never appear in train; the generator ends each line with a period.
actions:
  pick:
    verbs: [pick up, pick, grab, grasp, take, lift, fetch, get, retrieve, collect, hold]
    roles: {target: [object], location: [support]}
    templates:
      - {id: pick_plain, text: "{verb} {target}"}
      - {id: pick_from, text: "{verb} {target} from {location}"}
      - {id: pick_now, text: "Now {verb} {target}"}
      - {id: pick_first, text: "First, {verb} {target} with the gripper"}
      - {id: pick_securely, text: "{verb} {target} securely"}
      - {id: pick_that_is, text: "{verb} {target} that is on {location}"}
      - {id: pick_next, text: "Next, {verb} {target}"}
      - {id: pick_carefully_after, text: "{verb} {target} carefully"}
      - {id: pick_use_arm, text: "Use the arm to {verb} {target} from {location}", held_out: true}
      - {id: pick_carefully, text: "Carefully {verb} {target}", held_out: true}
  pick_two:
    lemma: pick
    verbs: [pick up, grab, take, collect, fetch, get]
    roles: {target: [objects]}
    templates:
      - {id: pick_two, text: "{verb} {target}"}
      - {id: pick_two_one_by_one, text: "{verb} {target} one at a time"}
      - {id: pick_two_each, text: "{verb} each of {target}"}
      - {id: pick_two_both, text: "{verb} both {target}", held_out: true}
  place:
    verbs: [place, put, set down, drop off, move, put down, lay, bring, deliver, carry, transfer, leave, return, position]
    roles: {target: [held], destination: [slot, surface, layer, furniture, container]}
    templates:
      - {id: place_on, text: "{verb} {target} on {destination}"}
      - {id: place_at, text: "{verb} {target} at {destination}"}
      - {id: place_to, text: "{verb} {target} to {destination}"}
      - {id: place_then, text: "Then {verb} {target} onto {destination}"}
      - {id: place_in, text: "{verb} {target} in {destination}"}
      - {id: place_over, text: "{verb} {target} over to {destination}"}
      - {id: place_gently, text: "{verb} {target} down gently on {destination}"}
      - {id: place_there, text: "{verb} {target} on {destination} and release the gripper"}
      - {id: place_into, text: "{verb} {target} into {destination}"}
      - {id: place_finally, text: "Finally, {verb} {target} into {destination}", held_out: true}
      - {id: place_so_that, text: "{verb} {target} carefully at {destination}", held_out: true}
  move_two:
    lemma: place
    verbs: [move, put, place, carry, transfer, bring]
    roles: {target: [objects], destination: [slot, surface, layer, furniture]}
    templates:
      - {id: move_two_to, text: "{verb} {target} to {destination}"}
      - {id: move_two_on, text: "{verb} {target} on {destination}"}
      - {id: move_two_both, text: "{verb} both {target} onto {destination}"}
      - {id: move_two_together, text: "{verb} {target} together to {destination}", held_out: true}
  move_to:
    verbs: [go, move, navigate, drive, head, walk, come, proceed, travel, return]
    roles: {location: [room, furniture, container]}
    templates:
      - {id: move_to, text: "{verb} to {location}"}
      - {id: move_over, text: "{verb} over to {location}"}
      - {id: move_then, text: "Then {verb} to {location}"}
      - {id: move_back, text: "{verb} back to {location}"}
      - {id: move_towards_stop, text: "{verb} towards {location} and stop there"}
      - {id: move_towards, text: "{verb} towards {location}", held_out: true}
  open:
    verbs: [open]
    roles: {target: [container]}
    templates:
      - {id: open_plain, text: "{verb} {target}"}
      - {id: open_door, text: "{verb} the door of {target}"}
      - {id: open_up, text: "{verb} up {target}"}
      - {id: open_gently, text: "Gently {verb} {target}", held_out: true}

# Step sequences per robot kind (the map's robot kind). One list is drawn per task; an answer
# holds one to `max_tasks` tasks.
max_tasks: 3
plans:
  fixed_manipulator:
    - [pick, place]
    - [pick, place, pick, place]
    - [pick_two, place]
    - [move_two]
  mobile_manipulator:
    - [move_to, pick, move_to, place]
    - [move_to, open, pick, move_to, place]
    - [pick, move_to, place]
    - [move_to, pick_two, move_to, place]
    - [move_to]

# Scene maps, relative to the data directory.
scenes: [scenes/cargo_sorting.xml, scenes/household_service.xml]
