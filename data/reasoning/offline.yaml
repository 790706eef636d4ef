# The offline step writer (src/reasoning/README.md): no language model. It writes the steps
# of direct requests only ("put the red block on layer 2", "bring me the milk", "open the
# fridge", "go to the kitchen"), and asks back for anything else.

# Words before the request that ask politely and change nothing.
politeness: [please, "could you", "can you", "would you", "will you", kindly, robot, hey, "i want you to",
             "i would like you to", "i'd like you to"]
# Request openings by what they ask, longest first within each. `deliver` brings the object to
# where the user is (data/scenes/users.yaml), or to the place the request names.
openings:
  deliver: ["bring me", "get me", "fetch me", "give me", "hand me", "i want", "i need",
            "i would like", "i'd like", "can i have", "could i have", "bring", "fetch"]
  place: [put, place, move, set, carry, transfer, deliver, take, lay, sort]
  pick: ["pick up", "grab", "pick", "lift", "hold", "take"]
  open: [open]
  go: ["go to", "drive to", "move to", "come to", "navigate to", "head to", "go"]
# Words between an object and where it goes: "X on Y", "X to Y".
destination_words: [on, onto, to, in, into, at]
# What goes before a place's name in a step, by location kind ("the kitchen", "layer 2").
articles: {room: "the ", furniture: "the ", surface: "the ", container: "the ", layer: "", slot: ""}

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
