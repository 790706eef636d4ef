# The offline step writer (src/reasoning/README.md): no language model. It writes the steps
# of direct requests only ("put the red block on layer 2", "bring me the milk and the juice",
# "I'm at the desk, bring me the milk", "open the fridge and bring me the milk"), and asks back
# for anything else.

# Words that ask politely and change nothing, wherever they stand ("could you please put the
# milk please on the table", "get the juice, thanks") unless, with the word next to
# them, they are part of a name the map has ("the toy robot", "the thank you card"). The
# longest that fits is dropped first ("i want you to", not "i want").
politeness: [please, pls, plz, "thank you", "thank you so much", thanks, "thanks a lot", thx,
             "if you can", "if you could", "if possible", "could you", "can you",
             "would you", "will you", "could u", "can u", "would you be so kind as to", kindly,
             robot, hey, hello, hi, okay, ok, "i want you to", "i would like you to",
             "i'd like you to", too, "as well"]

# Request openings by what they ask. `deliver` brings the objects named to where the user is;
# `bring` to the place the request names, else to where the user is; `place` to the place the
# request names; `pick` only picks one up; `open` and `go` name places. Where several openings
# fit, the first reading that gives steps is taken ("move to the kitchen" is a `go`).
openings:
  deliver: ["bring me", "get me", "fetch me", "grab me", "give me", "hand me", "pass me",
            "i want", "i need", "i would like", "i'd like", "can i have", "could i have",
            "can i get", "could i get"]
  bring: [bring, fetch, get]
  place: [put, place, move, set, carry, transfer, deliver, take, lay, sort]
  pick: ["pick up", "grab", "pick", "lift", "hold", "take", "get"]
  open: [open]
  go: ["go to", "go over to", "drive to", "move to", "come to", "navigate to", "head to",
       "head over to", "go"]

# Words between requests and between the objects of one: "open the fridge and bring me the
# milk", "the milk, the juice and the coke". A new request starts after them only where an
# opening or the user's place follows ("..., I'm in the kitchen"); else they join objects.
joiners: [",", and, then, also, plus]
# A request always ends at these.
sentence_ends: [".", "!", "?", ";"]

# The user saying where they are: a subject, any fillers, a preposition, then the place
# ("I'm at the desk", "I am sitting at the table", "I'm over in the kitchen"). What that
# conversation delivers goes there instead of to data/scenes/users.yaml's place.
user_place:
  subjects: ["i'm", "i am", "im", "i'll be", "i will be", "we're", "we are"]
  fillers: [sitting, sat, standing, waiting, working, lying, over, here, there, right, now,
            currently, still, just]
  prepositions: ["next to", at, in, on, by, near, beside]

# Words between an object and where it goes: "X on Y", "X to Y".
destination_words: [on, onto, to, in, into, at]
# Said of an object that no place is named for, these send it to where the user is ("bring
# the coke to me", "grab the juice for me"); anywhere else they change nothing ("put the milk
# on the table for me", "open the fridge for me").
to_the_user: ["to me", "over to me", "back to me", "for me"]
# In a request after another, the last object that one moved ("grab the green block and put
# it on layer 2", "take out the juice and bring it to me").
pronouns: [it]
# What goes before a place's name in a step, by location kind ("the kitchen", "layer 2").
articles: {room: "the ", furniture: "the ", surface: "the ", container: "the ", layer: "", slot: ""}
# The last two names of a list in a question: "the milk, the juice and the coke".
conjunction: and
# A place named with what it is part of, which map::ground does not read: "the kitchen
# counter" and "layer 3 of the shelf" are looked up as "counter in the kitchen" and "layer 3 in
# the shelf" (`within_word` must be one of the parser's relations, data/parser/keywords.yaml).
part_of_words: [of]
within_word: in

# The steps it writes; {target}, {destination}, {location} are names the map grounds uniquely.
steps:
  pick: "Pick up {target}."
  place: "Place it on {destination}."
  open: "Open {target}."
  go: "Go to {location}."

# What it asks when it cannot write steps.
questions:
  unclear: "Without a language model I can only follow direct requests: which object should I move, and where to?"
  ambiguous: "Which one do you mean: {options}?"
  missing: "The map has nothing called '{phrase}': which object or place do you mean?"
  nowhere: "Where should {target} go?"
  one_spot: "Only one object fits on {destination}: which of {targets} should go there, and where should the others go?"
