# Text filter (src/reasoning/README.md): which parts of a language model's answer are the
# descriptive steps. The shapes of list markers ("1.", "(a)", "iv)", "[2]", "#3", "1.2") are
# syntax the filter knows; the words below are data.

# Words that open a numbered marker: "Step 1:", "**Step two -**", "Task 3 ->".
marker_words: [step, task, action]
# Numbers written as words after a marker word: "Step one:".
number_words: [one, two, three, four, five, six, seven, eight, nine, ten, eleven, twelve,
               first, second, third, fourth, fifth, sixth, seventh, eighth, ninth, tenth]
# Bullets that open a list item when a space follows.
bullets: ["-", "*", "+", "•", "·", "▪", "‣", "→", "–", "—", "➤", "✓", "✔"]

# A list item or sentence that opens with one of these (then ":" or "-") is a note, not a step.
note_labels: [note, notes, tip, explanation, why, reason, remember, caveat, warning, important,
              result, summary, outcome, goal, assumption, assumptions, context, safety]

# A line that opens with one of these takes back what came before it ("Wait - instead:"):
# only the steps after the last such line count, if it has any after it.
corrections: [wait, actually, correction, "on second thought", "scratch that", "let me correct",
              "let me fix", "let me redo", "revised plan", "corrected plan", "corrected steps",
              "updated plan", instead, oops, sorry, hmm]

# A paragraph opened by one of these and ":" is the model thinking aloud before its list
# ("Reasoning: ..."), as is a <think> block: neither holds steps.
reasoning_labels: [reasoning, thinking, thoughts, "thought process", analysis, rationale]

# Sentences of prose that open with one of these are chatter, even with an action word in them.
chatter: [sure, certainly, "of course", absolutely, great, "happy to help", "i can help",
          "i'd be happy", "i would be happy", "let me know", "here's", "here is", "i hope",
          "hope this", enjoy, "feel free", okay, ok, alright, "no problem", "good question",
          "would you like", "do you want", "if you", "in summary", "to summarize", "this way",
          "that's it", "that is it", "done", "all done"]

# A line that opens with one of these is a question for the user instead of steps; the
# system prompt (data/prompts/system.md) asks the model to answer so when a request is unclear.
question_markers: ["QUESTION:", "CLARIFY:"]
